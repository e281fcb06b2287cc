#include "platform/process_clock.h"

#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <sstream>
#include <string>

namespace stereovp {

namespace {

// Field 22 of /proc/self/stat: start time in clock ticks since boot (CLOCK_BOOTTIME).
bool start_ticks(unsigned long long& ticks) {
    std::ifstream in("/proc/self/stat");
    std::string line;
    if (!std::getline(in, line)) return false;
    const auto close = line.rfind(')');  // the command name may hold blanks
    if (close == std::string::npos) return false;
    std::istringstream fields(line.substr(close + 2));
    std::string f;
    for (int i = 3; i < 22 && fields >> f; ++i) {
    }
    return static_cast<bool>(fields >> ticks);
}

// Time on a CPU plus time runnable but waiting for one, since the fork.
bool scheduled_seconds(double& s) {
    std::ifstream in("/proc/self/schedstat");
    unsigned long long run = 0, wait = 0;
    if (!(in >> run >> wait)) return false;
    s = double(run + wait) * 1e-9;
    return true;
}

// Seconds since the process started, from /proc (see the header); -1 without it.
double kernel_elapsed_s() {
    unsigned long long ticks = 0;
    timespec now{};
    const long hz = sysconf(_SC_CLK_TCK);
    if (!start_ticks(ticks) || hz <= 0 || clock_gettime(CLOCK_BOOTTIME, &now) != 0) return -1;
    const double boot_now = double(now.tv_sec) + double(now.tv_nsec) * 1e-9;
    // The start lies in [ticks, ticks + 1) / hz.
    const double most = boot_now - double(ticks) / double(hz);
    const double least = std::max(0.0, most - 1.0 / double(hz));
    double scheduled = 0;
    if (!scheduled_seconds(scheduled)) return most;
    return std::clamp(scheduled, least, most);
}

struct MainEntry {
    bool marked = false;
    double before_main = 0;
    std::chrono::steady_clock::time_point at;
};
MainEntry& main_entry() {
    static MainEntry m;
    return m;
}

}  // namespace

void mark_main_entry() {
    MainEntry& m = main_entry();
    m.at = std::chrono::steady_clock::now();
    m.before_main = std::max(0.0, kernel_elapsed_s());
    m.marked = true;
}

double before_main_s() { return main_entry().before_main; }

double process_elapsed_s() {
    const MainEntry& m = main_entry();
    if (!m.marked) return std::max(0.0, kernel_elapsed_s());
    return m.before_main + std::chrono::duration<double>(std::chrono::steady_clock::now() - m.at).count();
}

double process_cpu_s() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + double(ts.tv_nsec) * 1e-9;
}

}  // namespace stereovp
