// Benchmark of the curve selection (paper Section 6.1): time per phase, moves, energies on synthetic and real regions.
#include "remesh/boundary/constraints.h"
#include "remesh/boundary/graph.h"
#include "remesh/candidates/candidates.h"
#include "remesh/io/io.h"
#include "remesh/param/domain.h"
#include "remesh/segment/vsa.h"
#include "remesh/selection/selection.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

namespace {

using namespace remesh;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

RegionDomain polygon_domain(const std::vector<Vec2>& corners, int per_side)
{
    RegionDomain d;
    d.region = 0;
    DomainLoop loop;
    const int n = static_cast<int>(corners.size());
    for (int i = 0; i < n; ++i)
        for (int j = 0; j <= per_side; ++j) {
            BoundaryPoint p;
            p.uv = corners[i] + (corners[(i + 1) % n] - corners[i]) * (double(j) / (per_side + 1));
            loop.points.push_back(p);
        }
    d.loops.push_back(loop);
    assign_tangents(d);
    return d;
}

RegionDomain disk_domain(int points)
{
    RegionDomain d;
    d.region = 0;
    DomainLoop loop;
    for (int i = 0; i < points; ++i) {
        BoundaryPoint p;
        const double a = 2 * std::numbers::pi * i / points;
        p.uv = Vec2(std::cos(a), std::sin(a));
        loop.points.push_back(p);
    }
    d.loops.push_back(loop);
    assign_tangents(d);
    return d;
}

int count_quads(const RegionMesh2D& mesh, const SelectionOptions& options)
{
    int quads = 0;
    for (const auto& f : mesh.faces) {
        std::vector<Vec2> poly;
        for (int v : f)
            poly.push_back(mesh.points[v].uv);
        quads += element_energy(std::span<const Vec2>(poly), options.energy).effective_valence == 4;
    }
    return quads;
}

struct Totals {
    double seconds = 0, cpu = 0, max_mismatch = 0;
    long long evaluated = 0, cached = 0;
    int accepted = 0;
};

void print_row(const char* name, const RegionDomain& domain, const CandidateSet& candidates, const SelectionOptions& options,
               Totals& totals)
{
    const auto t0 = Clock::now();
    const std::clock_t c0 = std::clock();
    CurveSelector selector(domain, candidates, options);
    selector.run_phase1();
    selector.run_phase2();
    if (options.phase3)
        selector.run_phase3();
    const SelectionResult r = selector.result();
    const double s = seconds_since(t0);
    const double cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
    totals.seconds += s;
    totals.cpu += cpu;
    // The incrementally kept energy against the energy from scratch.
    const double scratch = evaluate_selection(domain, candidates, r.selected, options).energy;
    totals.max_mismatch = std::max(totals.max_mismatch, std::abs(selector.energy() - scratch) / std::max(1.0, std::abs(scratch)));
    totals.evaluated += r.stats.moves_evaluated;
    totals.cached += r.stats.moves_cached;
    totals.accepted += r.stats.moves_accepted;
    int points = 0;
    for (const auto& l : domain.loops)
        points += static_cast<int>(l.points.size());
    std::printf("%-14s pts %4d cand %6d (usable %6d)  %8.4f s (cpu %8.4f)  [I %.4f II %.4f III %.4f]  moves eval %7lld cached %7lld acc %4d"
                "  E %.4g -> %.4g -> %.4g  faces %4zu quads %4d%s\n",
                name, points, r.stats.candidates, r.stats.usable_candidates, s, cpu, r.stats.phase1_s, r.stats.phase2_s, r.stats.phase3_s,
                r.stats.moves_evaluated, r.stats.moves_cached, r.stats.moves_accepted, r.stats.energy_phase1, r.stats.energy_phase2,
                r.stats.energy_final, r.mesh.faces.size(), count_quads(r.mesh, options), r.stats.budget_exhausted ? "  BUDGET" : "");
}

void synthetic(const SelectionOptions& options)
{
    Totals totals;
    for (int n : {5, 10, 15, 20}) {
        const RegionDomain d = polygon_domain({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, n);
        const CandidateSet c = compute_candidates(d);
        const std::string name = "square " + std::to_string(n);
        print_row(name.c_str(), d, c, options, totals);
    }
    for (int n : {20, 40, 60, 80}) {
        const RegionDomain d = disk_domain(n);
        const CandidateSet c = compute_candidates(d);
        const std::string name = "disk " + std::to_string(n);
        print_row(name.c_str(), d, c, options, totals);
    }
    std::printf("synthetic total selection %.3f s (cpu %.3f s), moves evaluated %lld, cached %lld, accepted %d, "
                "max |incremental - scratch| / max(1, E) = %.2e\n\n",
                totals.seconds, totals.cpu, totals.evaluated, totals.cached, totals.accepted, totals.max_mismatch);
}

void real(const std::string& file, int regions, double delta, const SelectionOptions& options)
{
    const TriMesh mesh = build_trimesh(io::read_mesh(std::string(REMESH_DATA_DIR) + "/" + file));
    VsaOptions vsa;
    vsa.regions = regions;
    const Segmentation seg = segment_vsa(mesh, vsa);
    const SegmentationGraph graph = build_segmentation_graph(mesh, seg.face_region, seg.num_regions);
    ConstraintOptions copt;
    copt.delta = delta;
    const Constraints constraints = compute_constraints(mesh, graph, copt);
    const ParamResult param = parametrize_regions(mesh, seg.face_region, graph, constraints);
    Totals totals;
    for (std::size_t r = 0; r < param.domains.size(); ++r) {
        const CandidateSet c = compute_candidates(param.domains[r]);
        const std::string name = file.substr(0, file.find('.')) + " r" + std::to_string(r);
        print_row(name.c_str(), param.domains[r], c, options, totals);
    }
    std::printf("%s: %zu regions, total selection %.3f s (cpu %.3f s, single thread), moves evaluated %lld, cached %lld, "
                "accepted %d, max |incremental - scratch| / max(1, E) = %.2e\n\n",
                file.c_str(), param.domains.size(), totals.seconds, totals.cpu, totals.evaluated, totals.cached, totals.accepted,
                totals.max_mismatch);
}

} // namespace

int main(int argc, char** argv)
{
    // Arguments: "synthetic", "fandisk", "rockerarm" (default: all); "full3" runs phase III until saturation
    // (the paper's rule) instead of stopping after phase3_patience additions without gain; "no3" skips it.
    SelectionOptions options;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "full3") == 0)
            options.phase3_patience = 0;
        if (std::strcmp(argv[i], "no3") == 0)
            options.phase3 = false;
    }
    auto wanted = [&](const char* what) {
        bool any = false;
        for (int i = 1; i < argc; ++i) {
            if (std::strcmp(argv[i], what) == 0)
                return true;
            any = any || (std::strcmp(argv[i], "full3") != 0 && std::strcmp(argv[i], "no3") != 0);
        }
        return !any;
    };
    if (wanted("synthetic"))
        synthetic(options);
    if (wanted("fandisk"))
        real("fandisk.ply", 30, 0.05, options);
    if (wanted("rockerarm"))
        real("rockerarm_40k.ply", 41, 0.03, options);
    return 0;
}
