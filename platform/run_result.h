#pragma once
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
    double wall_time_s = 0;
    double cpu_time_s = 0;  ///< process CPU time of the simulation (not slowed by other jobs)
    unsigned long long instructions = 0;

    static const char* end_name(End e);
};

}  // namespace stereovp
