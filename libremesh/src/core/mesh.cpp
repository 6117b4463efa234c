// Core mesh types: conversion between the indexed polygon mesh and the half-edge triangle mesh.
#include "remesh/core/mesh.h"

#include "remesh/core/errors.h"

#include <algorithm>
#include <string>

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

TriMesh build_trimesh(const PolygonMesh& in)
{
    TriMesh mesh;
    mesh.reserve(in.points.size(), 3 * in.faces.size(), 2 * in.faces.size());
    std::vector<TriMesh::VertexHandle> vh;
    vh.reserve(in.points.size());
    for (const Vec3& p : in.points)
        vh.push_back(mesh.add_vertex(to_openmesh(p)));
    const int nv = static_cast<int>(in.points.size());
    for (std::size_t f = 0; f < in.faces.size(); ++f) {
        const auto& face = in.faces[f];
        if (face.size() < 3)
            throw InvalidInput("face " + std::to_string(f) + " has fewer than three vertices");
        for (int v : face)
            if (v < 0 || v >= nv)
                throw InvalidInput("face " + std::to_string(f) + " refers to vertex " + std::to_string(v) +
                                   " which does not exist (" + std::to_string(nv) + " vertices)");
        for (std::size_t k = 1; k + 1 < face.size(); ++k) {
            const auto fh = mesh.add_face(vh[face[0]], vh[face[k]], vh[face[k + 1]]);
            if (!fh.is_valid())
                throw TopologyError("face " + std::to_string(f) + " (vertices " + std::to_string(face[0]) + ", " +
                                    std::to_string(face[k]) + ", " + std::to_string(face[k + 1]) +
                                    ") cannot be added: non-manifold edge or vertex, or inconsistent orientation");
        }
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

} // namespace remesh
