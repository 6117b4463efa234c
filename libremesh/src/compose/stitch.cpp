// Stitching of the per-region planar meshes into one conforming 3D polygon mesh, and feature-arc detection (paper Section 7).
#include "remesh/compose/stitch.h"

#include "remesh/core/errors.h"
#include "remesh/core/math.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <unordered_map>

namespace remesh {

namespace {

/// Removes consecutive repeated vertices (cyclically) of a face.
std::vector<int> without_repeats(const std::vector<int>& face)
{
    std::vector<int> out;
    out.reserve(face.size());
    for (int v : face)
        if (out.empty() || out.back() != v)
            out.push_back(v);
    while (out.size() > 1 && out.front() == out.back())
        out.pop_back();
    return out;
}

/// Removes the faces marked in `dropped` (with their region labels).
void drop_faces(PolygonMesh& m, const std::vector<bool>& dropped)
{
    std::vector<std::vector<int>> faces;
    std::vector<int> regions;
    for (std::size_t f = 0; f < m.faces.size(); ++f) {
        if (dropped[f])
            continue;
        faces.push_back(std::move(m.faces[f]));
        if (!m.face_region.empty())
            regions.push_back(m.face_region[f]);
    }
    m.faces = std::move(faces);
    m.face_region = std::move(regions);
}

/// Removes every pair of faces that have the same vertices in opposite cyclic order. Two adjacent regions
/// can each cut off the same shared boundary sample with a chord between its two neighbours; the two
/// triangles then close up into a pillow glued onto the surface along the chord. Dropping both leaves the
/// two faces beside the chord sharing it in opposite directions, and the cut-off sample unused. A feature
/// chain through a dropped sample is rejoined across it.
void cancel_pillows(PolygonMesh& m)
{
    std::unordered_map<std::uint64_t, std::vector<int>> by_edge; // lowest directed edge of the face's cycle
    auto canonical = [&](const std::vector<int>& f) {
        // The face's cycle starting at its smallest vertex, read forwards.
        const auto it = std::min_element(f.begin(), f.end());
        std::vector<int> c(it, f.end());
        c.insert(c.end(), f.begin(), it);
        return c;
    };
    std::vector<std::vector<int>> cycles(m.faces.size());
    for (std::size_t f = 0; f < m.faces.size(); ++f) {
        cycles[f] = canonical(m.faces[f]);
        by_edge[directed_edge_key(cycles[f][0], cycles[f][1])].push_back(static_cast<int>(f));
    }
    std::vector<bool> removed(m.faces.size(), false);
    for (std::size_t f = 0; f < m.faces.size(); ++f) {
        if (removed[f])
            continue;
        std::vector<int> reversed(cycles[f].rbegin(), cycles[f].rend());
        reversed = canonical(reversed);
        const auto it = by_edge.find(directed_edge_key(reversed[0], reversed[1]));
        if (it == by_edge.end())
            continue;
        for (int g : it->second)
            if (!removed[g] && g != static_cast<int>(f) && cycles[g] == reversed) {
                removed[f] = removed[g] = true;
                break;
            }
    }
    if (std::find(removed.begin(), removed.end(), true) == removed.end())
        return;
    drop_faces(m, removed);
    std::vector<bool> used(m.points.size(), false);
    for (const auto& face : m.faces)
        for (int v : face)
            used[v] = true;
    // Rejoin feature chains a - v - b through an unused v as a - b.
    std::unordered_map<int, std::vector<int>> around_unused;
    std::vector<std::array<int, 2>> features;
    for (const auto& e : m.feature_edges) {
        if (used[e[0]] && used[e[1]])
            features.push_back(e);
        for (int k = 0; k < 2; ++k)
            if (!used[e[k]] && used[e[1 - k]])
                around_unused[e[k]].push_back(e[1 - k]);
    }
    for (const auto& [v, ends] : around_unused)
        if (ends.size() == 2 && ends[0] != ends[1])
            features.push_back({ends[0], ends[1]});
    m.feature_edges = std::move(features);
}

/// Whether a face cycle has no repeated vertex and at least three vertices.
bool simple_cycle(const std::vector<int>& f)
{
    if (f.size() < 3)
        return false;
    std::vector<int> sorted(f);
    std::sort(sorted.begin(), sorted.end());
    return std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end();
}

/// The edges shorter than `length`, shortest first (each once, its lower vertex first).
std::vector<std::array<int, 2>> short_edges(const PolygonMesh& m, double length)
{
    std::vector<std::array<int, 2>> edges;
    for (const auto& f : m.faces)
        for (std::size_t i = 0; i < f.size(); ++i) {
            const int a = f[i], b = f[(i + 1) % f.size()];
            if (a < b && (m.points[a] - m.points[b]).norm() < length)
                edges.push_back({a, b});
        }
    std::sort(edges.begin(), edges.end(), [&](const auto& x, const auto& y) {
        return (m.points[x[0]] - m.points[x[1]]).squaredNorm() < (m.points[y[0]] - m.points[y[1]]).squaredNorm();
    });
    return edges;
}

/// A collapse of vertex `gone` into `keep` as proposed: the live faces around either, each as it would become,
/// and whether it vanishes (a triangle on the edge).
struct Collapse {
    std::vector<int> around;
    std::vector<std::vector<int>> updated;
    std::vector<bool> vanishes;
};

/// The collapse of `gone` into `keep`, or nothing when a face around would stop being a simple polygon.
std::optional<Collapse> propose_collapse(const PolygonMesh& m, int keep, int gone, const std::vector<std::vector<int>>& vertex_faces,
                                         const std::vector<bool>& dead)
{
    Collapse c;
    c.around = vertex_faces[keep];
    c.around.insert(c.around.end(), vertex_faces[gone].begin(), vertex_faces[gone].end());
    std::sort(c.around.begin(), c.around.end());
    c.around.erase(std::unique(c.around.begin(), c.around.end()), c.around.end());
    c.around.erase(std::remove_if(c.around.begin(), c.around.end(), [&](int f) { return dead[f]; }), c.around.end());
    bool ok = true;
    for (int f : c.around) {
        std::vector<int> face = m.faces[f];
        for (int& v : face)
            if (v == gone)
                v = keep;
        face = without_repeats(face);
        const bool on_edge = face.size() + 1 == m.faces[f].size();
        c.vanishes.push_back(face.size() < 3 && on_edge);
        if (!c.vanishes.back() && !simple_cycle(face))
            ok = false;
        c.updated.push_back(std::move(face));
    }
    if (!ok)
        return std::nullopt;
    return c;
}

/// Whether the faces of a collapse stay an oriented manifold among themselves and with their neighbours.
bool keeps_manifold(const PolygonMesh& m, const Collapse& c, const std::vector<std::vector<int>>& vertex_faces,
                    const std::vector<bool>& dead)
{
    std::unordered_map<std::uint64_t, int> directed, undirected;
    std::vector<int> neighbourhood;
    for (int f : c.around)
        for (int v : m.faces[f])
            for (int g : vertex_faces[v])
                if (!dead[g])
                    neighbourhood.push_back(g);
    std::sort(neighbourhood.begin(), neighbourhood.end());
    neighbourhood.erase(std::unique(neighbourhood.begin(), neighbourhood.end()), neighbourhood.end());
    bool ok = true;
    for (int g : neighbourhood) {
        const auto it = std::lower_bound(c.around.begin(), c.around.end(), g);
        const bool changed = it != c.around.end() && *it == g;
        const std::vector<int>& face = changed ? c.updated[it - c.around.begin()] : m.faces[g];
        if (changed && c.vanishes[it - c.around.begin()])
            continue;
        for (std::size_t i = 0; i < face.size(); ++i) {
            const int a = face[i], b = face[(i + 1) % face.size()];
            ok = ok && ++directed[directed_edge_key(a, b)] == 1 && ++undirected[undirected_edge_key(a, b)] <= 2;
        }
    }
    return ok;
}

/// Collapses edges shorter than `length`, shortest first. Vertex `keep_below` and above are free vertices
/// (crossings); below it are constraint samples, whose position wins over a free vertex's. A collapse is
/// undone unless every face around it stays a simple polygon (or vanishes as a triangle on the edge) and
/// the mesh stays an oriented manifold around it.
void collapse_short_edges(PolygonMesh& m, double length, int keep_below)
{
    if (!(length > 0.0))
        return;
    const std::vector<std::array<int, 2>> edges = short_edges(m, length);
    if (edges.empty())
        return;
    std::vector<std::vector<int>> vertex_faces(m.points.size());
    for (std::size_t f = 0; f < m.faces.size(); ++f)
        for (int v : m.faces[f])
            vertex_faces[v].push_back(static_cast<int>(f));
    std::vector<bool> dead(m.faces.size(), false);
    std::vector<int> merged_into(m.points.size(), -1);
    for (const auto& [a0, b0] : edges) {
        if (merged_into[a0] >= 0 || merged_into[b0] >= 0)
            continue;
        // Keep a constraint sample over a free vertex; two of a kind meet halfway.
        int keep = a0, gone = b0;
        if (a0 >= keep_below && b0 < keep_below)
            std::swap(keep, gone);
        if ((m.points[keep] - m.points[gone]).norm() >= length)
            continue;
        std::optional<Collapse> c = propose_collapse(m, keep, gone, vertex_faces, dead);
        if (!c || !keeps_manifold(m, *c, vertex_faces, dead))
            continue;
        if (a0 >= keep_below ? b0 >= keep_below : b0 < keep_below)
            m.points[keep] = 0.5 * (m.points[keep] + m.points[gone]);
        merged_into[gone] = keep;
        for (std::size_t k = 0; k < c->around.size(); ++k) {
            const int f = c->around[k];
            if (c->vanishes[k]) {
                dead[f] = true;
                continue;
            }
            m.faces[f] = std::move(c->updated[k]);
            for (int v : m.faces[f])
                if (v == keep && std::find(vertex_faces[keep].begin(), vertex_faces[keep].end(), f) == vertex_faces[keep].end())
                    vertex_faces[keep].push_back(f);
        }
        vertex_faces[gone].clear();
    }
    drop_faces(m, dead);
    std::vector<std::array<int, 2>> features;
    for (auto e : m.feature_edges) {
        for (int& v : e)
            while (merged_into[v] >= 0)
                v = merged_into[v];
        if (e[0] != e[1])
            features.push_back(e);
    }
    m.feature_edges = std::move(features);
}

/// Drops vertices no face refers to, renumbering faces and feature edges.
void compact(PolygonMesh& m)
{
    std::vector<int> remap(m.points.size(), -1);
    std::vector<Vec3> points;
    points.reserve(m.points.size());
    for (auto& f : m.faces)
        for (int& v : f) {
            if (remap[v] < 0) {
                remap[v] = static_cast<int>(points.size());
                points.push_back(m.points[v]);
            }
            v = remap[v];
        }
    std::vector<std::array<int, 2>> features;
    for (const auto& e : m.feature_edges)
        if (remap[e[0]] >= 0 && remap[e[1]] >= 0)
            features.push_back({remap[e[0]], remap[e[1]]});
    m.points = std::move(points);
    m.feature_edges = std::move(features);
}

/// The faces of every edge, by its directed and by its undirected key.
struct EdgeFaces {
    std::unordered_map<std::uint64_t, std::vector<int>> directed, undirected;

    explicit EdgeFaces(const PolygonMesh& m)
    {
        for (std::size_t f = 0; f < m.faces.size(); ++f)
            for (std::size_t i = 0; i < m.faces[f].size(); ++i) {
                const int a = m.faces[f][i], b = m.faces[f][(i + 1) % m.faces[f].size()];
                directed[directed_edge_key(a, b)].push_back(static_cast<int>(f));
                undirected[undirected_edge_key(a, b)].push_back(static_cast<int>(f));
            }
    }
};

/// "regions a, b, c (directed edge u -> v)" for the first edge used twice in one direction or by 3+ faces.
std::string first_bad_edge(const PolygonMesh& m)
{
    const EdgeFaces edges(m);
    const auto& directed = edges.directed;
    for (const auto* map : {&edges.directed, &edges.undirected})
        for (const auto& [key, faces] : *map)
            if (faces.size() > (map == &directed ? 1u : 2u)) {
                std::string text = "regions";
                for (int f : faces)
                    text += " " + std::to_string(m.face_region.empty() ? -1 : m.face_region[f]);
                return text + " (vertices " + std::to_string(key >> 32) + ", " + std::to_string(key & 0xffffffffu) + ")";
            }
    return "no edge";
}

} // namespace

int split_folded_quads(PolygonMesh& m, double min_sine)
{
    std::unordered_map<std::uint64_t, int> edges;
    for (const auto& f : m.faces)
        for (std::size_t i = 0; i < f.size(); ++i) {
            const int a = f[i], b = f[(i + 1) % f.size()];
            ++edges[undirected_edge_key(a, b)];
        }
    int split = 0;
    const std::size_t n = m.faces.size();
    for (std::size_t fi = 0; fi < n; ++fi) {
        if (m.faces[fi].size() != 4)
            continue;
        const std::array<int, 4> q{m.faces[fi][0], m.faces[fi][1], m.faces[fi][2], m.faces[fi][3]};
        std::array<Vec3, 4> p;
        for (int k = 0; k < 4; ++k)
            p[k] = m.points[q[k]];
        const Vec3 centre_normal = ((p[1] - p[0]) + (p[2] - p[3])).cross((p[2] - p[1]) + (p[3] - p[0])).normalized();
        double worst = std::numeric_limits<double>::infinity();
        for (int k = 0; k < 4; ++k) {
            const Vec3 in = p[(k + 3) % 4] - p[k], out = p[(k + 1) % 4] - p[k];
            const double l = in.norm() * out.norm();
            worst = std::min(worst, l > 0.0 ? out.cross(in).dot(centre_normal) / l : 0.0);
        }
        if (worst > min_sine)
            continue;
        // Diagonal 0-2 gives (0,1,2), (0,2,3); diagonal 1-3 gives (1,2,3), (1,3,0).
        int best = -1;
        double best_agreement = -std::numeric_limits<double>::infinity();
        for (int d = 0; d < 2; ++d) {
            const int a = q[d], c = q[d + 2];
            if (edges.count(undirected_edge_key(a, c)))
                continue;
            const Vec3 n1 = (p[d + 1] - p[d]).cross(p[d + 2] - p[d]);
            const Vec3 n2 = (p[d + 2] - p[d]).cross(p[(d + 3) % 4] - p[d]);
            const double agreement = n1.norm() > 0 && n2.norm() > 0 ? n1.normalized().dot(n2.normalized()) : -2.0;
            if (agreement > best_agreement) {
                best_agreement = agreement;
                best = d;
            }
        }
        if (best < 0)
            continue;
        const int a = q[best], b = q[best + 1], c = q[best + 2], d = q[(best + 3) % 4];
        ++edges[undirected_edge_key(a, c)];
        m.faces[fi] = {a, b, c};
        m.faces.push_back({a, c, d});
        if (!m.face_region.empty())
            m.face_region.push_back(m.face_region[fi]);
        ++split;
    }
    return split;
}

int count_non_manifold_edges(const PolygonMesh& mesh)
{
    std::unordered_map<std::uint64_t, int> directed;
    std::unordered_map<std::uint64_t, int> undirected;
    for (const auto& f : mesh.faces)
        for (std::size_t i = 0; i < f.size(); ++i) {
            const int a = f[i], b = f[(i + 1) % f.size()];
            ++directed[directed_edge_key(a, b)];
            ++undirected[undirected_edge_key(a, b)];
        }
    int bad = 0;
    for (const auto& [k, n] : undirected)
        if (n > 2)
            ++bad;
    for (const auto& [k, n] : directed)
        if (n > 1)
            ++bad;
    return bad;
}

int count_boundary_edges(const PolygonMesh& mesh)
{
    std::unordered_map<std::uint64_t, int> undirected;
    for (const auto& f : mesh.faces)
        for (std::size_t i = 0; i < f.size(); ++i) {
            const int a = f[i], b = f[(i + 1) % f.size()];
            ++undirected[undirected_edge_key(a, b)];
        }
    return static_cast<int>(std::count_if(undirected.begin(), undirected.end(), [](const auto& kv) { return kv.second == 1; }));
}

std::vector<int> regions_at_bad_edges(const PolygonMesh& mesh, bool boundary)
{
    const EdgeFaces edges(mesh);
    std::vector<int> regions;
    const auto add = [&](const std::vector<int>& faces) {
        for (int f : faces)
            if (static_cast<std::size_t>(f) < mesh.face_region.size())
                regions.push_back(mesh.face_region[f]);
    };
    for (const auto& [key, faces] : edges.directed)
        if (faces.size() > 1)
            add(faces);
    for (const auto& [key, faces] : edges.undirected)
        if (faces.size() > 2 || (boundary && faces.size() == 1))
            add(faces);
    std::sort(regions.begin(), regions.end());
    regions.erase(std::unique(regions.begin(), regions.end()), regions.end());
    return regions;
}

std::vector<int> pinched_vertices(const PolygonMesh& mesh)
{
    // Each corner of a vertex as its two neighbours along the face; corners that share a neighbour share an edge
    // at the vertex and so lie in one fan.
    std::vector<std::vector<std::array<int, 2>>> corners(mesh.points.size());
    for (const auto& f : mesh.faces)
        for (std::size_t i = 0; i < f.size(); ++i)
            if (f[i] >= 0 && static_cast<std::size_t>(f[i]) < corners.size())
                corners[f[i]].push_back({f[(i + f.size() - 1) % f.size()], f[(i + 1) % f.size()]});
    std::vector<int> pinched, parent;
    const auto root = [&](int k) {
        while (parent[k] != k)
            k = parent[k] = parent[parent[k]];
        return k;
    };
    for (std::size_t v = 0; v < corners.size(); ++v) {
        const auto& c = corners[v];
        if (c.size() < 2)
            continue;
        parent.resize(c.size());
        for (std::size_t k = 0; k < c.size(); ++k)
            parent[k] = static_cast<int>(k);
        for (std::size_t k = 0; k < c.size(); ++k)
            for (std::size_t l = k + 1; l < c.size(); ++l)
                if (c[k][0] == c[l][0] || c[k][0] == c[l][1] || c[k][1] == c[l][0] || c[k][1] == c[l][1])
                    parent[root(static_cast<int>(k))] = root(static_cast<int>(l));
        int fans = 0;
        for (std::size_t k = 0; k < c.size(); ++k)
            fans += root(static_cast<int>(k)) == static_cast<int>(k);
        if (fans > 1)
            pinched.push_back(static_cast<int>(v));
    }
    return pinched;
}

std::vector<int> regions_around(const PolygonMesh& mesh, const std::vector<int>& vertices)
{
    std::vector<char> listed(mesh.points.size(), 0);
    for (int v : vertices)
        listed.at(v) = 1;
    std::vector<int> regions;
    for (std::size_t f = 0; f < mesh.faces.size() && f < mesh.face_region.size(); ++f)
        for (int v : mesh.faces[f])
            if (listed[v]) {
                regions.push_back(mesh.face_region[f]);
                break;
            }
    std::sort(regions.begin(), regions.end());
    regions.erase(std::unique(regions.begin(), regions.end()), regions.end());
    return regions;
}

void refuse_non_manifold(const PolygonMesh& mesh, const std::string& what)
{
    if (const int bad = count_non_manifold_edges(mesh); bad > 0)
        throw RegionTopologyError(what + " has " + std::to_string(bad) + " non-manifold or inconsistently oriented edges",
                                  regions_at_bad_edges(mesh));
    if (const std::vector<int> pinched = pinched_vertices(mesh); !pinched.empty())
        throw RegionTopologyError(what + " is pinched at " + std::to_string(pinched.size()) + " vertices (the first is " +
                                      std::to_string(pinched.front()) + ")",
                                  regions_around(mesh, pinched));
}

std::vector<bool> feature_arcs(const TriMesh& mesh, const SegmentationGraph& graph, double feature_angle_deg)
{
    const double threshold = feature_angle_deg * std::numbers::pi / 180.0;
    std::vector<bool> feature(graph.arcs.size(), false);
    for (std::size_t a = 0; a < graph.arcs.size(); ++a) {
        const Arc& arc = graph.arcs[a];
        if (arc.right_region < 0 || arc.vertices.size() < 2)
            continue;
        double sum = 0.0, length = 0.0;
        for (std::size_t i = 0; i + 1 < arc.vertices.size(); ++i) {
            const auto v0 = mesh.vertex_handle(arc.vertices[i]);
            const auto v1 = mesh.vertex_handle(arc.vertices[i + 1]);
            const auto h = mesh.find_halfedge(v0, v1);
            if (!h.is_valid() || mesh.is_boundary(mesh.edge_handle(h)))
                continue;
            const Vec3 n0 = to_eigen(mesh.normal(mesh.face_handle(h)));
            const Vec3 n1 = to_eigen(mesh.normal(mesh.opposite_face_handle(h)));
            const double w = (to_eigen(mesh.point(v1)) - to_eigen(mesh.point(v0))).norm();
            sum += w * std::acos(std::clamp(n0.dot(n1), -1.0, 1.0));
            length += w;
        }
        feature[a] = length > 0.0 && sum / length > threshold;
    }
    return feature;
}

PolygonMesh stitch_regions(const Constraints& constraints, const SegmentationGraph& graph,
                           const std::vector<LiftedRegion>& regions, const StitchOptions& options)
{
    PolygonMesh out;
    out.points = constraints.points; // constraint point id == output vertex id
    for (std::size_t r = 0; r < regions.size(); ++r) {
        const LiftedRegion& reg = regions[r];
        if (!reg.mesh || !reg.domain)
            continue;
        std::vector<int> global(reg.mesh->points.size(), -1);
        for (std::size_t i = 0; i < reg.mesh->points.size(); ++i) {
            const MeshPoint2D& p = reg.mesh->points[i];
            if (p.loop >= 0) {
                const int sample = reg.domain->loops.at(p.loop).points.at(p.index).sample;
                if (sample < 0 || sample >= static_cast<int>(constraints.points.size()))
                    throw Error("region " + std::to_string(r) + ": boundary point without a constraint sample");
                global[i] = sample;
            } else {
                global[i] = static_cast<int>(out.points.size());
                out.points.push_back(reg.positions.at(i));
            }
        }
        for (const auto& face : reg.mesh->faces) {
            std::vector<int> f;
            f.reserve(face.size());
            for (int v : face)
                f.push_back(global.at(v));
            f = without_repeats(f);
            if (f.size() < 3)
                continue;
            out.faces.push_back(std::move(f));
            out.face_region.push_back(reg.domain->region);
        }
    }
    for (std::size_t a = 0; a < options.feature_arc.size() && a < constraints.arcs.size(); ++a) {
        if (!options.feature_arc[a])
            continue;
        const auto& ids = constraints.arcs[a].samples;
        for (std::size_t i = 0; i + 1 < ids.size(); ++i)
            if (ids[i] != ids[i + 1])
                out.feature_edges.push_back({ids[i], ids[i + 1]});
    }
    (void)graph;
    cancel_pillows(out);
    collapse_short_edges(out, options.collapse_length, static_cast<int>(constraints.points.size()));
    compact(out);
    if (const int bad = count_non_manifold_edges(out); bad > 0)
        throw RegionTopologyError("stitched mesh has " + std::to_string(bad) +
                                      " non-manifold or inconsistently oriented edges; the first is used by " + first_bad_edge(out),
                                  regions_at_bad_edges(out));
#ifdef REMESH_CHECK_INVARIANTS
    check_feature_edges(out, "stitch_regions");
#endif
    return out;
}

} // namespace remesh
