#pragma once
#include <optional>
#include <string>

#include <systemc>

namespace stereovp {

/// The longest duration a flag takes: far beyond any run, and far from the
/// 2^64 ps (213 days) where SystemC's time wraps.
inline constexpr double kMaxDurationSeconds = 1e6;

/// Parses a command-line duration ("10ms", "2.5s", "500us", "1000ns", "1ps"),
/// rounded to whole picoseconds, from 1 ps to kMaxDurationSeconds; nullopt
/// for anything else. Config values are resolved by the validator; this is
/// only for CLI flags.
std::optional<sc_core::sc_time> parse_duration(const std::string& text);

}  // namespace stereovp
