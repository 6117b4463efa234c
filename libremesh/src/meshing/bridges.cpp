// Splitting of faces that visit a vertex twice (an annulus left unconnected by the curve selection: a bridge, or a hole touching the outer boundary) into simple polygons, before lifting and after stitching, and of faces of many sides (paper Section 7).
#include "remesh/meshing/bridges.h"

#include "remesh/core/errors.h"
#include "remesh/core/math.h"
#include "remesh/meshing/quads.h"

#include <cstdint>
#include <cstdlib>
#include <optional>
#include <string>
#include <unordered_map>
#include <unordered_set>

namespace remesh {
namespace {

/// Twice the signed area of a polygon, its points' plane coordinates given by uv(vertex).
template <typename Uv>
double doubled_area_2d(const Uv& uv, const std::vector<int>& face)
{
    double area = 0.0;
    for (std::size_t i = 0; i < face.size(); ++i)
        area += cross2(uv(face[i]), uv(face[(i + 1) % face.size()]));
    return area;
}

using FacePair = std::optional<std::pair<std::vector<int>, std::vector<int>>>;

/// The edges of a mesh by their end points (either order), so that a chord never doubles an edge that other faces
/// already share: that edge would then have three or four faces.
class EdgeSet {
public:
    explicit EdgeSet(const std::vector<std::vector<int>>& faces)
    {
        for (const auto& face : faces)
            for (std::size_t i = 0; i < face.size(); ++i)
                insert(face[i], face[(i + 1) % face.size()]);
    }
    bool contains(int a, int b) const { return keys_.count(key(a, b)) > 0; }
    void insert(int a, int b) { keys_.insert(key(a, b)); }

private:
    static std::uint64_t key(int a, int b)
    {
        const auto lo = static_cast<std::uint32_t>(std::min(a, b)), hi = static_cast<std::uint32_t>(std::max(a, b));
        return (std::uint64_t{lo} << 32) | hi;
    }
    std::unordered_set<std::uint64_t> keys_;
};

/// Whether a chord p q may be added: not where `edges` (if given) already has an edge.
bool chord_is_new(const EdgeSet* edges, int p, int q) { return !edges || !edges->contains(p, q); }

/// Whether the open segments p q and r s cross (touching at an end point does not count).
bool segments_cross(const Vec2& p, const Vec2& q, const Vec2& r, const Vec2& s)
{
    const double d1 = cross2(q - p, r - p), d2 = cross2(q - p, s - p);
    const double d3 = cross2(s - r, p - r), d4 = cross2(s - r, q - r);
    return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

/// Whether the chord p q crosses a side of the face that does not end at p or q.
template <typename Uv>
bool chord_crosses_a_side(const Uv& uv, const std::vector<int>& face, int p, int q)
{
    const std::size_t n = face.size();
    for (std::size_t k = 0; k < n; ++k) {
        const int s = face[k], t = face[(k + 1) % n];
        if (s != p && s != q && t != p && t != q && segments_cross(uv(p), uv(q), uv(s), uv(t)))
            return true;
    }
    return false;
}

/// The position of a side traversed the other way later in the cycle: face[i] -> face[i+1] and face[j] -> face[j+1]
/// with face[j] = face[i+1] and face[j+1] = face[i].
std::optional<std::pair<int, int>> find_bridge(const std::vector<int>& face)
{
    const int n = static_cast<int>(face.size());
    for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j)
            if (face[j] == face[(i + 1) % n] && face[(j + 1) % n] == face[i])
                return std::make_pair(i, j);
    return std::nullopt;
}

/// Two simple polygons for a bridged face, or nothing when no chord fits.
template <typename Uv>
FacePair split_at_bridge(const Uv& uv, const std::vector<int>& face, int i, int j, const EdgeSet* edges)
{
    const int n = static_cast<int>(face.size());
    // The cycle is a O[1..] a b I[1..] b (a): outer loop O from a, inner loop I from b, the bridge a - b twice.
    std::vector<int> outer, inner;
    for (int k = j + 1; k != i + n + 1 && static_cast<int>(outer.size()) < n; ++k)
        outer.push_back(face[k % n]);
    outer.pop_back(); // face[i] = a again
    for (int k = i + 1; k < j; ++k)
        inner.push_back(face[k]);
    const int ko = static_cast<int>(outer.size()), ki = static_cast<int>(inner.size());
    if (ko < 2 || ki < 2)
        return std::nullopt;
    FacePair best;
    double best_length = kInf;
    for (int x = 1; x < ko; ++x)
        for (int y = 1; y < ki; ++y) {
            const int o = outer[x], in = inner[y];
            if (o == in || !chord_is_new(edges, o, in))
                continue;
            const double length = (uv(o) - uv(in)).norm();
            if (!(length < best_length))
                continue;
            if (chord_crosses_a_side(uv, face, o, in))
                continue;
            // P1 = O[0..x] I[y..] I[0]; P2 = O[x..] O[0] I[0..y].
            std::vector<int> first(outer.begin(), outer.begin() + x + 1), second(outer.begin() + x, outer.end());
            first.insert(first.end(), inner.begin() + y, inner.end());
            first.push_back(inner[0]);
            second.push_back(outer[0]);
            second.insert(second.end(), inner.begin(), inner.begin() + y + 1);
            if (!(doubled_area_2d(uv, first) > 0.0) || !(doubled_area_2d(uv, second) > 0.0))
                continue;
            best_length = length;
            best.emplace(std::move(first), std::move(second));
        }
    return best;
}

/// The first two positions of a vertex that the face visits twice.
std::optional<std::pair<int, int>> find_pinch(const std::vector<int>& face)
{
    const int n = static_cast<int>(face.size());
    for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j)
            if (face[i] == face[j])
                return std::make_pair(i, j);
    return std::nullopt;
}

/// Two simple polygons for a face that touches itself at one vertex v (v A v B: a hole whose boundary meets the
/// outer one at v), by the shortest chord from A to B that crosses none of its sides, or nothing.
template <typename Uv>
FacePair split_at_pinch(const Uv& uv, const std::vector<int>& face, int i, int j, const EdgeSet* edges)
{
    const int n = static_cast<int>(face.size());
    const int v = face[i];
    std::vector<int> a(face.begin() + i + 1, face.begin() + j), b;
    for (int k = j + 1; k < i + n; ++k)
        b.push_back(face[k % n]);
    FacePair best;
    double best_length = kInf;
    for (std::size_t x = 0; x < a.size(); ++x)
        for (std::size_t y = 0; y < b.size(); ++y) {
            const int p = a[x], q = b[y];
            const double length = (uv(p) - uv(q)).norm();
            if (p == q || p == v || q == v || !(length < best_length) || !chord_is_new(edges, p, q))
                continue;
            if (chord_crosses_a_side(uv, face, p, q))
                continue;
            // A[x..] v B[..y] and v A[..x] B[y..].
            std::vector<int> first(a.begin() + x, a.end()), second{v};
            first.push_back(v);
            first.insert(first.end(), b.begin(), b.begin() + y + 1);
            second.insert(second.end(), a.begin(), a.begin() + x + 1);
            second.insert(second.end(), b.begin() + y, b.end());
            if (first.size() < 3 || second.size() < 3 || !(doubled_area_2d(uv, first) > 0.0) ||
                !(doubled_area_2d(uv, second) > 0.0))
                continue;
            best_length = length;
            best.emplace(std::move(first), std::move(second));
        }
    return best;
}

/// The chord that split `face` into `parts`: the side of the first part that is no side of the face.
std::pair<int, int> chord_of(const std::vector<int>& face, const std::pair<std::vector<int>, std::vector<int>>& parts)
{
    const auto is_side = [&](int a, int b) {
        for (std::size_t k = 0; k < face.size(); ++k) {
            const int s = face[k], t = face[(k + 1) % face.size()];
            if ((s == a && t == b) || (s == b && t == a))
                return true;
        }
        return false;
    };
    const std::vector<int>& first = parts.first;
    for (std::size_t k = 0; k < first.size(); ++k)
        if (!is_side(first[k], first[(k + 1) % first.size()]))
            return {first[k], first[(k + 1) % first.size()]};
    return {first.front(), first.back()};
}

/// Splits faces[f] until it visits no vertex twice (or no chord fits); returns the chords added, the new parts at
/// the end of faces. With `edges`, no chord doubles an edge in it, and every chord added is put in it.
template <typename Uv>
int split_face(std::vector<std::vector<int>>& faces, std::size_t f, const Uv& uv, EdgeSet* edges = nullptr)
{
    int chords = 0;
    while (true) { // a face of several holes has a bridge or pinch for each
        FacePair parts;
        if (const auto bridge = find_bridge(faces[f]))
            parts = split_at_bridge(uv, faces[f], bridge->first, bridge->second, edges);
        else if (const auto pinch = find_pinch(faces[f]))
            parts = split_at_pinch(uv, faces[f], pinch->first, pinch->second, edges);
        if (!parts)
            return chords;
        if (edges) {
            const auto [a, b] = chord_of(faces[f], *parts);
            edges->insert(a, b);
        }
        faces[f] = std::move(parts->first);
        faces.push_back(std::move(parts->second));
        ++chords;
    }
}

/// For a face too far from planar for a chord test in its plane: the shortest chord in 3D between the two loops at
/// its first pinch, each part with three vertices at least (combinatorially a split; the parts may be bent).
FacePair split_at_pinch_3d(const std::vector<Vec3>& points, const std::vector<int>& face, const EdgeSet& edges)
{
    const auto pinch = find_pinch(face);
    if (!pinch)
        return std::nullopt;
    const auto [i, j] = *pinch;
    const int n = static_cast<int>(face.size());
    FacePair best;
    double best_length = kInf;
    for (int x = i + 1; x < j; ++x)
        for (int k = j + 1; k < i + n; ++k) {
            const int p = face[x], q = face[k % n];
            const double length = (points[p] - points[q]).norm();
            if (p == q || !(length < best_length) || edges.contains(p, q))
                continue;
            std::vector<int> first, second;
            for (int t = x; t != k; ++t) // p ... v ... q
                first.push_back(face[t % n]);
            first.push_back(q);
            for (int t = k; t != x + n; ++t) // q ... v ... p
                second.push_back(face[t % n]);
            second.push_back(p);
            if (first.size() < 3 || second.size() < 3)
                continue;
            best_length = length;
            best.emplace(std::move(first), std::move(second));
        }
    return best;
}

/// Whether a part of a split is no quad, or a quad of positive scaled Jacobian (convex, not inverted) in 3D.
bool convex_if_quad(const std::vector<Vec3>& points, const std::vector<int>& part)
{
    return part.size() != 4 ||
           quad_scaled_jacobian(points[part[0]], points[part[1]], points[part[2]], points[part[3]]) > 0.0;
}

/// Splits a simple face of more than max_sides vertices in two by the chord that halves its vertices most evenly
/// (then the shortest), crossing none of its sides, leaving both parts counter-clockwise in the plane and a quad
/// among them convex in 3D (`points`), and not on an edge of `edges`; nothing where no chord fits.
template <typename Uv>
FacePair split_large(const Uv& uv, const std::vector<Vec3>& points, const std::vector<int>& face, const EdgeSet& edges)
{
    const int n = static_cast<int>(face.size());
    FacePair best;
    int best_imbalance = n;
    double best_length = kInf;
    for (int i = 0; i < n; ++i)
        for (int j = i + 2; j < n; ++j) {
            if (i == 0 && j == n - 1)
                continue; // a side, not a chord
            const int p = face[i], q = face[j];
            const int imbalance = std::abs((j - i + 1) - (n - (j - i) + 1));
            const double length = (uv(p) - uv(q)).norm();
            if (imbalance > best_imbalance || (imbalance == best_imbalance && !(length < best_length)))
                continue;
            if (edges.contains(p, q) || chord_crosses_a_side(uv, face, p, q))
                continue;
            std::vector<int> first(face.begin() + i, face.begin() + j + 1), second(face.begin() + j, face.end());
            second.insert(second.end(), face.begin(), face.begin() + i + 1);
            if (!(doubled_area_2d(uv, first) > 0.0) || !(doubled_area_2d(uv, second) > 0.0) ||
                !convex_if_quad(points, first) || !convex_if_quad(points, second))
                continue;
            best_imbalance = imbalance;
            best_length = length;
            best.emplace(std::move(first), std::move(second));
        }
    return best;
}

/// The plane coordinates of a stitched face's points in its best-fit plane (Newell's normal, two axes across it,
/// relative to its first corner), or nothing for a face without a normal.
std::optional<std::unordered_map<int, Vec2>> face_in_its_plane(const PolygonMesh& mesh, const std::vector<int>& face)
{
    const Vec3 normal = doubled_vector_area(mesh.points, face).normalized();
    if (!normal.allFinite())
        return std::nullopt;
    const Vec3 u = normal.unitOrthogonal(), v = normal.cross(u);
    const Vec3 origin = mesh.points[face[0]];
    std::unordered_map<int, Vec2> plane;
    for (int p : face)
        plane[p] = Vec2((mesh.points[p] - origin).dot(u), (mesh.points[p] - origin).dot(v));
    return plane;
}

} // namespace

int split_bridged_faces(RegionMesh2D& mesh)
{
    const auto uv = [&](int v) -> const Vec2& { return mesh.points[v].uv; };
    int chords = 0;
    for (std::size_t f = 0; f < mesh.faces.size(); ++f)
        chords += split_face(mesh.faces, f, uv);
    return chords;
}

int split_pinched_faces(PolygonMesh& mesh)
{
    int chords = 0;
    EdgeSet edges(mesh.faces);
    const bool regions = mesh.face_region.size() == mesh.faces.size();
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
        if (!find_pinch(mesh.faces[f]))
            continue;
        const std::size_t before = mesh.faces.size();
        if (const auto plane = face_in_its_plane(mesh, mesh.faces[f]))
            chords += split_face(mesh.faces, f, [&](int p) -> const Vec2& { return plane->at(p); }, &edges);
        // What no chord in the plane could split (a face bent too far from its plane) is split in 3D.
        for (std::size_t g = f; g < mesh.faces.size(); g = g == f ? before : g + 1) { // the face and its new parts
            while (auto parts = split_at_pinch_3d(mesh.points, mesh.faces[g], edges)) {
                const auto [a, b] = chord_of(mesh.faces[g], *parts);
                edges.insert(a, b);
                mesh.faces[g] = std::move(parts->first);
                mesh.faces.push_back(std::move(parts->second));
                ++chords;
            }
        }
        if (regions)
            mesh.face_region.resize(mesh.faces.size(), mesh.face_region[f]);
    }
    return chords;
}

int split_large_faces(PolygonMesh& mesh, int max_sides)
{
    if (max_sides < 3)
        throw InvalidInput("split_large_faces: max_sides must be at least 3, got " + std::to_string(max_sides));
    int chords = 0;
    EdgeSet edges(mesh.faces);
    const bool regions = mesh.face_region.size() == mesh.faces.size();
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
        while (static_cast<int>(mesh.faces[f].size()) > max_sides && !find_pinch(mesh.faces[f])) {
            const auto plane = face_in_its_plane(mesh, mesh.faces[f]);
            if (!plane)
                break;
            auto parts = split_large([&](int p) -> const Vec2& { return plane->at(p); }, mesh.points, mesh.faces[f], edges);
            if (!parts)
                break;
            const auto [a, b] = chord_of(mesh.faces[f], *parts);
            edges.insert(a, b);
            mesh.faces[f] = std::move(parts->first);
            mesh.faces.push_back(std::move(parts->second)); // split again when the loop reaches it
            if (regions)
                mesh.face_region.push_back(mesh.face_region[f]);
            ++chords;
        }
    }
    return chords;
}

} // namespace remesh
