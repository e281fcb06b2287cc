#include "platform/report.h"

#include "platform/output_file.h"
#include "platform/pipeline_report.h"

namespace stereovp {

RunFigures run_figures(Platform& platform) {
    RunFigures f{platform.component_reports(), platform.stream_reports(), platform.bus_report(), {}};
    f.pipeline = pipeline_report({platform.config(), f.components, f.streams, f.bus});
    return f;
}

nlohmann::json make_report(Platform& platform, const RunResult& r, const RunFigures& figures) {
    nlohmann::json j;
    j["config"] = platform.config().at("platform").at("name");
    j["end"] = RunResult::end_name(r.end);
    j["exit_status"] = r.exit_status;
    j["timing_only"] = platform.timing_only();
    if (!r.message.empty()) j["message"] = r.message;
    j["sim_time_s"] = r.sim_time_s;
    j["wall_time"] = {{"startup_s", r.wall.startup_s},
                      {"simulation_s", r.wall.simulation_s},
                      {"shutdown_s", r.wall.shutdown_s},
                      {"startup", {{"before_main_s", r.wall.before_main_s},
                                   {"config_s", r.wall.config_s},
                                   {"firmware_s", r.wall.firmware_s},
                                   {"elaboration_s", r.wall.elaboration_s},
                                   {"images_s", r.wall.images_s}}}};
    j["cpu_time_s"] = r.cpu_time_s;
    const auto& cpu_cfg = platform.config().at("cpu");
    j["cpu"] = {
        {"instructions", r.instructions},
        {"mips", r.wall.simulation_s > 0 ? static_cast<double>(r.instructions) / r.wall.simulation_s / 1e6 : 0.0},
        {"frequency_hz", cpu_cfg.at("frequency")},
        {"cpi", cpu_cfg.at("cpi")},
    };
    j["warnings"] = platform.warnings();
    if (r.end == RunResult::End::time_limit || r.end == RunResult::End::hang) j["blocked"] = platform.blocked();
    j["components"] = figures.components;
    j["bus"] = figures.bus;
    j["streams"] = figures.streams;
    j["pipeline"] = figures.pipeline;
    j["resources"] = resources_total(figures.components);
    return j;
}

namespace {
// Per-window, per-burst and per-frame series: most of a full report's bytes.
bool is_series(const std::string& key) {
    return key == "bandwidth" || key == "latency_histogram" || key == "frame_log_ps";
}
}  // namespace

void strip_series(nlohmann::json& report) {
    if (report.is_array()) {
        for (auto& v : report) strip_series(v);
        return;
    }
    if (!report.is_object()) return;
    for (auto it = report.begin(); it != report.end();) {
        if (is_series(it.key())) {
            it = report.erase(it);
        } else {
            strip_series(it.value());
            ++it;
        }
    }
}

nlohmann::json resources_total(const nlohmann::json& components) {
    nlohmann::json total = {{"bram18k", 0}, {"lut", 0}, {"ff", 0}, {"dsp", 0}, {"components", nlohmann::json::array()},
                            {"missing", nlohmann::json::object()}};
    for (const auto& [name, report] : components.items()) {
        const auto r = report.find("resources");
        if (r == report.end() || !r->is_object()) continue;
        total["components"].push_back(name);
        for (const char* kind : {"bram18k", "lut", "ff", "dsp"}) {
            if (r->contains(kind)) total[kind] = total[kind].get<int64_t>() + r->at(kind).get<int64_t>();
            else total["missing"][kind].push_back(name);
        }
    }
    return total;
}

void write_json(const nlohmann::json& report, const std::string& path) {
    write_output_file("--report", path, report.dump(2) + "\n");
}

}  // namespace stereovp
