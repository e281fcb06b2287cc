// stereovp: the command-line front end. It knows no addresses: the config
// describes the SoC, the registry builds it.
#include <CLI/CLI.hpp>
#include <systemc>

#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "platform/config.h"
#include "platform/model_registry.h"
#include "platform/platform.h"
#include "platform/report.h"
#include "platform/simulation.h"
#include "platform/units.h"

namespace {

struct RunArgs {
    std::string config;
    std::string firmware;
    std::vector<std::string> sets;
    std::string max_time = "10s";
    std::string quantum;
    std::string uart_out;
    std::string report;
    std::string trace;
};

int run_command(const RunArgs& a) {
    using namespace stereovp;
    auto max_time = parse_duration(a.max_time);
    if (!max_time) throw InputError("--max-time " + a.max_time + ": expected a duration such as 10ms, 2s, 500us");
    std::vector<std::string> sets = a.sets;
    if (!a.quantum.empty()) sets.push_back("cpu.quantum=" + a.quantum);
    const nlohmann::json config = load_config(a.config, sets);
    ElfImage elf;
    try {
        elf = ElfImage::load(a.firmware);
    } catch (const ElfError& e) {
        throw InputError(e.what());
    }
    ModelRegistry registry;
    register_builtin_models(registry);
    PlatformOptions options;
    options.uart_out = a.uart_out;
    options.trace = !a.trace.empty();
    Platform platform(config, registry, std::move(elf), options);
    const RunResult result = simulate(platform, *max_time);
    std::fflush(stdout);
    if (!result.message.empty()) std::fprintf(stderr, "stereovp: %s\n", result.message.c_str());
    if (!a.report.empty()) write_json(make_report(platform, result), a.report);
    if (!a.trace.empty()) platform.write_trace(a.trace);
    const std::string summary = platform.bus_summary();
    if (!summary.empty()) std::fprintf(stderr, "%s", summary.c_str());  // stderr: stdout is the UART's
    return result.exit_status;
}

}  // namespace

int sc_main(int argc, char** argv) {
    sc_core::sc_report_handler::set_actions(sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
    CLI::App app{"stereovp: SystemC virtual platform of an FPGA stereo-vision SoC"};
    app.require_subcommand(1);
    RunArgs run;
    CLI::App* cmd = app.add_subcommand("run", "run firmware on the SoC a config describes");
    cmd->add_option("config", run.config, "SoC config (YAML)")->required();
    cmd->add_option("--firmware", run.firmware, "AArch64 ELF to run")->required();
    cmd->add_option("--set", run.sets, "override a config value, KEY.PATH=VALUE (repeatable)");
    cmd->add_option("--max-time", run.max_time, "stop after this much simulated time (default 10s)");
    cmd->add_option("--quantum", run.quantum, "CPU quantum, same as --set cpu.quantum=T");
    cmd->add_option("--uart-out", run.uart_out, "write UART output to FILE instead of stdout");
    cmd->add_option("--report", run.report, "write the run's report as JSON to FILE");
    cmd->add_option("--trace", run.trace, "write a Perfetto / Chrome trace-event timeline of bus and DMA activity to FILE");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int rc = app.exit(e);
        return rc == 0 ? 0 : stereovp::kExitBadInput;
    }
    try {
        return run_command(run);
    } catch (const stereovp::InputError& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return stereovp::kExitBadInput;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "stereovp: internal error: %s\n", e.what());
        return 1;
    }
}
