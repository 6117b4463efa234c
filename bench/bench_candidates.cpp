// Benchmark of candidate curve generation (paper Section 5) on synthetic domains of 40, 80 and 160 points, and on real regions.
#include "../tests/support/test_domains.h"
#include "remesh/candidates/candidates.h"

#include <chrono>
#include <cstdio>
#include <string>

namespace {

using Clock = std::chrono::steady_clock;

void run(const std::string& name, const remesh::RegionDomain& domain)
{
    int points = 0;
    for (const auto& loop : domain.loops)
        points += int(loop.points.size());
    const auto start = Clock::now();
    const remesh::CandidateSet set = remesh::compute_candidates(domain);
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    std::printf("%-22s points %4d ports %4zu candidates %6zu crossing %6d failed %6d  %9.1f ms\n", name.c_str(), points,
                set.ports.size(), set.curves.size(), set.discarded_crossing, set.discarded_failed, ms);
}

} // namespace

int main()
{
    for (int m : {40, 80, 160}) {
        run("disk " + std::to_string(m), remesh::test::make_disk_domain(m));
        run("square " + std::to_string(m), remesh::test::make_square_domain(m / 4));
        run("holed square " + std::to_string(m), remesh::test::make_holed_square_domain(m / 16));
        run("L shape " + std::to_string(m), remesh::test::make_l_domain(m / 8));
    }
    return 0;
}
