// Typed exceptions of the library: every stage reports failure by throwing one of these, never by printing or exiting.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace remesh {

/// Base of all errors thrown by libremesh.
class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// The input violates a precondition (empty mesh, NaN coordinates, bad option value...).
class InvalidInput : public Error {
public:
    using Error::Error;
};

/// The input's topology cannot be handled (non-manifold edge or vertex, non-orientable surface...).
class TopologyError : public Error {
public:
    using Error::Error;
};

/// A TopologyError that the meshes of some regions made (the stitched surface is not a closed manifold there):
/// `regions()` lists their segmentation labels, so a caller can cut them finer and try again.
class RegionTopologyError : public TopologyError {
public:
    RegionTopologyError(const std::string& what, std::vector<int> regions) : TopologyError(what), regions_(std::move(regions)) {}
    const std::vector<int>& regions() const { return regions_; }

private:
    std::vector<int> regions_;
};

/// A numerical solver failed (singular system, no convergence) where no fallback exists.
class SolverFailure : public Error {
public:
    using Error::Error;
};

/// A file could not be read or written, or is malformed.
class IoError : public Error {
public:
    using Error::Error;
};

/// A stage's time or iteration budget ran out before it produced a valid result.
class BudgetExceeded : public Error {
public:
    using Error::Error;
};

} // namespace remesh
