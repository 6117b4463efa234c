// The L2,1 energy of a labeling recomputed from OpenMesh's own normals and areas, independent of the library's face arrays (tests of paper Section 3).
#pragma once

#include "remesh/core/mesh.h"

#include <vector>

namespace remesh::test {

inline double l21_energy_from_openmesh(const TriMesh& mesh, const std::vector<int>& labels, int regions)
{
    std::vector<Vec3> sums(regions, Vec3::Zero());
    std::vector<Vec3> normals;
    std::vector<double> areas;
    for (auto f : mesh.faces()) {
        normals.push_back(to_eigen(mesh.calc_face_normal(f)));
        areas.push_back(mesh.calc_face_area(f));
        sums[labels[f.idx()]] += areas.back() * normals.back();
    }
    double e = 0.0;
    for (auto f : mesh.faces())
        e += areas[f.idx()] * (normals[f.idx()] - sums[labels[f.idx()]].normalized()).squaredNorm();
    return e;
}

} // namespace remesh::test
