#pragma once
#include <cstdint>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace stereovp {

/// @brief ARM semihosting (HLT #0xF000 on AArch64) as the debug host answers it.
///
/// Everything the calls need from the simulator goes through Host, so the
/// calls can be tested without a CPU. Time is simulated time.
class Semihosting {
public:
    static constexpr uint32_t kHltImmediate = 0xF000;
    static constexpr uint32_t kHltEncoding = 0xD4400000u | (kHltImmediate << 5);  // HLT #0xF000

    enum Op : uint32_t {
        SYS_WRITEC = 0x03,
        SYS_WRITE0 = 0x04,
        SYS_WRITE = 0x05,
        SYS_CLOCK = 0x10,
        SYS_TIME = 0x11,
        SYS_ERRNO = 0x13,
        SYS_GET_CMDLINE = 0x15,
        SYS_EXIT = 0x18,
        SYS_EXIT_EXTENDED = 0x20,
        SYS_ELAPSED = 0x30,
        SYS_TICKFREQ = 0x31,
    };
    static constexpr uint64_t kApplicationExit = 0x20026;  // ADP_Stopped_ApplicationExit
    static constexpr uint64_t kTicksPerSecond = 1000000000;  // SYS_ELAPSED counts nanoseconds

    class Host {
    public:
        virtual ~Host() = default;
        virtual bool read_memory(uint64_t address, void* data, uint64_t length) = 0;
        virtual bool write_memory(uint64_t address, const void* data, uint64_t length) = 0;
        virtual uint64_t now_ps() = 0;
        virtual void output(int fd, std::string_view text) = 0;
    };

    struct Result {
        uint64_t x0 = 0;        ///< value returned to the firmware in X0
        bool exit = false;      ///< the firmware asked to stop
        int exit_code = 0;
        bool bad_pointer = false;  ///< a parameter pointed outside guest memory
    };

    /// Performs operation `op` (W0) with parameter `param` (X1).
    Result call(uint32_t op, uint64_t param, Host& host);

    /// What SYS_GET_CMDLINE returns (argv[0] first, as QEMU's `-semihosting-config arg=`).
    void set_command_line(const std::vector<std::string>& argv) { command_line_ = join_command_line(argv); }
    /// The arguments joined by single spaces; an argument that is empty or holds
    /// a blank, a quote or a backslash is put in double quotes with `"` and `\`
    /// escaped by a backslash, so the firmware can split it back (sw/bsp/args.c).
    static std::string join_command_line(const std::vector<std::string>& argv);

private:
    Result exit_call(uint32_t op, uint64_t param, Host& host);
    Result write(uint64_t param, Host& host);
    Result get_command_line(uint64_t param, Host& host);
    std::set<uint32_t> warned_;
    std::string command_line_;
};

}  // namespace stereovp
