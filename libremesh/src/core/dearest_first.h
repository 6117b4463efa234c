// Running independent per-region tasks of unequal cost on the workers of the current arena, dearest first (the stages of paper Sections 4-6 run one task per region).
#pragma once

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <numeric>
#include <vector>

namespace remesh::detail {

/// Calls task(i) once for every i in [0, cost.size()), in parallel: the tasks start in order of decreasing cost
/// (ties by index), each on the next free worker, so that the dearest start first and none waits behind another
/// on a busy worker while one is idle (longest processing time first). The caller handles exceptions per task.
template <class Task>
void run_dearest_first(const std::vector<double>& cost, const Task& task)
{
    const int n = static_cast<int>(cost.size());
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return cost[a] > cost[b]; });
    // One loop iteration per task, each running the dearest not yet started: the iterations spread over the
    // workers as any parallel loop's do (one iteration per worker, each draining the list, would leave all of it
    // to one thread whenever the other missed the single wake-up), and the tasks start in order of cost.
    std::atomic<int> next{0};
    tbb::parallel_for(
        tbb::blocked_range<int>(0, n, 1),
        [&](const tbb::blocked_range<int>& range) {
            for (int i = range.begin(); i != range.end(); ++i)
                task(order[next++]);
        },
        tbb::simple_partitioner());
}

} // namespace remesh::detail
