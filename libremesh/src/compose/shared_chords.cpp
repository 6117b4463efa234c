// Separating chords that two regions draw between the same two boundary samples, so that stitching stays manifold (paper Section 7).
#include "remesh/compose/stitch.h"

#include "remesh/core/math.h"

#include <algorithm>
#include <map>
#include <unordered_map>

namespace remesh {
namespace {

struct ChordUse {
    int region = 0;
    int uses = 0; ///< faces of that region with this side: 2 for a chord inside it, 1 for a side on its boundary
    int a = -1, b = -1; ///< the side's two points in that region's mesh
};

/// Inserts point m between a and b in every face of `mesh` that has the side a - b (either way).
void insert_between(RegionMesh2D& mesh, int a, int b, int m)
{
    for (auto& face : mesh.faces)
        for (std::size_t i = 0; i < face.size(); ++i) {
            const int p = face[i], q = face[(i + 1) % face.size()];
            if ((p == a && q == b) || (p == b && q == a)) {
                face.insert(face.begin() + static_cast<long>(i) + 1, m);
                break;
            }
        }
}

} // namespace

int separate_shared_chords(const std::vector<RegionMesh2D*>& meshes, std::vector<LiftedRegion>& regions,
                           const std::function<Vec3(int, const Vec2&)>& lift)
{
    // Sides between two boundary samples, by the samples' ids, with their uses per region (in region order).
    std::unordered_map<std::uint64_t, std::vector<ChordUse>> sides;
    for (std::size_t r = 0; r < regions.size(); ++r) {
        const RegionMesh2D& mesh = *meshes[r];
        const RegionDomain& domain = *regions[r].domain;
        const auto sample = [&](int p) {
            const MeshPoint2D& point = mesh.points[p];
            return point.loop >= 0 ? domain.loops[point.loop].points[point.index].sample : -1;
        };
        std::map<std::pair<int, int>, int> seen; // points of this region -> index into the uses
        for (const auto& face : mesh.faces)
            for (std::size_t i = 0; i < face.size(); ++i) {
                const int p = face[i], q = face[(i + 1) % face.size()];
                const int sp = sample(p), sq = sample(q);
                if (sp < 0 || sq < 0 || sp == sq)
                    continue;
                auto& uses = sides[undirected_edge_key(sp, sq)];
                const auto key = std::minmax(p, q);
                if (const auto it = seen.find(key); it != seen.end() && uses[it->second].region == static_cast<int>(r)) {
                    ++uses[it->second].uses;
                    continue;
                }
                seen[key] = static_cast<int>(uses.size());
                uses.push_back({static_cast<int>(r), 1, p, q});
            }
    }
    int added = 0;
    std::vector<std::pair<std::uint64_t, std::vector<ChordUse>>> conflicts;
    for (auto& [key, uses] : sides) {
        int total = 0;
        for (const ChordUse& u : uses)
            total += u.uses;
        if (total > 2)
            conflicts.emplace_back(key, uses);
    }
    std::sort(conflicts.begin(), conflicts.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    for (auto& [key, uses] : conflicts) {
        (void)key;
        std::sort(uses.begin(), uses.end(), [](const ChordUse& x, const ChordUse& y) { return x.region < y.region; });
        const bool on_a_boundary = std::any_of(uses.begin(), uses.end(), [](const ChordUse& u) { return u.uses == 1; });
        bool kept = on_a_boundary;
        for (const ChordUse& u : uses) {
            if (u.uses != 2)
                continue;
            if (!kept) { // the first region's chord stays
                kept = true;
                continue;
            }
            RegionMesh2D& mesh = *meshes[u.region];
            const Vec2 uv = 0.5 * (mesh.points[u.a].uv + mesh.points[u.b].uv);
            const int m = static_cast<int>(mesh.points.size());
            mesh.points.push_back({uv, -1, -1});
            regions[u.region].positions.push_back(lift(u.region, uv));
            insert_between(mesh, u.a, u.b, m);
            ++added;
        }
    }
    return added;
}

} // namespace remesh
