// Core mesh types: conversion between the indexed polygon mesh and the half-edge triangle mesh.
#include "remesh/core/mesh.h"

#include "remesh/core/errors.h"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <string>
#include <unordered_set>

namespace remesh {

double bounding_box_diagonal(const std::vector<Vec3>& points)
{
    if (points.empty())
        return 0.0;
    Vec3 lo = points.front(), hi = points.front();
    for (const Vec3& p : points) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    return (hi - lo).norm();
}

double bounding_box_diagonal(const TriMesh& mesh)
{
    if (mesh.n_vertices() == 0)
        return 0.0;
    Vec3 lo = to_eigen(mesh.point(*mesh.vertices_begin()));
    Vec3 hi = lo;
    for (auto v : mesh.vertices()) {
        const Vec3 p = to_eigen(mesh.point(v));
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    return (hi - lo).norm();
}

namespace {

/// A triangle of the fan triangulation, with the polygon face it came from.
struct Triangle {
    std::array<int, 3> v;
    int face;
};

std::string face_text(const PolygonMesh& in, int f)
{
    std::string s = "face " + std::to_string(f) + " (vertices";
    for (int v : in.faces[f])
        s += " " + std::to_string(v);
    return s + ")";
}

/// Fan-triangulates every face from its first vertex; InvalidInput for short faces and bad indices.
std::vector<Triangle> fan_triangles(const PolygonMesh& in)
{
    const int nv = static_cast<int>(in.points.size());
    std::vector<Triangle> triangles;
    triangles.reserve(in.faces.size());
    for (std::size_t f = 0; f < in.faces.size(); ++f) {
        const auto& face = in.faces[f];
        if (face.size() < 3)
            throw InvalidInput("face " + std::to_string(f) + " has fewer than three vertices");
        for (int v : face)
            if (v < 0 || v >= nv)
                throw InvalidInput("face " + std::to_string(f) + " refers to vertex " + std::to_string(v) +
                                   " which does not exist (" + std::to_string(nv) + " vertices)");
        for (std::size_t k = 1; k + 1 < face.size(); ++k)
            triangles.push_back({{face[0], face[k], face[k + 1]}, static_cast<int>(f)});
    }
    return triangles;
}

/// Disjoint sets over triangle corners (3 t + k), for the fans around each vertex.
int find_root(std::vector<int>& parent, int x)
{
    while (parent[x] != x)
        x = parent[x] = parent[parent[x]];
    return x;
}

/// Throws TopologyError for a triangle OpenMesh's add_face would refuse (so it never logs): a repeated vertex, a
/// directed edge used twice (a non-manifold edge or inconsistent orientation), or a vertex whose triangles form more
/// than one fan.
void check_manifold(const PolygonMesh& in, const std::vector<Triangle>& triangles)
{
    // Every corner's edge to the next corner, keyed by its two vertices in either order, with the corner and the
    // direction (bit 0: from the larger vertex): after sorting, the uses of one edge are adjacent.
    const auto key = [](int a, int b) {
        return std::uint64_t(std::uint32_t(std::min(a, b))) << 32 | std::uint32_t(std::max(a, b));
    };
    std::vector<std::pair<std::uint64_t, std::int64_t>> uses;
    uses.reserve(3 * triangles.size());
    for (std::size_t t = 0; t < triangles.size(); ++t) {
        const auto& v = triangles[t].v;
        if (v[0] == v[1] || v[1] == v[2] || v[2] == v[0])
            throw TopologyError(face_text(in, triangles[t].face) + " repeats a vertex (degenerate face)");
        for (int k = 0; k < 3; ++k) {
            const int a = v[k], b = v[(k + 1) % 3];
            uses.emplace_back(key(a, b), std::int64_t(3 * t + k) << 1 | (a > b ? 1 : 0));
        }
    }
    std::sort(uses.begin(), uses.end());
    const auto corner = [](std::int64_t use) { return static_cast<int>(use >> 1); };
    std::vector<int> parent(3 * triangles.size());
    std::iota(parent.begin(), parent.end(), 0);
    const auto corner_of = [&](int c, int k) { return 3 * (c / 3) + (c % 3 + k) % 3; };
    for (std::size_t i = 0; i < uses.size();) {
        std::size_t j = i + 1;
        while (j < uses.size() && uses[j].first == uses[i].first)
            ++j;
        // Two uses in the same direction: a non-manifold edge (three or more uses always have such a pair) or
        // inconsistent orientation.
        for (std::size_t p = i; p < j; ++p)
            for (std::size_t q = p + 1; q < j; ++q)
                if ((uses[p].second & 1) == (uses[q].second & 1)) {
                    const auto& edge = triangles[corner(uses[q].second) / 3].v;
                    const int a = edge[corner(uses[q].second) % 3], b = edge[(corner(uses[q].second) + 1) % 3];
                    throw TopologyError(face_text(in, triangles[corner(uses[q].second) / 3].face) + " uses edge (" +
                                        std::to_string(a) + ", " + std::to_string(b) + ") in the same direction as " +
                                        face_text(in, triangles[corner(uses[p].second) / 3].face) +
                                        ": non-manifold edge or inconsistent orientation");
                }
        if (j - i == 2) {
            // Join the corners of the two triangles at both ends of the edge: one corner starts a -> b, the other
            // b -> a; a is the first's corner and the second's next, b the first's next and the second's corner.
            const int c = corner(uses[i].second), twin = corner(uses[i + 1].second);
            parent[find_root(parent, c)] = find_root(parent, corner_of(twin, 1));
            parent[find_root(parent, corner_of(c, 1))] = find_root(parent, twin);
        }
        i = j;
    }
    std::vector<int> fan(in.points.size(), -1);
    for (std::size_t c = 0; c < parent.size(); ++c) {
        const int v = triangles[c / 3].v[c % 3];
        const int root = find_root(parent, static_cast<int>(c));
        if (fan[v] < 0)
            fan[v] = root;
        else if (fan[v] != root)
            throw TopologyError(face_text(in, triangles[c / 3].face) + " touches vertex " + std::to_string(v) +
                                " of another fan of faces: non-manifold vertex");
    }
}

} // namespace

TriMesh build_trimesh(const PolygonMesh& in)
{
    const std::vector<Triangle> triangles = fan_triangles(in);
    check_manifold(in, triangles);
    TriMesh mesh;
    mesh.reserve(in.points.size(), 3 * triangles.size(), triangles.size());
    std::vector<TriMesh::VertexHandle> vh;
    vh.reserve(in.points.size());
    for (const Vec3& p : in.points)
        vh.push_back(mesh.add_vertex(to_openmesh(p)));
    for (const Triangle& t : triangles) {
        const auto fh = mesh.add_face(vh[t.v[0]], vh[t.v[1]], vh[t.v[2]]);
        if (!fh.is_valid()) // not expected after check_manifold
            throw TopologyError(face_text(in, t.face) + " cannot be added to the half-edge mesh");
    }
    mesh.update_face_normals();
    return mesh;
}

PolygonMesh to_polygon_mesh(const TriMesh& mesh)
{
    PolygonMesh out;
    out.points.reserve(mesh.n_vertices());
    for (auto v : mesh.vertices())
        out.points.push_back(to_eigen(mesh.point(v)));
    out.faces.reserve(mesh.n_faces());
    for (auto f : mesh.faces()) {
        std::vector<int> face;
        for (auto v : mesh.fv_range(f))
            face.push_back(v.idx());
        out.faces.push_back(std::move(face));
    }
    return out;
}

void check_feature_edges(const PolygonMesh& mesh, const char* stage)
{
    const auto n = static_cast<std::int64_t>(mesh.points.size());
    const auto key = [](std::int64_t a, std::int64_t b) { return std::min(a, b) << 32 | std::max(a, b); };
    std::unordered_set<std::int64_t> sides;
    for (const auto& face : mesh.faces)
        for (std::size_t i = 0; i < face.size(); ++i)
            sides.insert(key(face[i], face[(i + 1) % face.size()]));
    for (std::size_t e = 0; e < mesh.feature_edges.size(); ++e) {
        const auto [a, b] = mesh.feature_edges[e];
        const bool in_range = a >= 0 && a < n && b >= 0 && b < n && a != b;
        if (!in_range || !sides.count(key(a, b)))
            throw Error(std::string(stage) + ": feature edge " + std::to_string(e) + " (" + std::to_string(a) + ", " +
                        std::to_string(b) + ") " + (in_range ? "is no side of a face" : "refers to a vertex out of range") +
                        " (" + std::to_string(n) + " vertices)");
    }
}

} // namespace remesh
