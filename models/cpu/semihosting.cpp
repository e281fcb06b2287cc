#include "models/cpu/semihosting.h"

#include <cstdio>
#include <string>
#include <vector>

namespace stereovp {

namespace {
constexpr uint64_t kMaxString = 1 << 20;  // a SYS_WRITE0 with no NUL in 1 MiB is a firmware bug
constexpr uint64_t kError = ~uint64_t{0};
}  // namespace

Semihosting::Result Semihosting::call(uint32_t op, uint64_t param, Host& host) {
    Result r;
    switch (op) {
    case SYS_WRITEC: {
        char c;
        if (!host.read_memory(param, &c, 1)) return Result{kError, false, 0, true};
        host.output(1, std::string_view(&c, 1));
        return r;
    }
    case SYS_WRITE0: {
        std::string s;
        char c;
        for (uint64_t a = param; s.size() < kMaxString; ++a) {
            if (!host.read_memory(a, &c, 1)) return Result{kError, false, 0, true};
            if (c == 0) break;
            s.push_back(c);
        }
        host.output(1, s);
        return r;
    }
    case SYS_WRITE:
        return write(param, host);
    case SYS_CLOCK:
        r.x0 = host.now_ps() / 10'000'000'000ull;  // centiseconds
        return r;
    case SYS_TIME:
        r.x0 = host.now_ps() / 1'000'000'000'000ull;
        return r;
    case SYS_ERRNO:
        return r;
    case SYS_GET_CMDLINE:
        return get_command_line(param, host);
    case SYS_ELAPSED: {
        const uint64_t ticks = host.now_ps() / 1000;
        if (!host.write_memory(param, &ticks, sizeof ticks)) return Result{kError, false, 0, true};
        return r;
    }
    case SYS_TICKFREQ:
        r.x0 = kTicksPerSecond;
        return r;
    case SYS_EXIT:
    case SYS_EXIT_EXTENDED:
        return exit_call(op, param, host);
    default:
        if (warned_.insert(op).second)
            std::fprintf(stderr, "stereovp: semihosting operation 0x%x is not supported; returning -1\n", op);
        r.x0 = kError;
        return r;
    }
}

Semihosting::Result Semihosting::write(uint64_t param, Host& host) {
    uint64_t block[3];  // fd, buffer, length
    if (!host.read_memory(param, block, sizeof block)) return Result{kError, false, 0, true};
    // The length is the firmware's word: check it before allocating for it.
    if (block[2] > kMaxString) return Result{block[2], false, 0, true};
    std::vector<char> buf(block[2]);
    if (!host.read_memory(block[1], buf.data(), block[2])) return Result{block[2], false, 0, true};
    const int fd = block[0] == 2 ? 2 : 1;
    host.output(fd, std::string_view(buf.data(), buf.size()));
    return Result{};  // 0 bytes left unwritten
}

Semihosting::Result Semihosting::get_command_line(uint64_t param, Host& host) {
    uint64_t block[2];  // buffer, its size in bytes
    if (!host.read_memory(param, block, sizeof block)) return Result{kError, false, 0, true};
    // The ARM semihosting spec: -1 when the buffer cannot hold the line and its NUL.
    if (command_line_.size() + 1 > block[1]) return Result{kError, false, 0, false};
    if (!host.write_memory(block[0], command_line_.c_str(), command_line_.size() + 1))
        return Result{kError, false, 0, true};
    const uint64_t length = command_line_.size();  // without the NUL
    if (!host.write_memory(param + 8, &length, sizeof length)) return Result{kError, false, 0, true};
    return Result{};
}

std::string Semihosting::join_command_line(const std::vector<std::string>& argv) {
    std::string line;
    for (const std::string& arg : argv) {
        if (!line.empty()) line += ' ';
        const bool quote = arg.empty() || arg.find_first_of(" \t\n\r\v\f\"'\\") != std::string::npos;
        if (!quote) {
            line += arg;
            continue;
        }
        line += '"';
        for (char c : arg) {
            if (c == '"' || c == '\\') line += '\\';
            line += c;
        }
        line += '"';
    }
    return line;
}

Semihosting::Result Semihosting::exit_call(uint32_t, uint64_t param, Host& host) {
    uint64_t block[2];  // reason, subcode (AArch64 passes a pointer to both)
    Result r;
    r.exit = true;
    if (!host.read_memory(param, block, sizeof block)) {
        r.bad_pointer = true;
        r.exit_code = 1;
        return r;
    }
    if (block[0] == kApplicationExit) {
        r.exit_code = static_cast<int>(block[1] & 0xFF);
    } else {
        std::fprintf(stderr, "stereovp: firmware stopped with semihosting reason 0x%llx\n",
                     static_cast<unsigned long long>(block[0]));
        r.exit_code = 1;
    }
    return r;
}

}  // namespace stereovp
