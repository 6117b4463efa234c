// Flat per-face arrays of the input (unit normals, areas, centroids, edge neighbours, components) for the VSA loops (paper Section 3).
#pragma once

#include "remesh/core/mesh.h"

#include <array>
#include <vector>

namespace remesh::segment_detail {

struct FaceData {
    std::vector<Vec3> normal;                ///< unit normal (zero for a degenerate face)
    std::vector<double> area;
    std::vector<Vec3> centroid;
    std::vector<std::array<int, 3>> adjacent; ///< the faces across the three edges, -1 on the mesh boundary
    std::vector<int> component;              ///< connected component of every face (through edges)
    int num_components = 0;
    double total_area = 0.0;

    int size() const { return static_cast<int>(area.size()); }
};

/// Computes the face arrays from the mesh points (OpenMesh's stored normals are not relied on).
FaceData compute_face_data(const TriMesh& mesh);

/// The area-weighted normal sum of every region: sum_f area_f * n_f over the faces labeled r.
std::vector<Vec3> weighted_normal_sums(const FaceData& faces, const std::vector<int>& labels, int num_regions);

} // namespace remesh::segment_detail
