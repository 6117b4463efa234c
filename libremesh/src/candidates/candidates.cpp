// All candidate curves of a region: minimum bending energy cubics between ports, minus those crossing or leaving the domain (paper Section 5).
#include "bending.h"
#include "plane_geometry.h"
#include "remesh/candidates/candidates.h"
#include "remesh/core/errors.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace remesh {
namespace {

using candidates_detail::inside_polygon;
using candidates_detail::overlap_beyond_shared_end;
using candidates_detail::segments_intersect;

constexpr int kFlatSegments = 24; // segments of a candidate's polyline for the boundary tests

/// A straight boundary edge between two consecutive constraint points of one loop.
struct BoundaryEdge {
    Vec2 a, b;
    int loop = -1, i = -1, j = -1; ///< loop and the indices of its two points
};

/// Where a curve's polyline touches the boundary legitimately: at its own end point (loop, index).
struct EndPoint {
    Vec2 uv;
    int loop = -1, index = -1;
    bool is_end_of(const BoundaryEdge& e) const { return e.loop == loop && (e.i == index || e.j == index); }
};

/// The boundary edges of a domain in a uniform grid, with the loop polygons for inside tests.
class BoundaryIndex {
public:
    explicit BoundaryIndex(const RegionDomain& domain)
    {
        Vec2 lo = Vec2::Constant(INFINITY), hi = Vec2::Constant(-INFINITY);
        double total = 0.0;
        for (int l = 0; l < int(domain.loops.size()); ++l) {
            const auto& pts = domain.loops[l].points;
            polygons_.emplace_back();
            for (int i = 0; i < int(pts.size()); ++i) {
                const int j = (i + 1) % int(pts.size());
                edges_.push_back({pts[i].uv, pts[j].uv, l, i, j});
                polygons_.back().push_back(pts[i].uv);
                lo = lo.cwiseMin(pts[i].uv);
                hi = hi.cwiseMax(pts[i].uv);
                total += (pts[j].uv - pts[i].uv).norm();
            }
        }
        const Vec2 extent = hi - lo;
        cell_ = std::max({total / edges_.size(), 1e-3 * extent.maxCoeff(), 1e-300});
        origin_ = lo;
        nx_ = std::clamp(int(extent.x() / cell_) + 1, 1, 512);
        ny_ = std::clamp(int(extent.y() / cell_) + 1, 1, 512);
        cell_ = std::max(cell_, std::max(extent.x() / nx_, extent.y() / ny_) * (1 + 1e-9));
        cells_.assign(std::size_t(nx_) * ny_, {});
        for (int e = 0; e < int(edges_.size()); ++e)
            for_cells(edges_[e].a, edges_[e].b, [&](int c) { cells_[c].push_back(e); });
    }

    /// Marks over the boundary edges for crosses(), one per concurrent caller.
    struct Marks {
        std::vector<unsigned> stamp;
        unsigned query = 0;
    };

    /// Whether the polyline from a to b meets a boundary edge anywhere but at its own two end points.
    bool crosses(const std::array<Vec2, kFlatSegments + 1>& line, const EndPoint& a, const EndPoint& b, Marks& marks) const
    {
        if (marks.stamp.size() != edges_.size())
            marks.stamp.assign(edges_.size(), 0);
        for (int s = 0; s < kFlatSegments; ++s) {
            const Vec2& p = line[s];
            const Vec2& q = line[s + 1];
            const unsigned query = ++marks.query;
            bool hit = false;
            for_cells(p, q, [&](int c) {
                for (int e : cells_[c]) {
                    if (hit || marks.stamp[e] == query)
                        continue;
                    marks.stamp[e] = query;
                    hit = segment_hits_edge(p, q, s, edges_[e], a, b);
                }
            });
            if (hit)
                return true;
        }
        return false;
    }

    /// Inside the outer loop and outside every hole (even-odd per loop).
    bool inside(const Vec2& q) const
    {
        if (!inside_polygon(polygons_[0], q))
            return false;
        for (std::size_t l = 1; l < polygons_.size(); ++l)
            if (inside_polygon(polygons_[l], q))
                return false;
        return true;
    }

private:
    bool segment_hits_edge(const Vec2& p, const Vec2& q, int s, const BoundaryEdge& e, const EndPoint& a,
                           const EndPoint& b) const
    {
        // The first and last polyline segments start at a boundary point shared with its incident edges.
        if (s == 0 && a.is_end_of(e))
            return overlap_beyond_shared_end(a.uv, q, e.i == a.index ? e.b : e.a) ||
                   (b.is_end_of(e) && kFlatSegments == 1);
        if (s == kFlatSegments - 1 && b.is_end_of(e))
            return overlap_beyond_shared_end(b.uv, p, e.i == b.index ? e.b : e.a);
        return segments_intersect(p, q, e.a, e.b);
    }

    template <class F>
    void for_cells(const Vec2& p, const Vec2& q, F&& f) const
    {
        const auto ix = [&](double x) { return int(std::clamp((x - origin_.x()) / cell_, 0.0, double(nx_ - 1))); };
        const auto iy = [&](double y) { return int(std::clamp((y - origin_.y()) / cell_, 0.0, double(ny_ - 1))); };
        const int x0 = ix(std::min(p.x(), q.x())), x1 = ix(std::max(p.x(), q.x()));
        const int y0 = iy(std::min(p.y(), q.y())), y1 = iy(std::max(p.y(), q.y()));
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x)
                f(y * nx_ + x);
    }

    std::vector<BoundaryEdge> edges_;
    std::vector<std::vector<Vec2>> polygons_;
    std::vector<std::vector<int>> cells_;
    Vec2 origin_ = Vec2::Zero();
    double cell_ = 1.0;
    int nx_ = 1, ny_ = 1;
};

void validate(const RegionDomain& domain)
{
    if (domain.loops.empty())
        throw InvalidInput("compute_candidates: region " + std::to_string(domain.region) + " has no boundary loop");
    for (const DomainLoop& loop : domain.loops) {
        if (loop.points.size() < 3)
            throw InvalidInput("compute_candidates: a boundary loop of region " + std::to_string(domain.region) +
                               " has fewer than three points");
        for (const BoundaryPoint& p : loop.points)
            if (!p.uv.allFinite())
                throw InvalidInput("compute_candidates: non-finite parameter position in region " +
                                   std::to_string(domain.region));
    }
}

std::vector<Port> collect_ports(const RegionDomain& domain)
{
    std::vector<Port> ports;
    for (int l = 0; l < int(domain.loops.size()); ++l)
        for (int i = 0; i < int(domain.loops[l].points.size()); ++i)
            for (int t = 0; t < int(domain.loops[l].points[i].tangents.size()); ++t)
                ports.push_back({l, i, t});
    return ports;
}

std::array<Vec2, kFlatSegments + 1> flatten(const Bezier2& b)
{
    std::array<Vec2, kFlatSegments + 1> line;
    for (int k = 0; k <= kFlatSegments; ++k)
        line[k] = b.eval(double(k) / kFlatSegments);
    line.front() = b.p[0];
    line.back() = b.p[3];
    return line;
}

/// Appends to `row` the candidates of port i with the ports after it, in their order, and counts the pairs discarded
/// (its ports are left alone).
void port_row(const RegionDomain& domain, const std::vector<Port>& ports, const BoundaryIndex& boundary, int i,
              const CandidateOptions& options, BoundaryIndex::Marks& marks, CandidateSet& row)
{
    const auto point_of = [&](const Port& p) -> const BoundaryPoint& { return domain.loops[p.loop].points[p.point]; };
    const Port& pa = ports[i];
    const BoundaryPoint& a = point_of(pa);
    for (int j = i + 1; j < int(ports.size()); ++j) {
        const Port& pb = ports[j];
        if (pa.loop == pb.loop && pa.point == pb.point)
            continue;
        const BoundaryPoint& b = point_of(pb);
        // The boundary test comes before the energy, the dearest of the acceptance tests: most curves of a
        // region cross its boundary.
        candidates_detail::BendingMinimum minimum;
        if (!candidates_detail::minimize_bending(a.uv, a.tangents[pa.tangent], b.uv, b.tangents[pb.tangent], minimum, options)) {
            ++row.discarded_failed;
            continue;
        }
        const auto line = flatten(minimum.curve.bezier);
        if (boundary.crosses(line, {a.uv, pa.loop, pa.point}, {b.uv, pb.loop, pb.point}, marks) ||
            !boundary.inside(line[kFlatSegments / 2])) {
            ++row.discarded_crossing;
            continue;
        }
        if (!candidates_detail::accept_bending(minimum, options)) {
            ++row.discarded_failed;
            continue;
        }
        minimum.curve.port_a = i;
        minimum.curve.port_b = j;
        row.curves.push_back(minimum.curve);
    }
}

} // namespace

CandidateSet compute_candidates(const RegionDomain& domain, const CandidateOptions& options)
{
    validate(domain);
    CandidateSet set;
    set.ports = collect_ports(domain);
    const BoundaryIndex boundary(domain);
    const int n = int(set.ports.size());
    // Rows of ports in blocks; with parallel_pairs the rows of a block run on several workers, each with marks of
    // its own. Progress is reported between blocks, on the calling thread.
    constexpr int kBlocks = 16;
    // Serially every row appends to the set; in parallel each row has a list of its own, joined in order at the end.
    std::vector<CandidateSet> rows(options.parallel_pairs ? n : 0);
    BoundaryIndex::Marks serial_marks;
    tbb::enumerable_thread_specific<BoundaryIndex::Marks> worker_marks;
    for (int block = 0; block < kBlocks; ++block) {
        const int begin = n * block / kBlocks, end = n * (block + 1) / kBlocks;
        report_progress(options.progress, "candidates", double(begin) / std::max(n, 1));
        if (options.parallel_pairs) {
            tbb::this_task_arena::isolate([&] { // a waiting worker takes no other region's work meanwhile
                tbb::parallel_for(begin, end, [&](int i) {
                    port_row(domain, set.ports, boundary, i, options, worker_marks.local(), rows[i]);
                });
            });
        } else {
            for (int i = begin; i < end; ++i)
                port_row(domain, set.ports, boundary, i, options, serial_marks, set);
        }
    }
    for (CandidateSet& row : rows) {
        set.curves.insert(set.curves.end(), row.curves.begin(), row.curves.end());
        set.discarded_crossing += row.discarded_crossing;
        set.discarded_failed += row.discarded_failed;
        row = {};
    }
    report_progress(options.progress, "candidates", 1.0);
    return set;
}

} // namespace remesh
