// A set of selected curves with its arrangement, per-face energies and incremental move evaluation (paper Section 6.1).
//
// Locality argument: a move changes the arrangement only inside the union U of the current faces that a
// removed curve bounds or an added curve passes through (those at its end points and on both sides of
// every piece it crosses). Inside U, the new faces are exactly the faces of the arrangement of the curves
// and boundary edges that bound faces of U (after the move), so only that small arrangement is built; a
// face of it lies in U when its first half-edge is a piece of an added curve or has a face of U on its left.
#include "configuration.h"

#include "face_rating.h"
#include "remesh/core/errors.h"
#include "remesh/core/math.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace remesh::selection_detail {

namespace {
constexpr double kDegenerateSide = 1e-9; // a face side shorter than this times the region's size is degenerate

bool contains(std::span<const int> list, int value) { return std::find(list.begin(), list.end(), value) != list.end(); }

} // namespace

Configuration::Configuration(CurveGeometry& geometry, const SelectionOptions& options)
    : geometry_(geometry), options_(options), port_owner_(geometry.port_count(), -1)
{
    rebuild();
    energy_ = full_energy();
}

void Configuration::reset(std::vector<int> selected)
{
    std::sort(selected.begin(), selected.end());
    selected.erase(std::unique(selected.begin(), selected.end()), selected.end());
    std::fill(port_owner_.begin(), port_owner_.end(), -1);
    for (int c : selected) {
        if (c < 0 || c >= geometry_.curve_count())
            throw InvalidInput("selection: curve index " + std::to_string(c) + " out of range");
        for (int end = 0; end < 2; ++end) {
            int& owner = port_owner_[geometry_.curve_port(c, end)];
            if (owner >= 0)
                throw InvalidInput("selection: curves " + std::to_string(owner) + " and " + std::to_string(c) + " share a port");
            owner = c;
        }
    }
    selected_ = std::move(selected);
    rebuild();
    energy_ = current_energy();
}

double Configuration::current_energy() const
{
    for (int c : selected_)
        if (!geometry_.usable(c))
            return kInf;
    return full_energy();
}

double Configuration::full_energy() const
{
    double sum = 0.0;
    for (double e : face_energies_)
        sum += e;
    return sum;
}

void Configuration::rebuild()
{
    slot_.assign(geometry_.curve_count(), -1);
    for (std::size_t i = 0; i < selected_.size(); ++i)
        slot_[selected_[i]] = static_cast<int>(i);
    std::vector<int> all_edges(geometry_.boundary_count());
    for (int b = 0; b < geometry_.boundary_count(); ++b)
        all_edges[b] = b;
    build_arrangement(geometry_, selected_, all_edges, arrangement_, serial_.buffers);

    // Curve pieces follow the boundary edges, curve after curve in the order of selected_.
    curve_edges_.assign(selected_.size(), {0, 0});
    const int ne = static_cast<int>(arrangement_.edges.size());
    for (int e = geometry_.boundary_count(), i = 0; e < ne; ++i) {
        int last = e;
        while (last < ne && arrangement_.edges[last].curve == selected_[i])
            ++last;
        curve_edges_[i] = {e, last};
        e = last;
    }

    const int nf = arrangement_.face_count();
    face_energies_.assign(nf, 0.0);
    face_hashes_.assign(nf, 0);
    face_index_.clear();
    for (int f = 0; f < nf; ++f) {
        if (arrangement_.kinds[f] == FaceKind::Exterior)
            continue;
        face_hashes_[f] = arrangement_.face_hash(f);
        face_index_.insert(face_hashes_[f], f);
        face_energies_[f] = face_energy(arrangement_, f);
    }

    vertex_faces_.assign(geometry_.boundary_count(), {});
    neighbours_.assign(selected_.size(), {});
    for (int f = 0; f < nf; ++f) {
        if (arrangement_.kinds[f] == FaceKind::Exterior)
            continue;
        std::vector<int> curves;
        for (int h : arrangement_.face(f)) {
            const int b = arrangement_.vertices[arrangement_.origin(h)].boundary;
            if (b >= 0 && !contains(vertex_faces_[b], f))
                vertex_faces_[b].push_back(f);
            const int c = arrangement_.edges[h >> 1].curve;
            if (c >= 0 && !contains(curves, c))
                curves.push_back(c);
        }
        for (int a : curves)
            for (int b : curves)
                if (a != b && !contains(neighbours_[slot_of(a)], b))
                    neighbours_[slot_of(a)].push_back(b);
    }
    for (auto& list : neighbours_)
        std::sort(list.begin(), list.end());
}

double Configuration::face_energy(const Arrangement& arrangement, int f, EvaluationScratch* worker)
{
    if (arrangement.kinds[f] == FaceKind::Outline)
        return options_.topology_penalty;
    const std::uint64_t hash = arrangement.face_hash(f);
    if (const double* known = energy_cache_.find(hash))
        return *known;
    if (worker)
        if (const double* mine = worker->energies.find(hash))
            return *mine;
    const std::vector<int> ids = arrangement.face_vertices(f);
    std::vector<Vec2> pts;
    pts.reserve(ids.size());
    for (int v : ids)
        pts.push_back(arrangement.vertices[v].p);
    // Near-coincident vertices (three curves through one point, a crossing on a boundary point) make the
    // arrangement ill-defined: such a configuration is rejected.
    const double min_side = kDegenerateSide * geometry_.scale();
    bool degenerate = false;
    for (std::size_t i = 0; i < pts.size() && !degenerate; ++i)
        degenerate = (pts[(i + 1) % pts.size()] - pts[i]).norm() <= min_side;
    const double e = degenerate ? kInf : rate_face(ids, pts, options_);
    (worker ? worker->energies : energy_cache_).insert(hash, e);
    return e;
}

int Configuration::slot_of(int curve) const
{
    if (!is_selected(curve))
        throw InvalidInput("selection: curve " + std::to_string(curve) + " is not selected");
    return slot_[curve];
}

bool Configuration::valid_move(std::span<const int> removed, std::span<const int> added) const
{
    for (std::size_t i = 0; i < removed.size(); ++i)
        if (!is_selected(removed[i]) || contains(removed.subspan(i + 1), removed[i]))
            return false;
    for (std::size_t i = 0; i < added.size(); ++i) {
        const int a = added[i];
        if (a < 0 || a >= geometry_.curve_count() || !geometry_.usable(a) || contains(added.subspan(i + 1), a))
            return false;
        if (is_selected(a) && !contains(removed, a))
            return false;
        for (int end = 0; end < 2; ++end) {
            const int port = geometry_.curve_port(a, end);
            const int owner = port_owner_[port];
            if (owner >= 0 && !contains(removed, owner))
                return false;
            for (std::size_t j = i + 1; j < added.size(); ++j)
                if (geometry_.curve_port(added[j], 0) == port || geometry_.curve_port(added[j], 1) == port)
                    return false;
        }
    }
    return true;
}

int Configuration::old_face_of_piece(int curve, double s0, double s1, bool backwards) const
{
    const auto [first, last] = curve_edges_[slot_of(curve)];
    const double mid = 0.5 * (s0 + s1);
    int lo = first, hi = last - 1;
    while (lo < hi) { // the first piece ending after mid
        const int m = (lo + hi) / 2;
        if (arrangement_.edges[m].s1 <= mid)
            lo = m + 1;
        else
            hi = m;
    }
    return arrangement_.face_of[2 * lo + (backwards ? 1 : 0)];
}

void Configuration::collect_touched(std::span<const int> removed, std::span<const int> added, EvaluationScratch* worker)
{
    EvaluationScratch& scratch = scratch_for(worker);
    std::vector<int>& touched = scratch.touched;
    touched.clear();
    // Marks outlive arrangements: every call takes a new value, so a mark left by an earlier one never matches.
    if (scratch.stamp.size() < static_cast<std::size_t>(arrangement_.face_count()))
        scratch.stamp.resize(arrangement_.face_count(), 0);
    const int mark = ++scratch.stamp_value;
    auto add = [&](int f) {
        if (f >= 0 && arrangement_.kinds[f] != FaceKind::Exterior && scratch.stamp[f] != mark) {
            scratch.stamp[f] = mark;
            touched.push_back(f);
        }
    };
    for (int r : removed) {
        const auto [first, last] = curve_edges_[slot_of(r)];
        for (int e = first; e < last; ++e) {
            add(arrangement_.face_of[2 * e]);
            add(arrangement_.face_of[2 * e + 1]);
        }
    }
    for (int a : added) {
        for (int end = 0; end < 2; ++end)
            for (int f : vertex_faces_[geometry_.curve_vertex(a, end)])
                add(f);
        for (int d : selected_) {
            if (contains(removed, d) || !geometry_.box(a).intersects(geometry_.box(d)))
                continue;
            const auto& hits = geometry_.hits(std::min(a, d), std::max(a, d), worker ? &worker->hits : nullptr);
            for (const Hit& hit : hits) {
                const double s = d < a ? hit.sa : hit.sb;
                add(old_face_of_piece(d, s, s, false));
                add(old_face_of_piece(d, s, s, true));
            }
        }
    }
}

MoveEvaluation Configuration::evaluate(std::span<const int> removed, std::span<const int> added, EvaluationScratch* worker)
{
    MoveEvaluation result;
    if (!valid_move(removed, added)) {
        result.delta = kInf;
        return result;
    }
    collect_touched(removed, added, worker);
    EvaluationScratch& scratch = scratch_for(worker);
    const std::vector<int>& touched = scratch.touched;

    std::vector<int>& curves = scratch.curves;
    std::vector<int>& bedges = scratch.bedges;
    curves.assign(added.begin(), added.end());
    bedges.clear();
    double old_sum = 0.0;
    for (int f : touched) {
        old_sum += face_energies_[f];
        result.faces.push_back(face_hashes_[f]);
        for (int h : arrangement_.face(f)) {
            const Arrangement::Edge& e = arrangement_.edges[h >> 1];
            if (e.bedge >= 0)
                bedges.push_back(e.bedge);
            else if (!contains(removed, e.curve))
                curves.push_back(e.curve);
        }
    }
    std::sort(curves.begin(), curves.end());
    curves.erase(std::unique(curves.begin(), curves.end()), curves.end());
    std::sort(bedges.begin(), bedges.end());
    bedges.erase(std::unique(bedges.begin(), bedges.end()), bedges.end());

    Arrangement& local = scratch.local;
    build_arrangement(geometry_, curves, bedges, local, scratch.buffers, worker ? &worker->hits : nullptr);
    double new_sum = 0.0;
    for (int f = 0; f < local.face_count() && new_sum < kInf; ++f) {
        if (local.kinds[f] == FaceKind::Exterior)
            continue;
        const int h = local.face(f).front();
        const Arrangement::Edge& e = local.edges[h >> 1];
        bool inside = false;
        if (e.curve < 0)
            inside = (h & 1) == 0;
        else if (contains(added, e.curve))
            inside = true;
        else {
            const int old = old_face_of_piece(e.curve, e.s0, e.s1, (h & 1) != 0);
            inside = old >= 0 && scratch.stamp[old] == scratch.stamp_value;
        }
        if (inside)
            new_sum += face_energy(local, f, worker);
    }
    if (!(new_sum < kInf))
        result.delta = kInf;
    else if (!(old_sum < kInf))
        result.delta = -kInf;
    else
        result.delta = new_sum - old_sum;
    return result;
}

void Configuration::absorb(EvaluationScratch& worker)
{
    // Two workers may have rated one face: the values are equal.
    worker.energies.for_each([&](std::uint64_t hash, double e) { energy_cache_.insert(hash, e); });
    worker.energies.clear();
    geometry_.absorb(worker.hits);
}

double Configuration::apply(std::span<const int> removed, std::span<const int> added)
{
    std::vector<int> next;
    for (int c : selected_)
        if (!contains(removed, c))
            next.push_back(c);
    for (int r : removed)
        for (int end = 0; end < 2; ++end)
            port_owner_[geometry_.curve_port(r, end)] = -1;
    for (int a : added) {
        next.push_back(a);
        for (int end = 0; end < 2; ++end)
            port_owner_[geometry_.curve_port(a, end)] = a;
    }
    std::sort(next.begin(), next.end());
    selected_ = std::move(next);
    rebuild();
    const double before = energy_;
    energy_ = current_energy();
    if (std::isfinite(before) && std::isfinite(energy_))
        return energy_ - before;
    return energy_ == before ? 0.0 : energy_ < before ? -kInf : kInf;
}

int Configuration::nearest_cycle(const std::vector<std::vector<int>>& cycles, const Vec2& p) const
{
    int best = -1;
    double best_d = kInf;
    for (int i = 0; i < static_cast<int>(cycles.size()); ++i) {
        const std::vector<int>& c = cycles[i];
        for (std::size_t k = 0; k < c.size(); ++k) {
            const Vec2& a = arrangement_.vertices[c[k]].p;
            const Vec2& b = arrangement_.vertices[c[(k + 1) % c.size()]].p;
            const Vec2 ab = b - a;
            const double t = ab.squaredNorm() > 0.0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
            const double d = (a + t * ab - p).squaredNorm();
            if (d < best_d) {
                best_d = d;
                best = i;
            }
        }
    }
    return best;
}

std::vector<std::vector<int>> Configuration::face_cycles() const
{
    std::vector<std::vector<int>> cycles;
    auto positions = [&](const std::vector<int>& ids) {
        std::vector<Vec2> pts;
        for (int v : ids)
            pts.push_back(arrangement_.vertices[v].p);
        return pts;
    };
    const int nf = arrangement_.face_count();
    for (int f = 0; f < nf; ++f)
        if (arrangement_.kinds[f] == FaceKind::Regular)
            cycles.push_back(arrangement_.face_vertices(f));
    for (int f = 0; f < nf; ++f) {
        if (arrangement_.kinds[f] != FaceKind::Outline)
            continue;
        const std::vector<int> outline = arrangement_.face_vertices(f);
        // The smallest face around a point of the outline; for a hole of almost no area, whose points may fall on
        // or just outside the sides of the face around it, the face nearest to its first point.
        std::vector<std::vector<Vec2>> polys;
        std::vector<double> areas;
        for (const std::vector<int>& c : cycles) {
            polys.push_back(positions(c));
            areas.push_back(signed_area(polys.back()));
        }
        int best = -1;
        double best_area = kInf;
        for (std::size_t k = 0; k < outline.size() && best < 0; ++k) {
            const Vec2 p = arrangement_.vertices[outline[k]].p;
            for (int i = 0; i < static_cast<int>(cycles.size()); ++i)
                if (areas[i] > 0.0 && areas[i] < best_area && inside_polygon(polys[i], p)) {
                    best = i;
                    best_area = areas[i];
                }
        }
        if (best < 0)
            best = nearest_cycle(cycles, arrangement_.vertices[outline[0]].p);
        if (best < 0)
            continue;
        // Splice through a doubled edge between the closest vertices of the face and the outline.
        std::vector<int>& outer = cycles[best];
        std::size_t bi = 0, bj = 0;
        double best_d = kInf;
        for (std::size_t i = 0; i < outer.size(); ++i)
            for (std::size_t j = 0; j < outline.size(); ++j) {
                const double d = (arrangement_.vertices[outer[i]].p - arrangement_.vertices[outline[j]].p).squaredNorm();
                if (d < best_d) {
                    best_d = d;
                    bi = i;
                    bj = j;
                }
            }
        std::vector<int> spliced;
        for (std::size_t k = 0; k <= outer.size(); ++k)
            spliced.push_back(outer[(bi + k) % outer.size()]);
        for (std::size_t k = 0; k <= outline.size(); ++k)
            spliced.push_back(outline[(bj + k) % outline.size()]);
        outer = std::move(spliced);
    }
    return cycles;
}

RegionMesh2D Configuration::mesh(double* energy) const
{
    RegionMesh2D out;
    for (const auto& v : arrangement_.vertices) {
        MeshPoint2D p;
        p.uv = v.p;
        if (v.boundary >= 0) {
            p.loop = geometry_.loop_of(v.boundary);
            p.index = geometry_.index_in_loop(v.boundary);
        }
        out.points.push_back(p);
    }
    for (const std::vector<int>& cycle : face_cycles()) {
        std::vector<Vec2> pts;
        for (int v : cycle)
            pts.push_back(arrangement_.vertices[v].p);
        rate_face(cycle, pts, options_, &out.faces);
    }
    if (energy)
        *energy = full_energy();
    return out;
}

} // namespace remesh::selection_detail
