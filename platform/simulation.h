#pragma once
#include <systemc>

#include "platform/platform.h"
#include "platform/run_result.h"

namespace stereovp {

/// Runs the elaborated platform until the firmware exits, faults, hangs in
/// WFI with nothing left to wake it, or `max_time` of simulated time passes.
RunResult simulate(Platform& platform, const sc_core::sc_time& max_time);

}  // namespace stereovp
