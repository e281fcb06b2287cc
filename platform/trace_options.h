#pragma once
#include <string>

#include "models/debug/insn_tracer.h"
#include "models/debug/symbolizer.h"

namespace stereovp {

/// --trace-insn-start / --trace-insn-stop: a PC (0x100040), a symbol of the
/// firmware (main) or a simulated time (1.5ms). Empty text leaves that end open.
/// Throws InputError naming the flag for anything else.
TraceWindow parse_trace_window(const std::string& start, const std::string& stop, const Symbolizer* symbols);

}  // namespace stereovp
