#include "platform/simulation.h"

#include <chrono>
#include <cinttypes>
#include <cstdio>

#include "platform/process_clock.h"

namespace stereovp {

const char* RunResult::end_name(End e) {
    switch (e) {
    case End::exit: return "exit";
    case End::time_limit: return "time_limit";
    case End::fault: return "fault";
    case End::hang: return "hang";
    case End::bad_input: return "bad_input";
    }
    return "?";
}

RunResult simulate(Platform& platform, const sc_core::sc_time& max_time) {
    ArmCpu& cpu = platform.cpu();
    cpu.set_time_limit(max_time);
    // SystemC reports a warning when sc_stop is called after the end; the
    // CPU stops the kernel itself, so quiet the reports we expect.
    sc_core::sc_report_handler::set_actions(sc_core::SC_ID_SIMULATION_STOP_CALLED_TWICE_, sc_core::SC_DO_NOTHING);
    RunResult r;
    r.wall.startup_s = process_elapsed_s();
    const auto t0 = std::chrono::steady_clock::now();
    sc_core::sc_start(max_time);
    r.simulation_end = std::chrono::steady_clock::now();
    r.wall.simulation_s = std::chrono::duration<double>(r.simulation_end - t0).count();
    // The kernel's time: the core may have run ahead of a --max-time stop.
    r.sim_time_s = sc_core::sc_time_stamp().to_seconds();
    r.instructions = cpu.instructions();
    const CpuStop& stop = cpu.stop();
    switch (stop.kind) {
    case CpuStop::Kind::exit:
        r.end = RunResult::End::exit;
        r.exit_status = stop.exit_code;
        break;
    case CpuStop::Kind::fault:
        r.end = RunResult::End::fault;
        r.exit_status = kExitFirmwareFault;
        r.message = stop.message;
        break;
    case CpuStop::Kind::bad_image:
        r.end = RunResult::End::bad_input;
        r.exit_status = kExitBadInput;
        r.message = stop.message;
        break;
    case CpuStop::Kind::hang:
        r.end = RunResult::End::hang;
        r.exit_status = kExitFirmwareFault;
        r.message = stop.message;
        break;
    case CpuStop::Kind::none: {
        char buf[200];
        r.end = RunResult::End::time_limit;
        r.exit_status = kExitTimeLimit;
        std::snprintf(buf, sizeof buf, "--max-time %s reached; firmware still running at PC 0x%" PRIx64,
                      max_time.to_string().c_str(), cpu.pc());
        r.message = buf;
        break;
    }
    }
    return r;
}

}  // namespace stereovp
