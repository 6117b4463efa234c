// Running independent per-region tasks of unequal cost on the workers of the current arena, dearest first (the stages of paper Sections 4-6 run one task per region).
#pragma once

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <numeric>
#include <vector>

namespace remesh::detail {

/// Calls task(i) once for every i in [0, cost.size()), in parallel: the tasks are taken in order of decreasing cost
/// (ties by index), each by the next free worker, so that the dearest start first and none waits behind another
/// on a busy worker while one is idle (longest processing time first). The caller handles exceptions per task.
template <class Task>
void run_dearest_first(const std::vector<double>& cost, const Task& task)
{
    const int n = static_cast<int>(cost.size());
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return cost[a] > cost[b]; });
    std::atomic<int> next{0};
    const int workers = std::min(n, tbb::this_task_arena::max_concurrency());
    tbb::parallel_for(0, workers, 1, [&](int) {
        for (int k = next++; k < n; k = next++)
            task(order[k]);
    });
}

} // namespace remesh::detail
