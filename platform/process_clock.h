// Wall time since the process started, for report.json's `wall_time`: the
// start-up phase includes the dynamic loader and static constructors, which
// run before main.
#pragma once

namespace stereovp {

/// Seconds from the process's start to now. The kernel's start time
/// (/proc/self/stat, in 10 ms clock ticks) bounds it; within that bound the
/// scheduler's run and wait time since the fork (/proc/self/schedstat, ns)
/// gives it, which equals wall time while the process has not slept. Without
/// /proc: seconds since the first call.
double process_elapsed_s();

}  // namespace stereovp
