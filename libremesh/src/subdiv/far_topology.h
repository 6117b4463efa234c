// Private to remesh_subdiv: a validated cage turned into an OpenSubdiv Far topology refiner, with creases, corners and captured diagnostics.
#pragma once

#include "remesh/core/mesh.h"
#include "remesh/subdiv/subdiv.h"

#include <opensubdiv/far/error.h>
#include <opensubdiv/far/topologyRefiner.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace remesh::subdiv_detail {

namespace Far = OpenSubdiv::Far;

/// Crease edges and corner vertices of a cage (cage vertex indices).
struct SharpTags {
    std::vector<std::array<int, 2>> creases;
    std::vector<int> corners;
};

/// The tags derived from the cage's feature edges under `options` (empty when creases are off).
SharpTags sharp_tags(const PolygonMesh& cage, const CreaseOptions& options);

/// Captures OpenSubdiv's errors and warnings for its lifetime: installs the (process-global) Far
/// callbacks under a process-wide lock and puts the previous capture back when it ends. Far does not
/// let us read the previous callbacks, so the outermost capture restores Far's defaults.
class FarDiagnostics {
public:
    FarDiagnostics();
    ~FarDiagnostics();
    FarDiagnostics(const FarDiagnostics&) = delete;
    FarDiagnostics& operator=(const FarDiagnostics&) = delete;

    /// Throws Error with OpenSubdiv's first message if it reported any error so far.
    void throw_if_error(const std::string& what) const;
    const std::vector<std::string>& warnings() const { return warnings_; }

private:
    static void on_error(Far::ErrorType type, const char* message);
    static void on_warning(const char* message);

    std::vector<std::string> errors_;
    std::vector<std::string> warnings_;
    FarDiagnostics* previous_ = nullptr;
};

/// A refiner of the (validated) cage, uniformly refined to `levels` with full topology in the last
/// level (needed by Limit). Must be called while a FarDiagnostics is alive; throws Error if OpenSubdiv fails.
std::unique_ptr<Far::TopologyRefiner> build_refiner(const PolygonMesh& cage, const SharpTags& tags,
                                                    const CreaseOptions& options, int levels,
                                                    const FarDiagnostics& diagnostics);

/// Whether every face of the cage is a quad.
bool all_quads(const PolygonMesh& cage);

} // namespace remesh::subdiv_detail
