#include "platform/report.h"

#include <fstream>

#include "platform/config.h"
#include "platform/pipeline_report.h"

namespace stereovp {

nlohmann::json make_report(Platform& platform, const RunResult& r) {
    nlohmann::json j;
    j["config"] = platform.config().at("platform").at("name");
    j["end"] = RunResult::end_name(r.end);
    j["exit_status"] = r.exit_status;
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
    j["components"] = platform.component_reports();
    j["bus"] = platform.bus_report();
    j["streams"] = platform.stream_reports();
    j["pipeline"] = pipeline_report(platform.config(), j["components"]);
    return j;
}

void write_json(const nlohmann::json& report, const std::string& path) {
    std::ofstream out(path);
    if (!out) throw InputError(path + ": cannot open report file for writing");
    out << report.dump(2) << "\n";
}

}  // namespace stereovp
