// Adversarial inputs for the whole pipeline (tiny, huge, flat, thin, degenerate, fragmented meshes) and the checks of what remeshing them must give.
#pragma once

#include "remesh/compose/pipeline.h"
#include "remesh/compose/stitch.h"
#include "remesh/core/errors.h"
#include "remesh/evaluation/projector.h"
#include "remesh/io/validate.h"

#include "test_meshes.h"

#include <gtest/gtest.h>

#include <numbers>
#include <optional>
#include <set>
#include <string>

namespace remesh::test {

/// m with every point mapped by p -> s p + t.
inline PolygonMesh transformed(PolygonMesh m, double s, const Vec3& t = Vec3::Zero())
{
    for (Vec3& p : m.points)
        p = s * p + t;
    return m;
}

/// The tetrahedron: four triangles, outward oriented.
inline PolygonMesh make_tetrahedron()
{
    PolygonMesh m;
    m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    m.faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    return m;
}

/// A closed cylinder of radius 1 and length `aspect` times its diameter, capped by fans, outward oriented.
inline PolygonMesh make_capped_cylinder(int nr, int nh, double aspect)
{
    PolygonMesh m = make_cylinder(nr, nh, 1.0, 2.0 * aspect);
    const int bottom = static_cast<int>(m.points.size());
    m.points.emplace_back(0, 0, 0);
    m.points.emplace_back(0, 0, 2.0 * aspect);
    for (int i = 0; i < nr; ++i) {
        m.faces.push_back({bottom, (i + 1) % nr, i});
        m.faces.push_back({bottom + 1, nh * nr + i, nh * nr + (i + 1) % nr});
    }
    return m;
}

/// The unit square z = 0 triangulated with slivers and needles: a fan from an interior point to a bottom edge
/// cut into n pieces (triangles of aspect about n / 2), closed by three large triangles; counter-clockwise.
inline PolygonMesh make_needle_square(int n)
{
    PolygonMesh m;
    m.points.emplace_back(0.5, 0.5, 0.0);
    for (int i = 0; i <= n; ++i)
        m.points.emplace_back(static_cast<double>(i) / n, 0.0, 0.0);
    const int tr = static_cast<int>(m.points.size()), tl = tr + 1;
    m.points.emplace_back(1.0, 1.0, 0.0);
    m.points.emplace_back(0.0, 1.0, 0.0);
    for (int i = 0; i < n; ++i)
        m.faces.push_back({0, 1 + i, 2 + i});
    m.faces.push_back({0, 1 + n, tr});
    m.faces.push_back({0, tr, tl});
    m.faces.push_back({0, tl, 1});
    return m;
}

/// A flat nx x nx grid of the unit square with square holes (blocks of cells) removed.
inline PolygonMesh make_square_with_holes(int n)
{
    const PolygonMesh grid = make_grid(n, n);
    PolygonMesh m;
    m.points = grid.points;
    // Two cells per square; the holes are the blocks [n/4, n/4 + n/8)^2 and [n/2, 5n/8) x [n/2, 3n/4).
    auto in_hole = [&](int i, int j) {
        return (i >= n / 4 && i < n / 4 + n / 8 && j >= n / 4 && j < n / 4 + n / 8) ||
               (i >= n / 2 && i < 5 * n / 8 && j >= n / 2 && j < 3 * n / 4);
    };
    for (std::size_t f = 0; f < grid.faces.size(); ++f) {
        const int cell = static_cast<int>(f / 2);
        if (!in_hole(cell % n, cell / n))
            m.faces.push_back(grid.faces[f]);
    }
    return m;
}

/// The cube's triangulated n x n grids with `count` edges split at their exact midpoint, each split closed by the
/// zero-area triangle (a, b, m) against the untouched neighbor: a manifold mesh with `count` zero-area faces.
inline PolygonMesh make_cube_with_zero_area_faces(int n, int count)
{
    PolygonMesh m = make_cube(n, 1.0);
    std::set<std::pair<int, int>> used; // directed edges of faces already split
    int made = 0;
    const std::size_t original = m.faces.size();
    for (std::size_t f = 0; f < original && made < count; f += 7) { // spread over the cube
        const std::vector<int> face = m.faces[f];
        const int a = face[0], b = face[1], c = face[2];
        if (used.count({a, b}) || used.count({b, a}))
            continue;
        used.insert({a, b});
        const int mid = static_cast<int>(m.points.size());
        m.points.push_back(0.5 * (m.points[a] + m.points[b])); // exact: the cube's coordinates are k / n
        m.faces[f] = {a, mid, c};
        m.faces.push_back({mid, b, c});
        m.faces.push_back({a, b, mid}); // a, mid, b are collinear: zero area, fills the edge (b, a) of the neighbor
        ++made;
    }
    return m;
}

/// count small closed spheres on a square lattice: that many components.
inline PolygonMesh make_many_spheres(int count, int rings)
{
    PolygonMesh m;
    const PolygonMesh s = make_sphere(rings, 0.4);
    const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(count))));
    for (int k = 0; k < count; ++k) { // appended in place (make_union copies the whole mesh each time)
        const int base = static_cast<int>(m.points.size());
        for (const Vec3& p : s.points)
            m.points.push_back(p + Vec3(k % side, k / side, 0.0));
        for (std::vector<int> f : s.faces) {
            for (int& v : f)
                v += base;
            m.faces.push_back(std::move(f));
        }
    }
    return m;
}

/// What the command-line tool does with an input before remeshing (tools/input.cpp), then the pipeline.
struct Outcome {
    PolygonMesh input;                  ///< after repair
    std::optional<RemeshResult> result; ///< when it remeshed
    std::string error;                  ///< the refusal's message
    std::string error_type;             ///< InvalidInput, TopologyError, SolverFailure, BudgetExceeded, IoError or Error
};

inline std::string error_type(const Error& e)
{
    if (dynamic_cast<const InvalidInput*>(&e))
        return "InvalidInput";
    if (dynamic_cast<const TopologyError*>(&e))
        return "TopologyError";
    if (dynamic_cast<const SolverFailure*>(&e))
        return "SolverFailure";
    if (dynamic_cast<const BudgetExceeded*>(&e))
        return "BudgetExceeded";
    if (dynamic_cast<const IoError*>(&e))
        return "IoError";
    return "Error";
}

/// Repairs and remeshes; a typed error is recorded, anything else escapes (and fails the test).
inline Outcome remesh_input(PolygonMesh mesh, const RemeshOptions& options = {})
{
    Outcome out;
    try {
        io::repair(mesh);
        out.input = mesh;
        out.result = remesh::remesh(build_trimesh(mesh), options);
    } catch (const Error& e) {
        out.error = e.what();
        out.error_type = error_type(e);
    }
    return out;
}

/// Twice the vector area of a polygon, from the edge vectors at its first vertex (exact enough far from the origin,
/// where Newell's sum of p_k x p_{k+1} cancels).
inline Vec3 vector_area(const std::vector<Vec3>& points, const std::vector<int>& f)
{
    Vec3 n = Vec3::Zero();
    for (std::size_t k = 1; k + 1 < f.size(); ++k)
        n += (points[f[k]] - points[f[0]]).cross(points[f[k + 1]] - points[f[0]]);
    return n;
}

/// The invariants of a remeshed result: well-formed faces, manifold, closed input -> closed output, every output
/// vertex within `tolerance` (fraction of the diagonal) of the input, no face turned against the input.
inline void expect_valid_remesh(const Outcome& o, double tolerance = 0.02)
{
    ASSERT_TRUE(o.result) << o.error_type << ": " << o.error;
    const PolygonMesh& out = o.result->mesh;
    ASSERT_FALSE(out.faces.empty());
    for (const auto& f : out.faces) {
        ASSERT_GE(f.size(), 3u);
        EXPECT_EQ(std::set<int>(f.begin(), f.end()).size(), f.size()) << "a face repeats a vertex";
        for (int v : f)
            ASSERT_TRUE(v >= 0 && v < static_cast<int>(out.points.size()));
    }
    const io::MeshDiagnosis d = io::validate(out);
    EXPECT_EQ(d.non_manifold_edges, 0);
    EXPECT_EQ(d.non_manifold_vertices, 0);
    EXPECT_EQ(d.inconsistent_orientation_edges, 0);
    EXPECT_EQ(count_non_manifold_edges(out), 0);
    const io::MeshDiagnosis in = io::validate(o.input);
    if (in.boundary_edges == 0) {
        EXPECT_EQ(d.boundary_edges, 0) << "a closed input gave an output with boundary";
    }
    EXPECT_EQ(d.components, in.components) << "the output does not have the input's components";
    const eval::SurfaceProjector projector(o.input);
    const double diag = bounding_box_diagonal(o.input.points);
    double worst = 0.0;
    for (const Vec3& p : out.points)
        worst = std::max(worst, projector.distance(p));
    EXPECT_LE(worst, tolerance * diag) << "an output vertex is " << worst / diag << " diagonals from the input";
    // A face is flipped when its (Newell) normal disagrees with the input's normal both at the closest point to its
    // centroid and averaged over the closest points to its corners (a corner on a sharp edge may land across it).
    auto input_normal = [&](int face) { return Vec3(vector_area(o.input.points, o.input.faces[face]).normalized()); };
    int flipped = 0;
    for (const auto& f : out.faces) {
        const Vec3 n = vector_area(out.points, f);
        Vec3 c = Vec3::Zero(), ref = Vec3::Zero();
        for (std::size_t k = 0; k < f.size(); ++k) {
            c += (out.points[f[k]] - out.points[f[0]]) / static_cast<double>(f.size());
            ref += input_normal(projector.project(out.points[f[k]]).face);
        }
        c += out.points[f[0]];
        if (n.dot(ref) < 0.0 && n.dot(input_normal(projector.project(c).face)) < 0.0)
            ++flipped;
    }
    EXPECT_EQ(flipped, 0) << "faces turned against the input";
}

/// Either a valid remesh, or a refusal typed as a problem of the input or of the options whose message names it.
inline void expect_valid_or_refused(const Outcome& o, const std::string& named)
{
    if (o.result) {
        expect_valid_remesh(o);
        return;
    }
    EXPECT_TRUE(o.error_type == "InvalidInput" || o.error_type == "TopologyError") << o.error_type << ": " << o.error;
    EXPECT_NE(o.error.find(named), std::string::npos) << "the refusal does not name '" << named << "': " << o.error;
}

} // namespace remesh::test
