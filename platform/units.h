#pragma once
#include <optional>
#include <string>

#include <systemc>

namespace stereovp {

/// Parses a command-line duration ("10ms", "2.5s", "500us", "1000ns", "1ps").
/// Config values are resolved by the validator; this is only for CLI flags.
std::optional<sc_core::sc_time> parse_duration(const std::string& text);

}  // namespace stereovp
