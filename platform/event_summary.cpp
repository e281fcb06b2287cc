#include "platform/event_summary.h"

#include <cstdio>

namespace stereovp {

std::string event_summary(const nlohmann::json& components) {
    std::string out;
    for (const auto& [name, r] : components.items()) {
        if (!r.is_object() || r.value("kind", "") != "events" || r.at("runs").get<uint64_t>() == 0) continue;
        const auto& m = r.at("state_memory");
        const bool bram = m.at("placement") == "bram";
        char where[96];
        if (bram) std::snprintf(where, sizeof where, "%u BRAM36", m.at("bram36").get<unsigned>());
        else std::snprintf(where, sizeof where, "%.1f MB of DDR", m.at("ddr_bytes").get<double>() / 1e6);
        char buf[512];
        std::snprintf(buf, sizeof buf,
                      "%s: %llu events (%llu dropped) -> %llu disparity events; %.2f M events/s measured; "
                      "bound %.2f M events/s (%.2f cycles/event at %.0f MHz, %u lanes); state %.1f Mbit in %s\n",
                      name.c_str(), static_cast<unsigned long long>(r.at("events").get<uint64_t>()),
                      static_cast<unsigned long long>(r.at("dropped").get<uint64_t>()),
                      static_cast<unsigned long long>(r.at("outputs").get<uint64_t>()),
                      r.at("events_per_s_measured").get<double>() / 1e6, r.at("events_per_s_bound").get<double>() / 1e6,
                      r.at("cycles_per_event").get<double>(), r.at("clock_hz").get<double>() / 1e6,
                      r.at("lanes").get<unsigned>(), m.at("bits").get<double>() / 1e6, where);
        out += buf;
    }
    return out;
}

}  // namespace stereovp
