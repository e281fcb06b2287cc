#include "platform/units.h"

#include <cmath>
#include <cstdlib>

namespace stereovp {

std::optional<sc_core::sc_time> parse_duration(const std::string& text) {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || !(v > 0) || !std::isfinite(v)) return std::nullopt;
    const std::string unit(end);
    static const struct {
        const char* name;
        double ps;
    } units[] = {{"s", 1e12}, {"ms", 1e9}, {"us", 1e6}, {"ns", 1e3}, {"ps", 1}};
    for (const auto& u : units) {
        if (unit != u.name) continue;
        // Checked in double before converting: 1e7 s would not fit the integer.
        const double ps = std::round(v * u.ps);
        if (ps < 1 || ps > kMaxDurationSeconds * 1e12) return std::nullopt;
        return sc_core::sc_time::from_value(static_cast<uint64_t>(ps));
    }
    return std::nullopt;
}

}  // namespace stereovp
