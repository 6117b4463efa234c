// Flat per-face arrays of the input (unit normals, areas, centroids, edge neighbours, components) for the VSA loops (paper Section 3).
#pragma once

#include "remesh/core/mesh.h"

#include <array>
#include <span>
#include <vector>

namespace remesh::segment_detail {

/// The faces of a triangle mesh, or the clusters of faces that stand for them on the coarse level of a large
/// input (cluster_faces): a cluster's area is its projected area |sum a n| and its normal that sum's direction, so
/// that area * |normal - N|^2 plus the cluster's share of energy_floor is its faces' L2,1 energy for every proxy N.
struct FaceData {
    std::vector<Vec3> normal;                ///< unit normal (zero for a degenerate face)
    std::vector<double> area;
    std::vector<Vec3> centroid;
    std::vector<std::array<int, 3>> adjacent; ///< the faces across the three edges, -1 on the mesh boundary (faces only)
    std::vector<int> neighbour_start, neighbour_list; ///< clusters only: each one's neighbours, in compressed rows
    std::vector<int> component;              ///< connected component of every face (through edges)
    int num_components = 0;
    double total_area = 0.0;                 ///< the faces' area (for clusters too)
    double energy_floor = 0.0;               ///< clusters: the L2,1 energy within them, 2 sum (area - |sum a n|); faces: 0

    int size() const { return static_cast<int>(area.size()); }
    /// The faces across f's edges (-1: none), or the clusters beside cluster f.
    std::span<const int> neighbours(int f) const
    {
        if (neighbour_start.empty())
            return adjacent[f];
        return {neighbour_list.data() + neighbour_start[f], neighbour_list.data() + neighbour_start[f + 1]};
    }
};

/// Faces grouped into connected clusters of at most `size` faces whose normals stay close to the cluster's mean (breadth
/// first from the first face not yet in one), the coarse level of a large input's segmentation.
struct FaceClusters {
    std::vector<int> cluster_of; ///< the cluster of every face
    FaceData clusters;
};
FaceClusters cluster_faces(const FaceData& faces, int size);

/// Computes the face arrays from the mesh points (OpenMesh's stored normals are not relied on).
FaceData compute_face_data(const TriMesh& mesh);

/// The area-weighted normal sum of every region: sum_f area_f * n_f over the faces labeled r.
std::vector<Vec3> weighted_normal_sums(const FaceData& faces, const std::vector<int>& labels, int num_regions);

} // namespace remesh::segment_detail
