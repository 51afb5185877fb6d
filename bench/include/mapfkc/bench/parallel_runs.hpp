// Independent tasks on a few threads, for `mapfkc bench -j N`. The bench's
// runs are pure functions of their inputs (the generator, the planner and
// the validator keep no shared mutable state), so each task writes only its
// own result slot and the results come back in index order, whatever the
// order in which the threads finish them.
#pragma once

#include <cstddef>
#include <functional>

namespace mapfkc::bench {

/// Calls task(i) for every i in [0, count) on up to `jobs` threads, which
/// claim indices in increasing order; done(i) runs under one lock after each
/// task, in completion order. The first exception a task throws stops
/// further claims and is rethrown here once every thread has joined.
void run_parallel(std::size_t count, int jobs, const std::function<void(std::size_t)>& task,
                  const std::function<void(std::size_t)>& done);

/// The cores this process may run on: its CPU affinity mask, as `nproc`
/// counts them (a Slurm or taskset allocation, not the whole machine).
int available_cores();

}  // namespace mapfkc::bench
