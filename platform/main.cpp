// stereovp: the command-line front end. It knows no addresses: the config
// describes the SoC, the registry builds it.
#include <CLI/CLI.hpp>
#include <systemc>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "platform/config.h"
#include "platform/image_io.h"
#include "platform/event_summary.h"
#include "platform/pipeline_report.h"
#include "models/common/model_registry.h"
#include "platform/opencv_module.h"
#include "platform/output_file.h"
#include "platform/platform.h"
#include "platform/batch.h"
#include "platform/process_clock.h"
#include "platform/python_tool.h"
#include "platform/record_events.h"
#include "platform/report.h"
#include "platform/results.h"
#include "platform/simulation.h"
#include "platform/units.h"
#include "stereovp/catalog_hash.h"

namespace {

// Seconds since the previous call (the first: since `start`).
class Lap {
public:
    double operator()() {
        const auto now = std::chrono::steady_clock::now();
        const double s = std::chrono::duration<double>(now - last_).count();
        last_ = now;
        return s;
    }

private:
    std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

std::string version_text() {
    return std::string("stereovp ") + STEREOVP_VERSION + "\nblock catalog " + stereovp::kCatalogHash +
           "\nbuild " + STEREOVP_BUILD_TYPE;
}

struct RunArgs {
    std::string config;
    std::string firmware;
    std::vector<std::string> sets;
    std::string max_time = "10s";
    std::string quantum;
    std::string uart_out;
    std::string report;
    std::string report_level = "full";
    std::string trace;
    std::string trace_mmio;
    std::string trace_insn;
    std::string trace_insn_start;
    std::string trace_insn_stop;
    int gdb_port = -1;
    bool gdb_wait = false;
    std::vector<std::string> loads;
    std::vector<std::string> dumps;
    bool timing_only = false;
    std::vector<std::string> firmware_args;  ///< after `--`
};

// The streaming blocks take their size from registers (the firmware's
// arguments), so an image of another size is legal; say which size to run.
void warn_size_mismatch(const nlohmann::json& config, const std::string& file, std::pair<int, int> size) {
    if (size.first == 0) return;  // a .bin file: data, not an image
    for (const auto& c : config.at("components")) {
        if (c.value("kind", "") != "hls") continue;
        const int w = c.at("max_width"), h = c.at("max_height");
        if (size.first != w || size.second != h)
            std::fprintf(stderr,
                         "stereovp: note: --load %s is %dx%d, not the HLS blocks' largest frame %dx%d: run the "
                         "firmware at %dx%d, or add :%dx%d to resize\n",
                         file.c_str(), size.first, size.second, w, h, size.first, size.second, w, h);
        return;
    }
}

// Firmware built by this project records the config its soc.h came from.
void warn_config_mismatch(const nlohmann::json& config, const stereovp::ElfImage& elf, const RunArgs& a) {
    const std::string running = config.value("_config_sha256", std::string());
    if (elf.config_sha256.empty() || running.empty() || elf.config_sha256 == running) return;
    std::fprintf(stderr,
                 "stereovp: warning: %s was built for SoC config %.12s but %s%s resolves to %.12s; "
                 "addresses and parameters in its soc.h may not match this SoC\n",
                 a.firmware.c_str(), elf.config_sha256.c_str(), a.config.c_str(),
                 a.sets.empty() && a.quantum.empty() ? "" : " with the --set overrides", running.c_str());
}

int run_command(const RunArgs& a) {
    using namespace stereovp;
    Lap lap;
    RunResult::WallTime phases;
    phases.before_main_s = before_main_s();
    auto max_time = parse_duration(a.max_time);
    if (!max_time)
        throw InputError("--max-time " + a.max_time + ": expected a duration from 1ps to 1000000s, such as 10ms, 2s, 500us");
    // Output files are checked before anything runs; a typo costs no simulation.
    for (const auto& [flag, path] : {std::pair{"--report", a.report}, {"--trace", a.trace}, {"--uart-out", a.uart_out},
                                     {"--trace-mmio", a.trace_mmio}, {"--trace-insn", a.trace_insn}})
        if (!path.empty()) check_output_path(flag, path);
    std::vector<std::string> sets = a.sets;
    if (!a.quantum.empty()) sets.push_back("cpu.quantum=" + a.quantum);
    lap();
    const nlohmann::json config = load_config(a.config, sets);
    phases.config_s = lap();
    ElfImage elf;
    try {
        elf = ElfImage::load(a.firmware);
    } catch (const ElfError& e) {
        throw InputError(e.what());
    }
    phases.firmware_s = lap();
    warn_config_mismatch(config, elf, a);
    PlatformOptions options;
    options.uart_out = a.uart_out;
    options.trace = a.trace;
    options.timing_only = a.timing_only;
    options.firmware_argv = {a.firmware};
    options.firmware_argv.insert(options.firmware_argv.end(), a.firmware_args.begin(), a.firmware_args.end());
    options.trace_mmio = a.trace_mmio;
    options.trace_insn = a.trace_insn;
    options.trace_insn_start = a.trace_insn_start;
    options.trace_insn_stop = a.trace_insn_stop;
    if (a.gdb_port >= 0) options.gdb_port = static_cast<unsigned>(a.gdb_port);
    options.gdb_wait = a.gdb_wait;
    if (a.gdb_wait && a.gdb_port < 0) throw InputError("--gdb-wait needs --gdb PORT");
    if (a.trace_insn.empty() && !(a.trace_insn_start.empty() && a.trace_insn_stop.empty()))
        throw InputError("--trace-insn-start/--trace-insn-stop need --trace-insn FILE");
    // Image options are checked before elaboration so a typo costs no simulation.
    std::vector<LoadSpec> loads;
    std::vector<DumpSpec> dumps;
    for (const auto& l : a.loads) loads.push_back(parse_load(l));
    for (const auto& d : a.dumps) dumps.push_back(parse_dump(d));
    if (a.timing_only && !dumps.empty())
        throw InputError("--dump " + a.dumps.front() + ": --timing-only computes no pixels, so there is no image to dump");
    for (const auto& l : loads) resolve_target(config, l.target, "--load " + l.file + "@" + l.target);
    for (const auto& d : dumps) check_dump(config, d);
    Platform platform(config, ModelRegistry::global(), std::move(elf), options);
    phases.elaboration_s = lap();
    for (const auto& l : loads) warn_size_mismatch(config, l.file, load_image(platform, l));
    phases.images_s = lap();
    RunResult result = simulate(platform, *max_time);
    phases.startup_s = result.wall.startup_s;
    phases.simulation_s = result.wall.simulation_s;
    result.wall = phases;
    std::fflush(stdout);
    if (!result.message.empty()) std::fprintf(stderr, "stereovp: %s\n%s", result.message.c_str(), result.registers.c_str());
    if (result.end == RunResult::End::time_limit || result.end == RunResult::End::hang) {
        const std::vector<std::string> blocked = platform.blocked();
        if (!blocked.empty()) std::fprintf(stderr, "stereovp: blocked when the run stopped:\n");
        for (const auto& line : blocked) std::fprintf(stderr, "  %s\n", line.c_str());
    }
    const RunFigures figures = run_figures(platform);
    const std::string summary = platform.bus_summary() + pipeline_summary(figures.pipeline) +
                                event_summary(figures.components) +
                                (figures.pipeline.contains("measured") ? bus_headline(figures.bus) : "");
    if (!summary.empty()) std::fprintf(stderr, "%s", summary.c_str());  // stderr: stdout is the UART's
    if (a.timing_only) std::fprintf(stderr, "stereovp: note: --timing-only: the blocks computed no pixels, their outputs are zeros\n");
    const std::vector<std::string> failed =
        write_results(platform, result, figures, {a.report, a.trace, dumps, a.report_level == "summary"});
    if (failed.empty()) return result.exit_status;
    for (const auto& f : failed) std::fprintf(stderr, "stereovp: %s\n", f.c_str());
    std::fprintf(stderr, "stereovp: the run ended with %s (status %d), but %zu output(s) were not written\n",
                 RunResult::end_name(result.end), result.exit_status, failed.size());
    return kExitBadInput;
}

}  // namespace

int sc_main(int argc, char** argv) {
    sc_core::sc_report_handler::set_actions(sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
    CLI::App app{"stereovp: SystemC virtual platform of an FPGA stereo-vision SoC"};
    app.require_subcommand(1);
    app.set_version_flag("--version", version_text(), "print the version, the block catalog hash and the build type");
    RunArgs run;
    CLI::App* cmd = app.add_subcommand("run", "run firmware on the SoC a config describes");
    cmd->add_option("config", run.config, "SoC config: YAML, or a resolved config (JSON) from python3 -m gen.config")
        ->required();
    cmd->add_option("--firmware", run.firmware, "AArch64 ELF to run")->required();
    cmd->add_option("--set", run.sets, "override a config value, KEY.PATH=VALUE (repeatable)");
    cmd->add_option("--max-time", run.max_time, "stop after this much simulated time (default 10s)");
    cmd->add_option("--quantum", run.quantum, "CPU quantum, same as --set cpu.quantum=T");
    cmd->add_option("--uart-out", run.uart_out, "write UART output to FILE instead of stdout");
    cmd->add_option("--report", run.report, "write the run's report as JSON to FILE");
    cmd->add_option("--report-level", run.report_level,
                    "full (default) or summary: without the per-window, per-burst and per-frame series")
        ->check(CLI::IsMember({"full", "summary"}));
    cmd->add_option("--trace", run.trace,
                    "write a Perfetto / Chrome trace-event timeline (CPU, interrupts, DMAs, blocks, streams, ports, "
                    "memories) to FILE while running");
    cmd->add_option("--trace-mmio", run.trace_mmio,
                    "write every register access (time, master, R/W, address, size, value, register) to FILE");
    cmd->add_option("--trace-insn", run.trace_insn, "write every executed instruction, disassembled, to FILE");
    cmd->add_option("--trace-insn-start", run.trace_insn_start,
                    "start the instruction trace at a PC, a firmware symbol or a simulated time");
    cmd->add_option("--trace-insn-stop", run.trace_insn_stop,
                    "stop the instruction trace after a PC, a firmware symbol or a simulated time");
    cmd->add_option("--gdb", run.gdb_port, "serve the GDB remote protocol on 127.0.0.1:PORT (0: a free port, printed)")
        ->check(CLI::Range(0, 65535));
    cmd->add_flag("--gdb-wait", run.gdb_wait, "with --gdb: wait for GDB and stop before the first instruction");
    cmd->add_option("--load", run.loads,
                    "before the run, store an image as 8-bit grey in a config buffer: FILE@BUFFER[:WxH]; a .bin file as it is (repeatable)");
    cmd->add_option("--dump", run.dumps,
                    "after the run, write a config buffer as an image: BUFFER:WxH:FORMAT@FILE, "
                    "FORMAT png8|pgm8|raw8|jet|jetN (8-bit), raw16|pgm16 (16-bit) (repeatable)");
    cmd->add_flag("--timing-only", run.timing_only,
                 "model time, handshakes and traffic without computing pixels (block outputs are zeros): "
                 "the same timing in a fraction of the wall time, for sweeps");
    cmd->footer("Arguments after -- go to the firmware's main(argc, argv) (semihosting SYS_GET_CMDLINE).");
    CLI::App* eval = app.add_subcommand("eval", "accuracy of a disparity map (bad-1, bad-2, density) or of disparity events (PCM)")->allow_extras();
    eval->footer("  --disparity D --gt G [--scale S] [--gt-scale S] [--invalid V]...\n"
                 "  --events OUT (--gt-events RECORDING | --gt MAP [--gt-scale S])");
    stereovp::RecordEventsArgs rec;
    CLI::App* record = app.add_subcommand("record-events", "write the recording a config's dvs_stereo source sends, with ground truth");
    record->add_option("config", rec.config, "SoC config: YAML, or a resolved config (JSON)")->required();
    record->add_option("--set", rec.sets, "override a config value, KEY.PATH=VALUE (repeatable)");
    record->add_option("-c,--component", rec.component, "the dvs_stereo component (default: the config's only one)");
    record->add_option("-o,--output", rec.output, "event file to write (.svpevt, docs/EVENTS.md)")->required();
    CLI::App* calib = app.add_subcommand("calibrate", "stereo calibration from chessboard pairs")->allow_extras();
    calib->footer("  --list XML | --pair LEFT RIGHT ... [--board WxH] [--square S] [--alpha A] [--out FILE.yml] [--params FILE.bin]\n"
                  "  --identity WxH --params FILE.bin\n  --check-rows LEFT RIGHT [--board WxH]");
    // Written in Python (gen/sweep, gen/events): every argument, --help too, goes to it.
    struct PythonTool {
        const char* name;
        const char* about;
        const char* module;
    };
    static const PythonTool kPythonTools[] = {
        {"sweep", "run a design-space sweep: SPEC -o DIR [-j N] [--dask S]", "gen.sweep"},
        {"plot", "Pareto fronts and sensitivity of a sweep: DIR", "gen.sweep"},
        {"import-events", "convert an aedat4 stereo recording to an event file: REC.aedat4 -o OUT.svpevt",
         "gen.events"}};
    std::vector<std::pair<CLI::App*, const char*>> tools;
    for (const auto& t : kPythonTools) {
        CLI::App* tool = app.add_subcommand(t.name, t.about);
        tool->prefix_command();
        tool->set_help_flag();
        tools.emplace_back(tool, t.module);
    }
    // Everything after the first `--` is the firmware's, untouched by CLI11.
    int own = argc;
    for (int i = 1; i < argc; ++i)
        if (std::string(argv[i]) == "--") {
            own = i;
            break;
        }
    run.firmware_args.assign(argv + std::min(own + 1, argc), argv + argc);
    try {
        app.parse(own, argv);
        if (own != argc && !cmd->parsed()) throw CLI::ValidationError("--", "only `stereovp run` takes firmware arguments after --");
    } catch (const CLI::ParseError& e) {
        const int rc = app.exit(e);
        return rc == 0 ? 0 : stereovp::kExitBadInput;
    }
    try {
        if (eval->parsed()) return stereovp::opencv_module().eval(eval->remaining());
        if (calib->parsed()) return stereovp::opencv_module().calibrate(calib->remaining());
        if (record->parsed()) return stereovp::record_events(rec);
        for (const auto& [tool, module] : tools) {
            if (!tool->parsed()) continue;
            std::vector<std::string> args = {tool->get_name()};
            const auto rest = tool->remaining();
            args.insert(args.end(), rest.begin(), rest.end());
            stereovp::exec_python_tool(module, args);
        }
        return run_command(run);
    } catch (const stereovp::InputError& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return stereovp::kExitBadInput;
    } catch (const stereovp::SetupError& e) {
        std::fprintf(stderr, "stereovp: %s\n", e.what());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "stereovp: internal error: %s\n", e.what());
        return 1;
    }
}

// Our own main instead of libsystemc's: SystemC prints its banner in
// sc_elab_and_sim before sc_main unless this variable is set.
// `stereovp batch` forks its runs from here, before SystemC is entered.
int main(int argc, char** argv) {
    stereovp::mark_main_entry();
    setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 1);
    if (argc >= 2 && std::string(argv[1]) == "batch") return stereovp::batch_server(argc, argv, sc_core::sc_elab_and_sim);
    return sc_core::sc_elab_and_sim(argc, argv);
}
