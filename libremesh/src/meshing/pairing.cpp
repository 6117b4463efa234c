// Neighbouring triangles and pentagons joined and split into quads, in a region's planar mesh and across regions in the stitched mesh (beyond the paper's Section 7).
#include "remesh/core/element_energy.h"
#include "remesh/core/errors.h"
#include "remesh/core/math.h"
#include "remesh/meshing/pairing.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <numbers>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace remesh {
namespace {

struct Split {
    double score = kInf;                 ///< sum of E_q of its quads
    std::vector<std::vector<int>> quads; ///< as vertex ids
};

using EdgeMap = std::unordered_map<std::uint64_t, std::vector<int>>; ///< undirected edge -> faces that have it

/// Splits polygons (given by vertex ids) into quads by diagonals; `uv` gives the planar position of an id.
class QuadSplitter {
public:
    using Positions = std::function<Vec2(int)>;

    QuadSplitter(Positions uv, const EdgeMap& edges, const PairingOptions& options)
        : uv_(std::move(uv)), edges_(edges), options_(options)
    {
    }

    /// Energy of a quad (by vertex ids), infinity unless every interior angle lies in the allowed range.
    double quad_score(const std::vector<int>& q) const
    {
        const std::vector<Vec2> p = positions(q);
        if (!(signed_area(std::span<const Vec2>(p)) > 0.0))
            return kInf;
        for (double a : interior_angles(std::span<const Vec2>(p)))
            if (!(a >= options_.min_angle_deg * kRadPerDeg && a <= options_.max_angle_deg * kRadPerDeg))
                return kInf;
        return element_energy(std::span<const Vec2>(p), options_.energy).energy;
    }

    /// The selection's rating of a face (by vertex ids): equation (2) for a quad, the angle measure for a triangle
    /// or pentagon, T-joints recognized.
    double face_energy(const std::vector<int>& f) const
    {
        const std::vector<Vec2> p = positions(f);
        return element_energy(std::span<const Vec2>(p), options_.energy).energy;
    }

    /// The split of an even polygon into quads (by diagonals) of least total energy.
    Split best(const std::vector<int>& poly) const
    {
        const int n = static_cast<int>(poly.size());
        Split s;
        if (n == 4) {
            s.score = quad_score(poly);
            if (s.score < kInf)
                s.quads.push_back(poly);
            return s;
        }
        // A diagonal from corner i to corner i + j (j odd) leaves two even parts of at least four corners.
        for (int i = 0; i < n; ++i)
            for (int j = 3; j <= n - 3; j += 2) {
                if (edges_.count(undirected_edge_key(poly[i], poly[(i + j) % n])))
                    continue; // the two corners are joined elsewhere already: no second edge between them
                std::vector<int> a, b;
                for (int k = 0; k <= j; ++k)
                    a.push_back(poly[(i + k) % n]);
                for (int k = j; k <= n; ++k)
                    b.push_back(poly[(i + k) % n]);
                const Split sa = best(a);
                if (!(sa.score < s.score))
                    continue;
                const Split sb = best(b);
                const double score = sa.score + sb.score;
                if (score < s.score) {
                    s.score = score;
                    s.quads = sa.quads;
                    s.quads.insert(s.quads.end(), sb.quads.begin(), sb.quads.end());
                }
            }
        return s;
    }

private:
    std::vector<Vec2> positions(const std::vector<int>& ids) const
    {
        std::vector<Vec2> p;
        p.reserve(ids.size());
        for (int v : ids)
            p.push_back(uv_(v));
        return p;
    }

    Positions uv_;
    const EdgeMap& edges_;
    const PairingOptions& options_;
};

void check_options(const PairingOptions& options, const char* who)
{
    if (!(options.min_angle_deg >= 0.0 && options.min_angle_deg < options.max_angle_deg && options.max_angle_deg <= 180.0))
        throw InvalidInput(std::string(who) + ": the quad angle range must lie within [0, 180] degrees");
}

/// Undirected edge -> the faces that have it. Throws InvalidInput for a vertex index outside [0, point_count).
EdgeMap edge_map(const std::vector<std::vector<int>>& faces, int point_count, const char* who)
{
    EdgeMap edges;
    for (int f = 0; f < static_cast<int>(faces.size()); ++f)
        for (std::size_t k = 0; k < faces[f].size(); ++k) {
            const int a = faces[f][k], b = faces[f][(k + 1) % faces[f].size()];
            if (a < 0 || a >= point_count || b < 0 || b >= point_count)
                throw InvalidInput(std::string(who) + ": face " + std::to_string(f) + " has a vertex index out of range");
            edges[undirected_edge_key(a, b)].push_back(f);
        }
    return edges;
}

bool is_odd(const std::vector<int>& face) { return face.size() == 3 || face.size() == 5; }

/// Calls visit(f, g, a, b) for every two odd faces f < g that share the edge a -> b of f, and no other face.
template <class Visit>
void for_each_odd_pair(const std::vector<std::vector<int>>& faces, const EdgeMap& edges, Visit&& visit)
{
    for (int f = 0; f < static_cast<int>(faces.size()); ++f) {
        if (!is_odd(faces[f]))
            continue;
        for (std::size_t k = 0; k < faces[f].size(); ++k) {
            const int a = faces[f][k], b = faces[f][(k + 1) % faces[f].size()];
            const std::vector<int>& both = edges.at(undirected_edge_key(a, b));
            if (both.size() != 2)
                continue; // a boundary edge (or a broken one): it stays
            const int g = both[0] == f ? both[1] : both[0];
            if (g > f && is_odd(faces[g]))
                visit(f, g, a, b);
        }
    }
}

/// A replacement of face f (and g, unless g < 0) by quads, and its energy change.
struct Candidate {
    double score;
    int f, g;
    std::vector<std::vector<int>> quads;
};

/// Applies the candidates, the largest energy drop first, each face in one at most, those `accept` lets through;
/// counts them in `result`. With `regions` (one per face), the quads take the region of their candidate's f.
void apply_best_first(std::vector<std::vector<int>>& faces, std::vector<int>* regions, std::vector<Candidate>& candidates,
                      const std::function<bool(const Candidate&)>& accept, PairingResult& result)
{
    std::sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) {
        return x.score != y.score ? x.score < y.score : std::pair(x.f, x.g) < std::pair(y.f, y.g);
    });
    std::vector<char> used(faces.size(), 0);
    std::vector<std::vector<int>> added;
    std::vector<int> added_regions;
    for (Candidate& c : candidates) {
        if (used[c.f] || (c.g >= 0 && used[c.g]) || !accept(c))
            continue;
        used[c.f] = 1;
        if (c.g >= 0)
            used[c.g] = 1;
        ++(c.g >= 0 ? result.pairs : result.splits);
        for (auto& q : c.quads) {
            added.push_back(std::move(q));
            if (regions)
                added_regions.push_back((*regions)[c.f]);
        }
    }
    if (added.empty())
        return;
    std::vector<std::vector<int>> kept;
    std::vector<int> kept_regions;
    for (std::size_t f = 0; f < faces.size(); ++f)
        if (!used[f]) {
            kept.push_back(std::move(faces[f]));
            if (regions)
                kept_regions.push_back((*regions)[f]);
        }
    kept.insert(kept.end(), std::make_move_iterator(added.begin()), std::make_move_iterator(added.end()));
    faces = std::move(kept);
    if (regions) {
        kept_regions.insert(kept_regions.end(), added_regions.begin(), added_regions.end());
        *regions = std::move(kept_regions);
    }
}

} // namespace

PairingResult pair_irregular_faces(RegionMesh2D& mesh, const PairingOptions& options)
{
    check_options(options, "pair_irregular_faces");
    PairingResult result;
    const EdgeMap edge_faces = edge_map(mesh.faces, static_cast<int>(mesh.points.size()), "pair_irregular_faces");
    const QuadSplitter splitter([&mesh](int v) { return mesh.points[v].uv; }, edge_faces, options);
    std::vector<Candidate> candidates;
    for (int f = 0; f < static_cast<int>(mesh.faces.size()); ++f) {
        const auto& face = mesh.faces[f];
        if (face.size() >= 6 && face.size() <= 8 && face.size() % 2 == 0) {
            // An even face of T-joints (a quad with two, a pentagon with one and its neighbour's) splits alone.
            Split s = splitter.best(face);
            const double gain = s.score - splitter.face_energy(face);
            if (gain < 0.0)
                candidates.push_back({gain, f, -1, std::move(s.quads)});
        }
    }
    for_each_odd_pair(mesh.faces, edge_faces, [&](int f, int g, int a, int b) {
        const std::vector<int> joined = join_faces(mesh.faces[f], mesh.faces[g], a, b);
        if (joined.empty() || joined.size() > 8)
            return;
        Split s = splitter.best(joined);
        const double gain = s.score - splitter.face_energy(mesh.faces[f]) - splitter.face_energy(mesh.faces[g]);
        if (gain < 0.0)
            candidates.push_back({gain, f, g, std::move(s.quads)});
    });
    apply_best_first(mesh.faces, nullptr, candidates, [](const Candidate&) { return true; }, result);
    return result;
}

PairingResult pair_odd_faces_across_regions(PolygonMesh& mesh, const PairingOptions& options)
{
    check_options(options, "pair_odd_faces_across_regions");
    PairingResult result;
    if (mesh.face_region.size() != mesh.faces.size())
        return result; // no regions: nothing is "across"
    const int n = static_cast<int>(mesh.points.size());
    const EdgeMap edge_faces = edge_map(mesh.faces, n, "pair_odd_faces_across_regions");
    std::unordered_set<std::uint64_t> features;
    for (const auto& [a, b] : mesh.feature_edges)
        features.insert(undirected_edge_key(a, b));
    std::vector<int> valence(n, 0);
    for (const auto& entry : edge_faces) {
        const auto [a, b] = edge_key_vertices(entry.first);
        ++valence[a];
        ++valence[b];
    }

    std::vector<Candidate> candidates;
    for_each_odd_pair(mesh.faces, edge_faces, [&](int f, int g, int a, int b) {
        const std::vector<int>& face = mesh.faces[f];
        if (mesh.face_region[g] == mesh.face_region[f] || features.count(undirected_edge_key(a, b)))
            return; // one region (the planar pass decides) or a sharp feature (it stays)
        const double bend = angle_between(doubled_vector_area(mesh.points, face), doubled_vector_area(mesh.points, mesh.faces[g]));
        if (!(bend <= options.max_dihedral_deg * kRadPerDeg))
            return; // the union is too far from flat for quads across it
        const std::vector<int> joined = join_faces(face, mesh.faces[g], a, b);
        if (joined.empty() || joined.size() > 8)
            return;
        // Both faces and the quads are rated in the plane that fits the union best.
        std::vector<Vec3> corners;
        for (int v : joined)
            corners.push_back(mesh.points[v]);
        const std::vector<Vec2> flat = project_to_plane(std::span<const Vec3>(corners));
        std::unordered_map<int, Vec2> uv;
        for (std::size_t i = 0; i < joined.size(); ++i)
            uv[joined[i]] = flat[i];
        const QuadSplitter splitter([&uv](int v) { return uv.at(v); }, edge_faces, options);
        Split s = splitter.best(joined);
        if (!(s.score < kInf))
            return;
        // The two ends of the removed edge keep three edges at least.
        for (int end : {a, b}) {
            int in_quads = 0;
            for (const auto& q : s.quads)
                in_quads += std::count(q.begin(), q.end(), end) > 0;
            if (valence[end] - 1 + (in_quads - 1) < 3)
                return;
        }
        const double gain = s.score - splitter.face_energy(face) - splitter.face_energy(mesh.faces[g]);
        if (gain < 0.0)
            candidates.push_back({gain, f, g, std::move(s.quads)});
    });
    // No two pairs may add the same diagonal.
    std::unordered_set<std::uint64_t> added_edges;
    const auto new_diagonals_only = [&](const Candidate& c) {
        std::vector<std::uint64_t> diagonals;
        for (const auto& q : c.quads)
            for (std::size_t k = 0; k < q.size(); ++k) {
                const std::uint64_t key = undirected_edge_key(q[k], q[(k + 1) % q.size()]);
                if (!edge_faces.count(key))
                    diagonals.push_back(key);
            }
        if (std::any_of(diagonals.begin(), diagonals.end(), [&](std::uint64_t d) { return added_edges.count(d) > 0; }))
            return false;
        added_edges.insert(diagonals.begin(), diagonals.end());
        return true;
    };
    apply_best_first(mesh.faces, &mesh.face_region, candidates, new_diagonals_only, result);
    return result;
}

} // namespace remesh
