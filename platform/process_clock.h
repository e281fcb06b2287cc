// Wall time since the process started, for report.json's `wall_time`: the
// start-up phase includes the dynamic loader and static constructors, which
// run before main.
#pragma once

namespace stereovp {

/// Call first thing in main(): anchors process_elapsed_s() to a steady clock
/// from here on and records the time before main.
void mark_main_entry();

/// Seconds from the process's start to main() (0 unless mark_main_entry ran).
double before_main_s();

/// Seconds from the process's start to now: before_main_s() plus the steady
/// clock since main. Before main is taken from the kernel: its start time
/// (/proc/self/stat, 10 ms clock ticks) bounds it, and within that bound the
/// scheduler's run and wait time since the fork (/proc/self/schedstat, ns)
/// gives it, which equals wall time while the process has not slept (loading
/// and constructors do not).
double process_elapsed_s();

/// CPU time this process has used, in seconds: unlike wall time, not stretched
/// by other jobs on a loaded machine.
double process_cpu_s();

}  // namespace stereovp
