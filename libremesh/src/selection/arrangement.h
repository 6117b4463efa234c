// Planar arrangement of flattened candidate curves and boundary polylines, with cached pairwise intersections (paper Section 6, "Meshing").
#pragma once

#include "remesh/candidates/candidates.h"
#include "core/key_map.h"
#include "remesh/param/domain.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <deque>
#include <span>
#include <vector>

namespace remesh::selection_detail {

using detail::KeyMap;

using Box2 = Eigen::AlignedBox2d;

/// One crossing of two flattened curves: polyline parameters s in [0, segments] on each, and the point.
struct Hit {
    double sa = 0.0, sb = 0.0;
    Vec2 p = Vec2::Zero();
};

/// The crossings one worker computed while others read the shared cache of a CurveGeometry (see
/// CurveGeometry::hits); CurveGeometry::absorb moves them into the shared cache.
struct HitScratch {
    KeyMap<std::uint32_t> index;          ///< pair key -> position in computed
    std::deque<std::vector<Hit>> computed; ///< (a deque: what hits() returned stays where it is)
};

/// The fixed geometry of a region: boundary points and edges, the flattened candidate curves, and the
/// lazily computed, cached intersections of candidate pairs. Boundary point b is the b-th point when the
/// loops are listed in order; boundary edge b runs from point b to the next point of its loop.
class CurveGeometry {
public:
    CurveGeometry(const RegionDomain& domain, const CandidateSet& candidates, int segments);

    int segments() const { return segments_; }
    int curve_count() const { return static_cast<int>(polylines_.size()); }
    int boundary_count() const { return static_cast<int>(boundary_uv_.size()); }
    int port_count() const { return static_cast<int>(port_vertex_.size()); }
    /// Bounding-box diagonal of the boundary points: the length scale of the region.
    double scale() const { return scale_; }

    const Vec2& boundary_uv(int b) const { return boundary_uv_[b]; }
    int boundary_next(int b) const { return boundary_next_[b]; }
    int boundary_prev(int b) const { return boundary_prev_[b]; }
    int loop_of(int b) const { return loop_of_[b]; }
    int index_in_loop(int b) const { return index_in_loop_[b]; }
    int port_vertex(int port) const { return port_vertex_[port]; }
    int curve_port(int curve, int end) const { return end == 0 ? ports_[curve][0] : ports_[curve][1]; }
    int curve_vertex(int curve, int end) const { return port_vertex_[curve_port(curve, end)]; }

    /// A curve is usable when its polyline is simple, stays inside the domain and meets the boundary only at its ends.
    bool usable(int curve) const { return usable_[curve] != 0; }
    const Box2& box(int curve) const { return boxes_[curve]; }
    const std::vector<Vec2>& polyline(int curve) const { return polylines_[curve]; }

    Vec2 point_at(int curve, double s) const;
    /// Direction of the polyline leaving s forwards (towards s = segments) and backwards.
    Vec2 forward_direction(int curve, double s) const;
    Vec2 backward_direction(int curve, double s) const;

    /// Interior crossings of curves lo < hi (sa on lo, sb on hi), sorted by sa; shared end points are not crossings.
    /// A pair computed for the first time enters the shared cache, or with a `scratch` that scratch: calls with
    /// distinct scratches only read the shared cache and may run concurrently (with no call without one).
    const std::vector<Hit>& hits(int lo, int hi, HitScratch* scratch = nullptr);
    /// Moves the crossings of `scratch` into the shared cache (not concurrently with hits()).
    void absorb(HitScratch& scratch);

    /// Whether a point lies inside the domain (outer loop minus holes).
    bool inside_domain(const Vec2& p) const;

private:
    void flatten(const CandidateSet& candidates);
    bool check_usable(int curve) const;
    std::vector<Hit> compute_hits(int a, int b) const;

    int segments_ = 16;
    double scale_ = 0.0;
    std::vector<Vec2> boundary_uv_;
    std::vector<int> boundary_next_, boundary_prev_, loop_of_, index_in_loop_;
    std::vector<int> port_vertex_;
    std::vector<std::array<int, 2>> ports_;
    std::vector<std::vector<Vec2>> polylines_;
    std::vector<Box2> boxes_;
    std::vector<char> usable_;
    KeyMap<std::uint32_t> hit_index_;       ///< pair key -> position in hit_cache_
    std::deque<std::vector<Hit>> hit_cache_; ///< (a deque: what hits() returned stays where it is)
};

enum class FaceKind : std::uint8_t {
    Exterior, ///< outside the outer loop or inside a hole (has a boundary edge traversed backwards)
    Regular,  ///< a bounded face of the region
    Outline,  ///< the outer outline of a component not connected to the outer loop (a hole with its curves)
};

/// The planar graph of some curves and boundary edges: vertices, edges split at crossings, and the
/// faces traced with the face on the left of each half-edge (half-edge h lies on edge h / 2, forwards when even).
struct Arrangement {
    struct Vertex {
        Vec2 p = Vec2::Zero();
        std::uint64_t key = 0; ///< identifies the vertex across arrangements
        int boundary = -1;     ///< boundary point, or -1 for a crossing
    };
    struct Edge {
        int u = -1, v = -1;
        int curve = -1;  ///< candidate curve, or -1 for a boundary edge
        int bedge = -1;  ///< boundary edge, or -1 for a curve piece
        double s0 = 0.0, s1 = 0.0; ///< polyline parameter range of a curve piece
    };
    std::vector<Vertex> vertices;
    std::vector<Edge> edges;
    std::vector<int> next;    ///< per half-edge: the next half-edge of its face
    std::vector<int> face_of; ///< per half-edge: its face
    std::vector<int> face_start{0}; ///< per face: where its cycle begins in face_edges; then face_edges.size()
    std::vector<int> face_edges;    ///< the faces' half-edge cycles, one after another
    std::vector<FaceKind> kinds;

    int face_count() const { return static_cast<int>(face_start.size()) - 1; }
    /// The half-edge cycle of face f.
    std::span<const int> face(int f) const
    {
        return {face_edges.data() + face_start[f], static_cast<std::size_t>(face_start[f + 1] - face_start[f])};
    }
    int origin(int h) const { return (h & 1) ? edges[h >> 1].v : edges[h >> 1].u; }
    int target(int h) const { return (h & 1) ? edges[h >> 1].u : edges[h >> 1].v; }
    /// Curve of the edge (>= 0) or -(boundary edge + 1).
    int source(int h) const { const Edge& e = edges[h >> 1]; return e.curve >= 0 ? e.curve : -(e.bedge + 1); }
    /// A hash of the face's cycle of vertices and edge sources, independent of where the trace started.
    std::uint64_t face_hash(int f) const;
    std::vector<int> face_vertices(int f) const;
};

/// The working arrays of build_arrangement, kept between builds so that a build allocates little once they grew.
struct ArrangementBuffers {
    struct Stop {
        int curve; ///< index into the curves built
        double s;
        int vertex;
    };
    struct Out {
        int vertex;
        double angle;
        int h;
    };
    std::vector<int> local; ///< boundary point -> its vertex during a build; all -1 between builds
    std::vector<Stop> stops, sorted;
    std::vector<int> count, first, fill, position;
    std::vector<Out> outs;
};

/// Builds into `out` (its arrays reused) the arrangement of `curves` (usable candidates, no two on one port) and
/// `boundary_edges`; crossings are looked up as CurveGeometry::hits does with `scratch`.
void build_arrangement(CurveGeometry& geometry, std::span<const int> curves, std::span<const int> boundary_edges,
                       Arrangement& out, ArrangementBuffers& buffers, HitScratch* scratch = nullptr);

/// The acute angle in [0, pi/2] between two curves at their crossing.
double crossing_angle(const CurveGeometry& geometry, int a, int b, const Hit& hit);

} // namespace remesh::selection_detail
