#pragma once
#include <chrono>
#include <string>

namespace stereovp {

/// Exit statuses of `stereovp run` besides the firmware's own exit code.
enum ExitStatus : int {
    kExitBadInput = 2,         ///< bad config, override, firmware file, image or flag
    kExitTimeLimit = 124,      ///< --max-time reached before the firmware exited
    kExitFirmwareFault = 125,  ///< unmapped access, bus error, unhandled exception, hang
    kExitKilled = 137,         ///< the debugger killed the run (GDB `kill`)
};

/// @brief How a simulation ended, for the report and the exit status.
struct RunResult {
    enum class End { exit, time_limit, fault, hang, bad_input, killed };
    End end = End::exit;
    int exit_status = 0;
    std::string message;
    std::string registers;  ///< register dump of a fault, printed after the message
    double sim_time_s = 0;
    double cpu_time_s = 0;  ///< process CPU time of the simulation (not slowed by other jobs)
    /// Wall time of the run's phases (report.json `wall_time`).
    struct WallTime {
        double startup_s = 0;     ///< process start to sc_start: loading, config, elaboration, images
        double simulation_s = 0;  ///< sc_start until it returned
        double shutdown_s = 0;    ///< after that until the report is written: dumps, trace, summary
        /// Start-up by phase: dynamic loading and static constructors before main; the
        /// config (validator or cache); the firmware ELF; elaboration (SystemC modules,
        /// Unicorn's uc_open, memory maps); the --load/--dump images.
        double before_main_s = 0, config_s = 0, firmware_s = 0, elaboration_s = 0, images_s = 0;
    } wall;
    std::chrono::steady_clock::time_point simulation_end;
    unsigned long long instructions = 0;

    static const char* end_name(End e);
};

}  // namespace stereovp
