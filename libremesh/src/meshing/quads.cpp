// All-quad output: the split of every face into quads at its centre and edge midpoints, and the relaxation of the quads on the input surface (beyond the paper, after Section 7).
#include "remesh/meshing/quads.h"

#include "remesh/core/errors.h"
#include "remesh/core/math.h"

#include <algorithm>
#include <array>
#include <string>
#include <unordered_map>
#include <unordered_set>

namespace remesh {

double quad_scaled_jacobian(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
    const std::array<Vec3, 4> p = {a, b, c, d};
    const Vec3 centre_normal = ((b - a) + (c - d)).cross((c - b) + (d - a));
    const double normal_length = centre_normal.norm();
    double sj = 1.0;
    for (int k = 0; k < 4; ++k) {
        const Vec3 in = p[k] - p[(k + 3) % 4], out = p[(k + 1) % 4] - p[k];
        const double lengths = in.norm() * out.norm();
        if (!(lengths > 0.0) || !(normal_length > 0.0))
            return 0.0;
        sj = std::min(sj, centre_normal.dot(in.cross(out)) / (normal_length * lengths));
    }
    return sj;
}

namespace {

/// Where a point of the split goes: the snap's closest surface point, or for a feature midpoint the closest point
/// of the features when that lies near enough.
class Snapper {
public:
    Snapper(const SurfaceSnap* snap, double max_feature_snap) : snap_(snap), max_feature_snap_(max_feature_snap) {}
    Vec3 surface(const Vec3& p) const { return snap_ && snap_->onto_surface ? snap_->onto_surface(p) : p; }
    /// A point of a feature line between two points `span` apart along it.
    Vec3 feature(const Vec3& p, double span) const
    {
        if (!snap_ || !snap_->onto_feature)
            return surface(p);
        const Vec3 q = snap_->onto_feature(p);
        return (q - p).norm() <= max_feature_snap_ * span ? q : surface(p);
    }

private:
    const SurfaceSnap* snap_;
    double max_feature_snap_;
};

void check_faces(const PolygonMesh& mesh)
{
    const int n = static_cast<int>(mesh.points.size());
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
        if (mesh.faces[f].size() < 3)
            throw InvalidInput("split_into_quads: face " + std::to_string(f) + " has fewer than three vertices");
        for (int v : mesh.faces[f])
            if (v < 0 || v >= n)
                throw InvalidInput("split_into_quads: face " + std::to_string(f) + " has a vertex index out of range");
    }
}

std::unordered_set<std::uint64_t> feature_keys(const PolygonMesh& mesh)
{
    std::unordered_set<std::uint64_t> keys;
    for (const auto& [a, b] : mesh.feature_edges)
        keys.insert(undirected_edge_key(a, b));
    return keys;
}

/// The points, faces, regions and feature edges of the split (before the relaxation).
PolygonMesh split_faces(const PolygonMesh& mesh, const Snapper& snap, QuadSplitResult& result)
{
    PolygonMesh out;
    out.points = mesh.points;
    std::vector<double> feature_span(mesh.points.size(), kInf); // the shortest feature edge at each point
    for (const auto& [a, b] : mesh.feature_edges) {
        const double length = (mesh.points[a] - mesh.points[b]).norm();
        feature_span[a] = std::min(feature_span[a], length);
        feature_span[b] = std::min(feature_span[b], length);
    }
    for (std::size_t v = 0; v < out.points.size(); ++v) // the mesh's own points too, where they left the surface
        out.points[v] = feature_span[v] < kInf ? snap.feature(out.points[v], feature_span[v]) : snap.surface(out.points[v]);
    const std::unordered_set<std::uint64_t> features = feature_keys(mesh);
    std::unordered_map<std::uint64_t, int> midpoint;
    const auto midpoint_of = [&](int a, int b) {
        const auto [it, added] = midpoint.try_emplace(undirected_edge_key(a, b), static_cast<int>(out.points.size()));
        if (added) {
            const Vec3 m = 0.5 * (mesh.points[a] + mesh.points[b]);
            const bool feature = features.count(undirected_edge_key(a, b)) > 0;
            out.points.push_back(feature ? snap.feature(m, (mesh.points[b] - mesh.points[a]).norm()) : snap.surface(m));
            if (feature) {
                out.feature_edges.push_back({a, it->second});
                out.feature_edges.push_back({it->second, b});
            }
        }
        return it->second;
    };
    const bool regions = mesh.face_region.size() == mesh.faces.size();
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
        const std::vector<int>& face = mesh.faces[f];
        const int n = static_cast<int>(face.size());
        Vec3 centre = Vec3::Zero();
        for (int v : face)
            centre += mesh.points[v];
        const int c = static_cast<int>(out.points.size());
        out.points.push_back(snap.surface(centre / n));
        result.odd_centres += n != 4 ? 1 : 0;
        for (int k = 0; k < n; ++k) {
            const int prev = face[(k + n - 1) % n], v = face[k], next = face[(k + 1) % n];
            const int m_next = midpoint_of(v, next), m_prev = midpoint_of(prev, v);
            out.faces.push_back({v, m_next, c, m_prev});
            if (regions)
                out.face_region.push_back(mesh.face_region[f]);
        }
    }
    result.faces_split = static_cast<int>(mesh.faces.size());
    return out;
}

/// A relaxation move goes at most this times the mean length of the point's edges (a longer one was snapped onto
/// another sheet of the surface, across a thin part).
constexpr double kMaxMove = 0.5;
/// ... and its candidate lies within this times that length of the surface (farther: it cuts across a crease).
constexpr double kMaxOffSurface = 0.05;

/// A quad whose scaled Jacobian is at most this has a corner within 0.06 degrees of straight (or folded): as good as
/// degenerate for a solver, so it counts as not convex (chassis_upright's all-quad mesh kept one at 2e-15).
constexpr double kDegenerateScaledJacobian = 1e-3;

/// How a point may move in the relaxation.
enum class Freedom { fixed, feature_corner, along_feature, on_surface };

struct QuadTopology {
    std::vector<std::vector<int>> faces_of;      ///< the faces around each point
    std::vector<std::vector<int>> neighbours;    ///< the points joined to each point by an edge
    std::vector<std::vector<int>> feature_next;  ///< the points joined to each point by a feature edge
    std::vector<Freedom> freedom;
};

QuadTopology quad_topology(const PolygonMesh& mesh)
{
    const std::size_t n = mesh.points.size();
    QuadTopology t;
    t.faces_of.resize(n);
    t.neighbours.resize(n);
    t.feature_next.resize(n);
    t.freedom.assign(n, Freedom::on_surface);
    std::unordered_map<std::uint64_t, int> edge_faces;
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
        const std::vector<int>& face = mesh.faces[f];
        for (std::size_t k = 0; k < face.size(); ++k) {
            const int a = face[k], b = face[(k + 1) % face.size()];
            t.faces_of[a].push_back(static_cast<int>(f));
            if (++edge_faces[undirected_edge_key(a, b)] == 1) {
                t.neighbours[a].push_back(b);
                t.neighbours[b].push_back(a);
            }
            if (face.size() != 4)
                t.freedom[a] = Freedom::fixed;
        }
    }
    for (const auto& [key, count] : edge_faces)
        if (count != 2) {
            const auto [a, b] = edge_key_vertices(key);
            t.freedom[a] = t.freedom[b] = Freedom::fixed;
        }
    for (const auto& [a, b] : mesh.feature_edges) {
        t.feature_next[a].push_back(b);
        t.feature_next[b].push_back(a);
    }
    for (std::size_t v = 0; v < n; ++v)
        if (!t.feature_next[v].empty() && t.freedom[v] != Freedom::fixed)
            t.freedom[v] = t.feature_next[v].size() == 2 ? Freedom::along_feature : Freedom::feature_corner;
    return t;
}

/// Relaxes one point at a time, keeping a move only when it leaves the quads around the point good or better.
class QuadRelaxer {
public:
    QuadRelaxer(PolygonMesh& mesh, const Snapper& snap, double good, int first_movable)
        : mesh_(mesh), snap_(snap), good_(good), t_(quad_topology(mesh))
    {
        for (int v = 0; v < first_movable && v < static_cast<int>(t_.freedom.size()); ++v)
            t_.freedom[v] = Freedom::fixed;
    }

    int sweep()
    {
        int moves = 0;
        for (std::size_t v = 0; v < mesh_.points.size(); ++v)
            if (t_.freedom[v] != Freedom::fixed && !t_.faces_of[v].empty())
                moves += relax_point(static_cast<int>(v)) ? 1 : 0;
        return moves;
    }

private:
    /// The smallest scaled Jacobian of the quads around v with v at p; -2 when one of them turns over (its centre
    /// normal against the one it has now).
    double worst_around(int v, const Vec3& p) const
    {
        double worst = 1.0;
        const Vec3 old = mesh_.points[v];
        for (int f : t_.faces_of[v]) {
            const std::vector<int>& q = mesh_.faces[f];
            const auto at = [&](int k) -> Vec3 { return q[k] == v ? p : mesh_.points[q[k]]; };
            const auto now = [&](int k) -> Vec3 { return q[k] == v ? old : mesh_.points[q[k]]; };
            const Vec3 n_new = ((at(1) - at(0)) + (at(2) - at(3))).cross((at(2) - at(1)) + (at(3) - at(0)));
            const Vec3 n_old = ((now(1) - now(0)) + (now(2) - now(3))).cross((now(2) - now(1)) + (now(3) - now(0)));
            if (!(n_new.dot(n_old) > 0.0))
                return -2.0;
            worst = std::min(worst, quad_scaled_jacobian(at(0), at(1), at(2), at(3)));
        }
        return worst;
    }

    /// The smoothed position of v: the mean of its neighbours on the surface, or of its two feature neighbours on
    /// the features.
    Vec3 smoothed(int v) const
    {
        Vec3 mean = Vec3::Zero();
        if (t_.freedom[v] == Freedom::along_feature) {
            const int a = t_.feature_next[v][0], b = t_.feature_next[v][1];
            mean = 0.5 * (mesh_.points[a] + mesh_.points[b]);
            return snap_.feature(mean, (mesh_.points[a] - mesh_.points[b]).norm());
        }
        for (int w : t_.neighbours[v])
            mean += mesh_.points[w];
        return mean / static_cast<double>(t_.neighbours[v].size()); // put on the surface by relax_point
    }

    /// Positions tried for a point whose quads are poor: a quarter, half and three quarters of the way towards the
    /// centroid and towards the opposite corner of each quad around it.
    std::vector<Vec3> rescue_positions(int v, bool untangle) const
    {
        std::vector<Vec3> out;
        if (t_.freedom[v] != Freedom::on_surface && !untangle)
            return out;
        const std::array<double, 3> steps = untangle ? std::array<double, 3>{0.1, 0.2, 0.3} : std::array<double, 3>{0.25, 0.5, 0.75};
        const Vec3& p = mesh_.points[v];
        for (int f : t_.faces_of[v]) {
            const std::vector<int>& q = mesh_.faces[f];
            Vec3 centroid = Vec3::Zero();
            for (int w : q)
                centroid += mesh_.points[w];
            centroid /= static_cast<double>(q.size());
            const int k = static_cast<int>(std::find(q.begin(), q.end(), v) - q.begin());
            const Vec3& opposite = mesh_.points[q[(k + 2) % q.size()]];
            for (double t : steps) {
                out.push_back(p + t * (centroid - p));
                out.push_back(p + 0.5 * t * (opposite - p));
            }
        }
        return out;
    }

    /// Moves a point whose quads are poor (one below good_) to the candidate that improves the worst of them most:
    /// the smoothed position, or halfway towards the centroid of one of its quads.
    bool relax_point(int v)
    {
        const double before = worst_around(v, mesh_.points[v]);
        if (before >= good_)
            return false;
        // A point of a feature leaves it only to mend a quad that is not convex (or nearly degenerate), and then only a little.
        const bool untangle = t_.freedom[v] != Freedom::on_surface && before <= kDegenerateScaledJacobian;
        if (t_.freedom[v] == Freedom::feature_corner && !untangle)
            return false;
        std::vector<Vec3> candidates = rescue_positions(v, untangle);
        if (t_.freedom[v] != Freedom::feature_corner)
            candidates.push_back(smoothed(v));
        const std::size_t smoothed_at = candidates.size() - 1;
        Vec3 best = mesh_.points[v];
        double best_worst = before;
        double reach = 0.0; // the mean edge length around v
        for (int w : t_.neighbours[v])
            reach += (mesh_.points[w] - mesh_.points[v]).norm();
        reach /= static_cast<double>(t_.neighbours[v].size());
        for (std::size_t i = 0; i < candidates.size(); ++i) {
            const Vec3& raw = candidates[i];
            const bool on_features = t_.freedom[v] == Freedom::along_feature && i == smoothed_at;
            const Vec3 p = on_features ? raw : snap_.surface(raw);
            if ((p - mesh_.points[v]).norm() > kMaxMove * reach || (p - raw).norm() > kMaxOffSurface * reach)
                continue; // far from the surface (across a crease that is no feature edge) or onto another sheet
            const double w = worst_around(v, p);
            if (w > best_worst) {
                best_worst = w;
                best = p;
            }
        }
        if (best_worst <= before)
            return false;
        mesh_.points[v] = best;
        return true;
    }

    PolygonMesh& mesh_;
    const Snapper& snap_;
    double good_;
    QuadTopology t_;
};

int count_non_convex(const PolygonMesh& mesh)
{
    int count = 0;
    for (const std::vector<int>& q : mesh.faces)
        if (q.size() == 4 && !(quad_scaled_jacobian(mesh.points[q[0]], mesh.points[q[1]], mesh.points[q[2]], mesh.points[q[3]]) >
                               kDegenerateScaledJacobian))
            ++count;
    return count;
}

/// Drops the points that no face uses, renumbering the others in order (feature edges and normals follow).
void drop_unused_points(PolygonMesh& mesh)
{
    std::vector<int> index(mesh.points.size(), -1);
    for (const std::vector<int>& face : mesh.faces)
        for (int v : face)
            index[v] = 0;
    std::vector<Vec3> points;
    for (std::size_t v = 0; v < index.size(); ++v)
        if (index[v] == 0) {
            index[v] = static_cast<int>(points.size());
            points.push_back(mesh.points[v]);
        }
    mesh.points = std::move(points);
    for (std::vector<int>& face : mesh.faces)
        for (int& v : face)
            v = index[v];
    std::vector<std::array<int, 2>> features;
    for (const auto& [a, b] : mesh.feature_edges)
        if (index[a] >= 0 && index[b] >= 0)
            features.push_back({index[a], index[b]});
    mesh.feature_edges = std::move(features);
    mesh.normals.clear();
}

/// Removes every point of two edges inside the mesh from its two faces (a triangle among them goes: its third side
/// is the other face's side then); returns how many.
int dissolve_two_edge_points(PolygonMesh& mesh)
{
    // A point of two edges inside the mesh lies in two faces that share both its edges: split, it would leave two
    // quads whose corners there add up to 360 degrees, one of them not convex.
    std::unordered_map<int, std::vector<int>> faces_of;
    std::unordered_map<std::uint64_t, int> edge_count;
    for (std::size_t f = 0; f < mesh.faces.size(); ++f)
        for (std::size_t k = 0; k < mesh.faces[f].size(); ++k) {
            faces_of[mesh.faces[f][k]].push_back(static_cast<int>(f));
            ++edge_count[undirected_edge_key(mesh.faces[f][k], mesh.faces[f][(k + 1) % mesh.faces[f].size()])];
        }
    std::vector<char> touched(mesh.faces.size(), 0);
    int dissolved = 0;
    for (int v = 0; v < static_cast<int>(mesh.points.size()); ++v) {
        const auto it = faces_of.find(v);
        if (it == faces_of.end() || it->second.size() != 2)
            continue;
        const int f = it->second[0], g = it->second[1];
        if (touched[f] || touched[g] || mesh.faces[f].size() + mesh.faces[g].size() < 7)
            continue; // two triangles: a pair of faces on their own
        bool inside = true; // both edges of v have two faces
        for (int h : {f, g}) {
            const std::vector<int>& face = mesh.faces[h];
            const int n = static_cast<int>(face.size());
            const int k = static_cast<int>(std::find(face.begin(), face.end(), v) - face.begin());
            inside = inside && edge_count[undirected_edge_key(v, face[(k + 1) % n])] == 2 &&
                     edge_count[undirected_edge_key(v, face[(k + n - 1) % n])] == 2;
        }
        if (!inside)
            continue;
        // Both faces then join v's neighbours a and b directly: that edge must not be one already, but where one
        // face is the triangle a v b, which goes, and its side a b, which the other face then shares with the face
        // across it. Otherwise a third face would get the edge (seen on meshes of many sheets).
        const std::vector<int>& face_f = mesh.faces[f];
        const int nf = static_cast<int>(face_f.size());
        const int kf = static_cast<int>(std::find(face_f.begin(), face_f.end(), v) - face_f.begin());
        const int a = face_f[(kf + nf - 1) % nf], b = face_f[(kf + 1) % nf];
        const bool triangle = nf == 3 || mesh.faces[g].size() == 3;
        const std::uint64_t ab = undirected_edge_key(a, b);
        if (a == b || edge_count[ab] != (triangle ? 2 : 0))
            continue;
        edge_count[undirected_edge_key(v, a)] = 0;
        edge_count[undirected_edge_key(v, b)] = 0;
        edge_count[ab] = 2;
        for (int h : {f, g}) { // a triangle goes (its third side is the other face's side then)
            std::vector<int>& face = mesh.faces[h];
            face.erase(std::find(face.begin(), face.end(), v));
            touched[h] = 1;
            if (face.size() < 3)
                face.clear();
        }
        std::vector<int> ends; // a feature through v becomes one edge between its neighbours
        std::vector<std::array<int, 2>> kept;
        for (const auto& [a, b] : mesh.feature_edges)
            if (a == v || b == v)
                ends.push_back(a == v ? b : a);
            else
                kept.push_back({a, b});
        if (ends.size() == 2)
            kept.push_back({ends[0], ends[1]});
        mesh.feature_edges = std::move(kept);
        ++dissolved;
    }
    if (dissolved > 0) {
        std::vector<std::vector<int>> faces;
        std::vector<int> regions;
        const bool labelled = mesh.face_region.size() == mesh.faces.size();
        for (std::size_t f = 0; f < mesh.faces.size(); ++f)
            if (!mesh.faces[f].empty()) {
                faces.push_back(std::move(mesh.faces[f]));
                if (labelled)
                    regions.push_back(mesh.face_region[f]);
            }
        mesh.faces = std::move(faces);
        mesh.face_region = std::move(regions);
        drop_unused_points(mesh);
    }
    return dissolved;
}

} // namespace

int relax_quads_on_surface(PolygonMesh& mesh, const QuadSplitOptions& options, int rounds, int first_movable)
{
    check_faces(mesh);
    const Snapper snap(options.snap, options.max_feature_snap);
    QuadRelaxer relaxer(mesh, snap, options.good_scaled_jacobian, first_movable);
    int moves = 0;
    for (int round = 0; round < rounds; ++round)
        moves += relaxer.sweep();
    return moves;
}

QuadSplitResult split_into_quads(PolygonMesh& mesh, const QuadSplitOptions& options)
{
    check_faces(mesh);
    QuadSplitResult result;
    const Snapper snap(options.snap, options.max_feature_snap);
    result.dissolved = dissolve_two_edge_points(mesh);
    const int old_points = options.move_old_points ? 0 : static_cast<int>(mesh.points.size());
    mesh = split_faces(mesh, snap, result);
    result.moves = relax_quads_on_surface(mesh, options, options.relax_rounds, old_points);
    if (count_non_convex(mesh) > 0) // then the mesh's own points around the poor quads may move too
        result.moves += relax_quads_on_surface(mesh, options, 3 * options.relax_rounds, 0);
    result.non_convex_quads = count_non_convex(mesh);
    return result;
}

} // namespace remesh
