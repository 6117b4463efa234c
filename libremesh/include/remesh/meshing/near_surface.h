// Which points lie near a triangle mesh: a uniform grid of its triangles for queries within a fixed radius (the defect reduction's bound to the input, beyond the paper's Section 7).
#pragma once

#include "remesh/core/mesh.h"

#include <array>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

namespace remesh {

/// The triangles of a mesh in a uniform grid whose cells are at least the query radius wide, so that a query reads
/// the 27 cells around its point (a triangle wider than four cells is kept aside and read by every query).
/// Immutable after construction and so safe to query from several threads.
class NearSurface {
public:
    /// Throws InvalidInput for a radius that is not positive and finite.
    NearSurface(const TriMesh& mesh, double radius);
    /// The same for a list of triangles (a polygon mesh's faces, triangulated).
    NearSurface(std::vector<std::array<Vec3, 3>> triangles, double radius);

    double radius() const { return radius_; }
    /// The unit normal of the triangle closest to p when one lies within the radius of p; nothing otherwise.
    std::optional<Vec3> normal_within(const Vec3& p) const;
    /// Whether a triangle lies within the radius of p (faster: the first one found answers).
    bool within(const Vec3& p) const { return within(p, radius_); }
    /// Whether a triangle lies within r of p, for r at most the radius.
    bool within(const Vec3& p, double r) const;

private:
    /// Drops the triangles of no area and fills the grid.
    void build(std::vector<std::array<Vec3, 3>> triangles);
    std::array<std::int64_t, 3> cell_of(const Vec3& p) const;
    static std::uint64_t key(const std::array<std::int64_t, 3>& cell);
    /// Calls visit(i) for the triangles that may lie within the radius of p, those of p's own cell first, until
    /// it returns true; returns whether one did.
    template <class Visit> bool for_each_near(const Vec3& p, Visit&& visit) const;

    double radius_ = 0.0, cell_ = 0.0;
    Vec3 origin_ = Vec3::Zero();
    std::vector<std::array<Vec3, 3>> triangles_;
    std::vector<Vec3> normals_;
    std::unordered_map<std::uint64_t, std::vector<int>> cells_;
    std::vector<int> large_; ///< triangles read by every query
};

/// The distance from p to the triangle a b c.
double point_triangle_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

} // namespace remesh
