// Flat per-face arrays of the input for the VSA loops: normals, areas, adjacency and components (paper Section 3).
#include "face_data.h"

#include <Eigen/Geometry>

namespace remesh::segment_detail {
namespace {

void label_components(FaceData& data)
{
    const int n = data.size();
    data.component.assign(n, -1);
    std::vector<int> stack;
    for (int start = 0; start < n; ++start) {
        if (data.component[start] >= 0)
            continue;
        const int id = data.num_components++;
        data.component[start] = id;
        stack.assign(1, start);
        while (!stack.empty()) {
            const int f = stack.back();
            stack.pop_back();
            for (int g : data.adjacent[f])
                if (g >= 0 && data.component[g] < 0) {
                    data.component[g] = id;
                    stack.push_back(g);
                }
        }
    }
}

} // namespace

FaceData compute_face_data(const TriMesh& mesh)
{
    FaceData data;
    const auto n = mesh.n_faces();
    data.normal.resize(n);
    data.area.resize(n);
    data.centroid.resize(n);
    data.adjacent.resize(n);
    for (auto f : mesh.faces()) {
        std::array<Vec3, 3> p;
        int k = 0;
        for (auto h : mesh.fh_range(f)) {
            p[k] = to_eigen(mesh.point(mesh.from_vertex_handle(h)));
            const auto g = mesh.opposite_face_handle(h);
            data.adjacent[f.idx()][k] = g.is_valid() ? g.idx() : -1;
            if (++k == 3)
                break;
        }
        const Vec3 cross = (p[1] - p[0]).cross(p[2] - p[0]);
        const double twice_area = cross.norm();
        data.area[f.idx()] = 0.5 * twice_area;
        data.normal[f.idx()] = twice_area > 0.0 ? Vec3(cross / twice_area) : Vec3::Zero();
        data.centroid[f.idx()] = (p[0] + p[1] + p[2]) / 3.0;
        data.total_area += data.area[f.idx()];
    }
    label_components(data);
    return data;
}

std::vector<Vec3> weighted_normal_sums(const FaceData& faces, const std::vector<int>& labels, int num_regions)
{
    std::vector<Vec3> sums(num_regions, Vec3::Zero());
    for (int f = 0; f < faces.size(); ++f)
        if (labels[f] >= 0)
            sums[labels[f]] += faces.area[f] * faces.normal[f];
    return sums;
}

} // namespace remesh::segment_detail
