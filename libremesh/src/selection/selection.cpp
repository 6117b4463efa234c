// Combinatorial curve selection: greedy phase I, steepest-descent phase II, escape phase III (paper Section 6.1), and an optional annealing search (Section 9).
#include "remesh/selection/selection.h"

#include "configuration.h"
#include "remesh/core/errors.h"
#include "remesh/core/math.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <unordered_map>
#include <unordered_set>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace remesh {

using namespace selection_detail;

namespace {

using Clock = std::chrono::steady_clock;

constexpr std::size_t kParallelBatch = 32; // fewer moves to evaluate are not worth handing to other workers

/// A move of phase II: the selected curves it removes and the candidates it adds (sorted).
struct Move {
    std::vector<int> removed, added;
};

std::uint64_t move_key(const Move& m)
{
    std::uint64_t h = kFnv1aBasis;
    auto eat = [&](std::uint64_t v) { h = fnv1a_mix(h, v); };
    for (int r : m.removed)
        eat(static_cast<std::uint64_t>(r) + 1);
    eat(0);
    for (int a : m.added)
        eat(static_cast<std::uint64_t>(a) + 1);
    return h;
}

double unsigned_angle(const Vec2& a, const Vec2& b)
{
    return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
}

} // namespace

class CurveSelector::Impl {
public:
    Impl(const RegionDomain& domain, const CandidateSet& candidates, const SelectionOptions& options)
        : options_(options), geometry_(domain, candidates, options.flatten_segments),
          config_(geometry_, options_), start_(Clock::now())
    {
        port_curves_.resize(geometry_.port_count());
        for (int c = 0; c < geometry_.curve_count(); ++c) {
            if (!geometry_.usable(c))
                continue;
            ++stats_.usable_candidates;
            const int a = geometry_.curve_port(c, 0), b = geometry_.curve_port(c, 1);
            port_curves_[a].push_back(c);
            port_curves_[b].push_back(c);
            auto [it, inserted] = by_ports_.try_emplace(pair_key(a, b), c);
            if (!inserted && candidates.curves[c].bending_energy < candidates.curves[it->second].bending_energy)
                it->second = c;
        }
        stats_.candidates = geometry_.curve_count();
        for (const DomainLoop& loop : domain.loops)
            loop_sizes_.push_back(static_cast<int>(loop.points.size()));
    }

    double energy() const { return config_.energy(); }
    const std::vector<int>& selected() const { return config_.selected(); }
    bool usable(int c) const { return c >= 0 && c < geometry_.curve_count() && geometry_.usable(c); }
    int curve_at_port(int port) const { return config_.port_owner(port); }

    double delta(const Move& m)
    {
        const std::uint64_t key = move_key(m);
        if (const CachedMove* c = cached(m, key)) {
            ++stats_.moves_cached;
            return c->eval.delta;
        }
        return record(m, key, config_.evaluate(m.removed, m.added));
    }

    /// delta() of every move, in their order: the moves not cached are evaluated in parallel, each worker with
    /// a scratch of its own, so the values (and the choices made from them) do not depend on the threads.
    std::vector<double> deltas(const std::vector<Move>& moves)
    {
        std::vector<double> out(moves.size());
        std::vector<std::uint64_t> keys(moves.size());
        std::vector<std::size_t> todo;
        for (std::size_t i = 0; i < moves.size(); ++i) {
            keys[i] = move_key(moves[i]);
            if (const CachedMove* c = cached(moves[i], keys[i])) {
                ++stats_.moves_cached;
                out[i] = c->eval.delta;
            } else {
                todo.push_back(i);
            }
        }
        std::vector<MoveEvaluation> evals(todo.size());
        if (options_.parallel_moves && todo.size() >= kParallelBatch) {
            tbb::this_task_arena::isolate([&] { // a waiting worker takes no other region's work meanwhile
                tbb::parallel_for(tbb::blocked_range<std::size_t>(0, todo.size()), [&](const auto& range) {
                    EvaluationScratch& scratch = scratch_.local();
                    for (std::size_t k = range.begin(); k != range.end(); ++k)
                        evals[k] = config_.evaluate(moves[todo[k]].removed, moves[todo[k]].added, &scratch);
                });
            });
            for (EvaluationScratch& scratch : scratch_)
                config_.absorb(scratch);
        } else {
            for (std::size_t k = 0; k < todo.size(); ++k)
                evals[k] = config_.evaluate(moves[todo[k]].removed, moves[todo[k]].added);
        }
        for (std::size_t k = 0; k < todo.size(); ++k)
            out[todo[k]] = record(moves[todo[k]], keys[todo[k]], std::move(evals[k]));
        return out;
    }

    bool apply(const Move& m)
    {
        const double d = delta(m);
        if (!(d < kInf)) // -infinity (from an invalid configuration to a valid one) is applied
            return false;
        config_.apply(m.removed, m.added);
        ++stats_.moves_accepted;
        return true;
    }

    /// A step of phase II: kept only if the rebuilt arrangement confirms a change below `limit`; otherwise
    /// undone and not tried again in this descent. The change predicted from the touched faces alone can
    /// miss faces on regions with many holes; the check makes every kept step a true descent, so phase II ends.
    bool descend(const Move& m, double limit)
    {
        if (config_.apply(m.removed, m.added) < limit) {
            ++stats_.moves_accepted;
            return true;
        }
        config_.apply(m.added, m.removed);
        refuted_.insert(move_key(m));
        ++stats_.moves_refuted;
        return false;
    }

    void phase1()
    {
        const auto t0 = Clock::now();
        std::vector<std::pair<double, int>> order;
        for (int c = 0; c < geometry_.curve_count(); ++c)
            if (geometry_.usable(c))
                order.emplace_back(endpoint_score(c), c);
        std::sort(order.begin(), order.end());
        for (const auto& [score, c] : order) {
            if (out_of_time())
                break;
            if (config_.port_owner(geometry_.curve_port(c, 0)) < 0 && config_.port_owner(geometry_.curve_port(c, 1)) < 0)
                apply({{}, {c}});
        }
        stats_.phase1_s += seconds_since(t0);
        stats_.energy_phase1 = energy();
        report_progress(options_.progress, "selection", 1.0 / 3.0);
    }

    void phase2()
    {
        const auto t0 = Clock::now();
        refuted_.clear();
        while (stats_.moves_accepted < options_.max_moves && !out_of_time()) {
            std::vector<Move> moves;
            for_each_move([&](Move&& m) {
                if (refuted_.empty() || refuted_.count(move_key(m)) == 0)
                    moves.push_back(std::move(m));
            });
            const double limit = -1e-10 * std::max(1.0, std::abs(energy()));
            const std::vector<double> d = deltas(moves);
            const auto best = std::min_element(d.begin(), d.end()); // the first of the least
            if (best == d.end() || !(*best < limit))
                break;
            descend(moves[best - d.begin()], limit);
        }
        stats_.phase2_s += seconds_since(t0);
        stats_.energy_phase2 = energy();
    }

    void phase3()
    {
        const auto t0 = Clock::now();
        const double p2 = stats_.phase2_s, e2 = stats_.energy_phase2;
        std::vector<int> best_selection = selected();
        double best_energy = energy();
        remove_small_angle_curves();
        int without_gain = 0;
        for (int round = 0; round < geometry_.port_count() && !out_of_time(); ++round) {
            if (!add_least_energy_curve())
                break;
            phase2();
            if (energy() < best_energy - 1e-10 * std::max(1.0, std::abs(best_energy))) {
                best_energy = energy();
                best_selection = selected();
                without_gain = 0;
            } else if (options_.phase3_patience > 0 && ++without_gain >= options_.phase3_patience)
                break;
        }
        if (selected() != best_selection)
            config_.reset(best_selection);
        stats_.phase2_s = p2; // the phase II runs inside phase III count as phase III
        stats_.energy_phase2 = e2;
        stats_.phase3_s += seconds_since(t0);
        stats_.energy_phase3 = energy();
        report_progress(options_.progress, "selection", 1.0);
    }

    /// Annealing over local minima (the escape the paper's Section 9 suggests instead of phase III): each round
    /// kicks the current selection with random moves and descends with phase II; a worse minimum is accepted
    /// with probability exp(-dE / T), T falling linearly to 0; the best selection seen is restored at the end.
    void anneal()
    {
        const auto t0 = Clock::now();
        const double p2 = stats_.phase2_s, e2 = stats_.energy_phase2;
        if (!options_.phase3)
            stats_.energy_phase3 = energy();
        std::mt19937_64 rng(options_.seed * 0x9E3779B97F4A7C15ULL + 0x2545F4914F6CDD1DULL);
        const auto uniform = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
        std::vector<int> best = selected(), current = best;
        double best_energy = energy(), current_energy = best_energy;
        const double scale = std::abs(best_energy) / std::max<std::size_t>(1, best.size());
        const double tolerance = 1e-10 * std::max(1.0, std::abs(best_energy));
        const int rounds = std::max(0, options_.anneal_rounds);
        for (int round = 0; round < rounds && !out_of_time(); ++round) {
            for (int k = 0; k < options_.anneal_kick_moves; ++k) {
                std::vector<Move> moves;
                for_each_move([&](Move&& m) { moves.push_back(std::move(m)); });
                for (int tries = 0; tries < 8 && !moves.empty(); ++tries)
                    if (apply(moves[rng() % moves.size()]))
                        break;
            }
            phase2();
            const double e = energy();
            const double temperature = options_.anneal_temperature * scale * (1.0 - static_cast<double>(round) / rounds);
            if (e < best_energy - tolerance) {
                best_energy = e;
                best = selected();
                ++stats_.anneal_improvements;
            }
            if (e < current_energy || (temperature > 0.0 && uniform() < std::exp(-(e - current_energy) / temperature))) {
                current = selected();
                current_energy = e;
            } else {
                config_.reset(current);
            }
        }
        if (selected() != best)
            config_.reset(best);
        stats_.phase2_s = p2; // the phase II runs inside the search count as the search
        stats_.energy_phase2 = e2;
        stats_.anneal_s += seconds_since(t0);
    }

    SelectionResult result() const
    {
        SelectionResult r;
        r.selected = selected();
        r.mesh = config_.mesh(&r.energy);
        r.stats = stats_;
        r.stats.energy_final = r.energy;
        return r;
    }

    double move_delta(std::span<const int> removed, std::span<const int> added)
    {
        return delta(sorted_move(removed, added));
    }
    bool apply_move(std::span<const int> removed, std::span<const int> added) { return apply(sorted_move(removed, added)); }

private:
    static std::uint64_t pair_key(int a, int b)
    {
        return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | static_cast<std::uint32_t>(std::max(a, b));
    }
    static Move sorted_move(std::span<const int> removed, std::span<const int> added)
    {
        Move m{{removed.begin(), removed.end()}, {added.begin(), added.end()}};
        std::sort(m.removed.begin(), m.removed.end());
        std::sort(m.added.begin(), m.added.end());
        return m;
    }
    struct CachedMove {
        Move move;
        MoveEvaluation eval;
    };

    /// The cached evaluation of m, while every face it depends on still exists; else null.
    const CachedMove* cached(const Move& m, std::uint64_t key) const
    {
        const std::uint32_t* at = cache_index_.find(key);
        if (!at)
            return nullptr;
        const CachedMove& c = cache_[*at];
        if (c.move.removed != m.removed || c.move.added != m.added)
            return nullptr;
        for (std::uint64_t f : c.eval.faces)
            if (!config_.face_alive(f))
                return nullptr;
        return &c;
    }

    /// Counts and caches a fresh evaluation of m; returns its delta.
    double record(const Move& m, std::uint64_t key, MoveEvaluation eval)
    {
        ++stats_.moves_evaluated;
        const double d = eval.delta;
        if (eval.faces.empty()) // an invalid move (port conflict) depends on more than faces: not cached
            return d;
        if (const std::uint32_t* at = cache_index_.find(key)) {
            cache_[*at] = {m, std::move(eval)};
        } else {
            cache_index_.insert(key, static_cast<std::uint32_t>(cache_.size()));
            cache_.push_back({m, std::move(eval)});
        }
        return d;
    }

    int curve_between(int p, int q) const
    {
        const auto it = by_ports_.find(pair_key(p, q));
        return it == by_ports_.end() ? -1 : it->second;
    }
    int other_port(int c, int port) const
    {
        return geometry_.curve_port(c, 0) == port ? geometry_.curve_port(c, 1) : geometry_.curve_port(c, 0);
    }
    bool free(int port) const { return config_.port_owner(port) < 0; }

    /// Whether an end of c1 and an end of c2 lie within swap_port_window points of each other on one loop.
    bool ends_close(int c1, int c2) const
    {
        if (options_.swap_port_window <= 0)
            return true;
        for (int e1 = 0; e1 < 2; ++e1)
            for (int e2 = 0; e2 < 2; ++e2) {
                const int u = geometry_.curve_vertex(c1, e1), v = geometry_.curve_vertex(c2, e2);
                if (geometry_.loop_of(u) != geometry_.loop_of(v))
                    continue;
                const int n = loop_sizes_[geometry_.loop_of(u)];
                const int d = std::abs(geometry_.index_in_loop(u) - geometry_.index_in_loop(v));
                if (std::min(d, n - d) <= options_.swap_port_window)
                    return true;
            }
        return false;
    }

    bool out_of_time()
    {
        if (seconds_since(start_) > options_.time_budget_s)
            stats_.budget_exhausted = true;
        return stats_.budget_exhausted;
    }
    static double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

    /// Figure 5: sum over both ends of |xi - pi/2| for the angles between the chord and the boundary edges there.
    double endpoint_score(int c) const
    {
        double score = 0.0;
        for (int end = 0; end < 2; ++end) {
            const int v = geometry_.curve_vertex(c, end);
            const Vec2& p = geometry_.boundary_uv(v);
            const Vec2 chord = geometry_.boundary_uv(geometry_.curve_vertex(c, 1 - end)) - p;
            score += std::abs(unsigned_angle(chord, geometry_.boundary_uv(geometry_.boundary_next(v)) - p) - kPi / 2);
            score += std::abs(unsigned_angle(chord, geometry_.boundary_uv(geometry_.boundary_prev(v)) - p) - kPi / 2);
        }
        return score;
    }

    /// All moves of phase II from the current selection: swaps (Figure 6), reconnections (Figure 7), and
    /// optionally additions and removals.
    template <class F>
    void for_each_move(F&& visit)
    {
        const std::vector<int> current = selected();
        for (int c1 : current) {
            const std::vector<int> partners = options_.swap_neighbors_only ? config_.neighbours(c1) : current;
            const int a = geometry_.curve_port(c1, 0), b = geometry_.curve_port(c1, 1);
            for (int c2 : partners) {
                if (c2 <= c1 || !ends_close(c1, c2))
                    continue;
                const int c = geometry_.curve_port(c2, 0), d = geometry_.curve_port(c2, 1);
                for (const auto& [p, q, r, s] : {std::array{a, c, b, d}, std::array{a, d, b, c}}) {
                    const int x = curve_between(p, q), y = curve_between(r, s);
                    if (x >= 0 && y >= 0 && x != y)
                        visit(sorted_move(std::array{c1, c2}, std::array{x, y}));
                }
            }
            for (int keep : {a, b})
                for (int x : port_curves_[keep])
                    if (x != c1 && free(other_port(x, keep)))
                        visit(Move{{c1}, {x}});
            if (options_.add_remove_moves)
                visit(Move{{c1}, {}});
        }
        if (!options_.add_remove_moves)
            return;
        for (int p = 0; p < geometry_.port_count(); ++p)
            if (free(p))
                for (int x : port_curves_[p]) {
                    const int q = other_port(x, p);
                    if (q > p && free(q))
                        visit(Move{{}, {x}});
                }
    }

    void remove_small_angle_curves()
    {
        const std::vector<int>& current = selected();
        std::vector<char> bad(current.size(), 0);
        for (std::size_t i = 0; i < current.size(); ++i)
            for (std::size_t j = i + 1; j < current.size(); ++j) {
                if (!geometry_.box(current[i]).intersects(geometry_.box(current[j])))
                    continue;
                for (const Hit& hit : geometry_.hits(current[i], current[j]))
                    if (crossing_angle(geometry_, current[i], current[j], hit) < options_.small_angle)
                        bad[i] = bad[j] = 1;
            }
        std::vector<int> kept;
        for (std::size_t i = 0; i < current.size(); ++i)
            if (!bad[i])
                kept.push_back(current[i]);
        if (kept.size() != current.size())
            config_.reset(kept);
    }

    /// Adds the curve between two free ports that gives the least energy; false when none is valid.
    bool add_least_energy_curve()
    {
        std::vector<Move> moves;
        for (int p = 0; p < geometry_.port_count(); ++p) {
            if (!free(p))
                continue;
            for (int x : port_curves_[p]) {
                const int q = other_port(x, p);
                if (q > p && free(q))
                    moves.push_back({{}, {x}});
            }
        }
        const std::vector<double> d = deltas(moves);
        const auto best = std::min_element(d.begin(), d.end()); // the first of the least
        return best != d.end() && *best < kInf && apply(moves[best - d.begin()]);
    }

    SelectionOptions options_;
    CurveGeometry geometry_;
    Configuration config_;
    Clock::time_point start_;
    SelectionStats stats_;
    std::vector<int> loop_sizes_;
    std::vector<std::vector<int>> port_curves_;     ///< usable candidates at each port
    std::unordered_map<std::uint64_t, int> by_ports_; ///< port pair -> candidate of least bending energy
    KeyMap<std::uint32_t> cache_index_; ///< move key -> position in cache_
    std::vector<CachedMove> cache_;
    tbb::enumerable_thread_specific<EvaluationScratch> scratch_; ///< per worker of deltas()
    std::unordered_set<std::uint64_t> refuted_; ///< moves of this descent whose predicted decrease did not hold
};

CurveSelector::CurveSelector(const RegionDomain& domain, const CandidateSet& candidates, const SelectionOptions& options)
    : impl_(std::make_unique<Impl>(domain, candidates, options))
{
}
CurveSelector::~CurveSelector() = default;
double CurveSelector::energy() const { return impl_->energy(); }
std::vector<int> CurveSelector::selected() const { return impl_->selected(); }
bool CurveSelector::usable(int curve) const { return impl_->usable(curve); }
int CurveSelector::curve_at_port(int port) const { return impl_->curve_at_port(port); }
double CurveSelector::move_delta(std::span<const int> removed, std::span<const int> added) { return impl_->move_delta(removed, added); }
bool CurveSelector::apply_move(std::span<const int> removed, std::span<const int> added) { return impl_->apply_move(removed, added); }
void CurveSelector::run_phase1() { impl_->phase1(); }
void CurveSelector::run_phase2() { impl_->phase2(); }
void CurveSelector::run_phase3() { impl_->phase3(); }
void CurveSelector::run_anneal() { impl_->anneal(); }
SelectionResult CurveSelector::result() const { return impl_->result(); }

SelectionResult evaluate_selection(const RegionDomain& domain, const CandidateSet& candidates, const std::vector<int>& selected,
                                   const SelectionOptions& options)
{
    CurveGeometry geometry(domain, candidates, options.flatten_segments);
    Configuration config(geometry, options);
    config.reset(selected);
    SelectionResult r;
    r.selected = config.selected();
    r.mesh = config.mesh(&r.energy);
    for (int c : r.selected)
        if (!geometry.usable(c))
            r.energy = kInf;
    r.stats.candidates = geometry.curve_count();
    r.stats.energy_final = r.energy;
    return r;
}

SelectionResult select_curves(const RegionDomain& domain, const CandidateSet& candidates, const SelectionOptions& options)
{
    CurveSelector selector(domain, candidates, options);
    selector.run_phase1();
    selector.run_phase2();
    report_progress(options.progress, "selection", 2.0 / 3.0);
    if (options.phase3)
        selector.run_phase3();
    if (options.anneal_rounds > 0)
        selector.run_anneal();
    report_progress(options.progress, "selection", 1.0);
    return selector.result();
}

} // namespace remesh
