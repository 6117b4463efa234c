// Private to remesh_subdiv: limit stencils by refining per-vertex unit stencils with OpenSubdiv's PrimvarRefiner (Interpolate, then Limit).
#include "subdiv/stencils.h"

#include "subdiv/far_topology.h"
#include "subdiv/primvars.h"

#include <opensubdiv/far/primvarRefiner.h>

#include <vector>

namespace remesh::subdiv_detail {

namespace {

using PrimvarRefiner = Far::PrimvarRefinerReal<double>;

/// The stencils of the vertices of the last level (one unit stencil per control point at level 0).
std::vector<Stencil> refined_stencils(const Far::TopologyRefiner& refiner, int num_controls)
{
    std::vector<Stencil> current(num_controls);
    for (int v = 0; v < num_controls; ++v)
        current[v].terms = {{v, 1.0}};
    const PrimvarRefiner primvars(refiner);
    for (int level = 1; level <= refiner.GetMaxLevel(); ++level) {
        std::vector<Stencil> next(refiner.GetLevel(level).GetNumVertices());
        const Stencil* src = current.data();
        Stencil* dst = next.data();
        primvars.Interpolate(level, src, dst);
        for (auto& s : next)
            s.compact();
        current.swap(next);
    }
    return current;
}

} // namespace

Eigen::SparseMatrix<double> limit_stencil_matrix(const PolygonMesh& cage, const CreaseOptions& sharp, int levels,
                                                 std::vector<std::array<int, 4>>* faces)
{
    const int n = static_cast<int>(cage.num_vertices());
    std::vector<Stencil> limit;
    {
        FarDiagnostics diagnostics;
        const auto refiner = build_refiner(cage, sharp_tags(cage, sharp), sharp, levels, diagnostics);
        const std::vector<Stencil> refined = refined_stencils(*refiner, n);
        limit.resize(refined.size());
        const Stencil* src = refined.data();
        Stencil* dst = limit.data();
        PrimvarRefiner(*refiner).Limit(src, dst);
        diagnostics.throw_if_error("to compute limit stencils");
        if (faces) {
            const Far::TopologyLevel& last = refiner->GetLevel(refiner->GetMaxLevel());
            faces->resize(last.GetNumFaces());
            for (int f = 0; f < last.GetNumFaces(); ++f) {
                const Far::ConstIndexArray v = last.GetFaceVertices(f);
                (*faces)[f] = {v[0], v[1], v[2], v[3]};
            }
        }
    }
    std::vector<Eigen::Triplet<double>> entries;
    for (std::size_t row = 0; row < limit.size(); ++row) {
        limit[row].compact();
        for (const auto& [col, w] : limit[row].terms)
            if (w != 0.0)
                entries.emplace_back(static_cast<int>(row), col, w);
    }
    Eigen::SparseMatrix<double> a(static_cast<int>(limit.size()), n);
    a.setFromTriplets(entries.begin(), entries.end());
    return a;
}

} // namespace remesh::subdiv_detail
