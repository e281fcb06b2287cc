#include "platform/results.h"

#include <chrono>
#include <cstdio>
#include <exception>
#include <functional>

#include "platform/config.h"
#include "platform/report.h"

namespace stereovp {

std::vector<std::string> write_results(Platform& platform, RunResult result, const RunFigures& figures,
                                       const ResultFiles& files) {
    std::vector<std::string> failed;
    auto attempt = [&](const std::function<void()>& write) {
        try {
            write();
        } catch (const std::exception& e) {
            failed.emplace_back(e.what());
        }
    };
    for (const auto& d : files.dumps) attempt([&] { dump_image(platform, d); });
    if (!files.trace.empty()) attempt([&] {
        try {
            platform.finish_trace();
        } catch (const std::runtime_error& e) {
            throw InputError(std::string("--trace ") + e.what());
        }
    });
    for (auto& error : platform.finish_debug_traces()) failed.push_back(std::move(error));
    if (!platform.uart_console().flush()) failed.emplace_back("UART output: write error (--uart-out or stdout)");
    if (std::fflush(stdout) != 0 || std::ferror(stdout)) failed.emplace_back("stdout: write error");
    // Last, so its shutdown figure covers everything the run does after the simulation.
    result.wall.shutdown_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - result.simulation_end).count();
    if (!files.report.empty()) {
        nlohmann::json report = make_report(platform, result, figures);
        if (!failed.empty()) report["output_errors"] = failed;
        if (files.summary_report) strip_series(report);
        attempt([&] { write_json(report, files.report); });
    }
    return failed;
}

}  // namespace stereovp
