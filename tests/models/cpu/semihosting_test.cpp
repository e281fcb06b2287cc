#include "models/cpu/semihosting.h"

#include <gtest/gtest.h>

#include <cstring>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "bsp/command_line.h"  // the firmware's splitter (sw/bsp), compiled for the host

namespace stereovp {
namespace {

// Guest memory as a sparse byte map; time set by the test.
class FakeHost : public Semihosting::Host {
public:
    std::map<uint64_t, uint8_t> mem;
    uint64_t ps = 0;
    std::string out[3];
    void put(uint64_t a, const void* d, size_t n) {
        for (size_t i = 0; i < n; ++i) mem[a + i] = static_cast<const uint8_t*>(d)[i];
    }
    bool read_memory(uint64_t a, void* d, uint64_t n) override {
        for (uint64_t i = 0; i < n; ++i) {
            auto it = mem.find(a + i);
            if (it == mem.end()) return false;
            static_cast<uint8_t*>(d)[i] = it->second;
        }
        return true;
    }
    bool write_memory(uint64_t a, const void* d, uint64_t n) override {
        put(a, d, n);
        return true;
    }
    uint64_t now_ps() override { return ps; }
    void output(int fd, std::string_view t) override { out[fd].append(t); }
};

TEST(Semihosting, WriteCharacterAndStrings) {
    FakeHost h;
    Semihosting s;
    h.put(0x100, "A", 1);
    h.put(0x200, "hello\0", 6);
    s.call(Semihosting::SYS_WRITEC, 0x100, h);
    s.call(Semihosting::SYS_WRITE0, 0x200, h);
    const uint64_t block[3] = {2, 0x200, 4};
    h.put(0x300, block, sizeof block);
    EXPECT_EQ(s.call(Semihosting::SYS_WRITE, 0x300, h).x0, 0u) << "0 bytes left unwritten";
    EXPECT_EQ(h.out[1], "Ahello");
    EXPECT_EQ(h.out[2], "hell");
}

TEST(Semihosting, ClockAndElapsedInSimulatedTime) {
    FakeHost h;
    Semihosting s;
    h.ps = 12'345'000'000'000ull;  // 12.345 s
    EXPECT_EQ(s.call(Semihosting::SYS_CLOCK, 0, h).x0, 1234u) << "centiseconds";
    h.put(0x400, "\0\0\0\0\0\0\0\0", 8);
    EXPECT_EQ(s.call(Semihosting::SYS_ELAPSED, 0x400, h).x0, 0u);
    uint64_t ticks;
    ASSERT_TRUE(h.read_memory(0x400, &ticks, 8));
    const uint64_t tick_ps = 1'000'000'000'000ull / s.call(Semihosting::SYS_TICKFREQ, 0, h).x0;
    EXPECT_EQ(ticks, h.ps / tick_ps);
}

TEST(Semihosting, ExitWithApplicationExitCode) {
    FakeHost h;
    Semihosting s;
    const uint64_t block[2] = {Semihosting::kApplicationExit, 42};
    h.put(0x500, block, sizeof block);
    for (uint32_t op : {uint32_t{Semihosting::SYS_EXIT}, uint32_t{Semihosting::SYS_EXIT_EXTENDED}}) {
        auto r = s.call(op, 0x500, h);
        EXPECT_TRUE(r.exit);
        EXPECT_EQ(r.exit_code, 42);
    }
    const uint64_t other[2] = {0x20023, 0};  // ADP_Stopped_RunTimeErrorUnknown
    h.put(0x600, other, sizeof other);
    EXPECT_EQ(s.call(Semihosting::SYS_EXIT, 0x600, h).exit_code, 1);
}

TEST(Semihosting, BadPointerAndUnknownCall) {
    FakeHost h;
    Semihosting s;
    EXPECT_TRUE(s.call(Semihosting::SYS_WRITE0, 0xDEAD0000, h).bad_pointer);
    EXPECT_EQ(s.call(0x99, 0, h).x0, ~uint64_t{0});
}

TEST(Semihosting, HugeWriteLengthIsABadPointerNotAnAllocation) {
    // fd 1, a buffer of 4 bytes, but a length of 2^62: reported before anything is allocated.
    FakeHost h;
    const uint64_t block[3] = {1, 0x800, uint64_t{1} << 62};
    h.put(0x700, block, sizeof block);
    h.put(0x800, "abcd", 4);
    Semihosting s;
    const Semihosting::Result r = s.call(Semihosting::SYS_WRITE, 0x700, h);
    EXPECT_TRUE(r.bad_pointer);
    EXPECT_EQ(r.x0, uint64_t{1} << 62) << "nothing written";
}

// SYS_GET_CMDLINE's block: {buffer, its size}; on return {buffer, length without the NUL}.
struct CmdlineCall {
    uint64_t x0;
    bool bad_pointer;
    std::string text;
    uint64_t length;
};
CmdlineCall get_cmdline(Semihosting& s, FakeHost& h, uint64_t buffer_size) {
    h.put(0x1000, std::string(buffer_size, '#').data(), buffer_size);
    const uint64_t block[2] = {0x1000, buffer_size};
    h.put(0x800, block, sizeof block);
    const auto r = s.call(Semihosting::SYS_GET_CMDLINE, 0x800, h);
    uint64_t after[2];
    EXPECT_TRUE(h.read_memory(0x800, after, sizeof after));
    EXPECT_EQ(after[0], 0x1000u) << "the buffer pointer stays";
    std::string text(buffer_size, '\0');
    EXPECT_TRUE(h.read_memory(0x1000, text.data(), buffer_size));
    return {r.x0, r.bad_pointer, text, after[1]};
}

TEST(Semihosting, GetCmdlineWritesTheLineItsNulAndLength) {
    FakeHost h;
    Semihosting s;
    s.set_command_line({"build/sw/apps/census_stereo.elf", "--width", "385"});
    const std::string line = "build/sw/apps/census_stereo.elf --width 385";
    const auto r = get_cmdline(s, h, 256);
    EXPECT_EQ(r.x0, 0u);
    EXPECT_EQ(r.text.substr(0, line.size() + 1), line + std::string(1, '\0'));
    EXPECT_EQ(r.length, line.size()) << "the length excludes the NUL";
}

TEST(Semihosting, GetCmdlineFailsWhenTheBufferCannotHoldTheNul) {
    FakeHost h;
    Semihosting s;
    s.set_command_line({"a.elf", "12345"});  // 11 characters + NUL
    const auto small = get_cmdline(s, h, 11);
    EXPECT_EQ(small.x0, ~uint64_t{0}) << "ARM semihosting: -1 on failure";
    EXPECT_FALSE(small.bad_pointer) << "a short buffer is the firmware's to handle, not a fault";
    EXPECT_EQ(small.text, std::string(11, '#')) << "nothing written";
    EXPECT_EQ(small.length, 11u);
    const auto exact = get_cmdline(s, h, 12);
    EXPECT_EQ(exact.x0, 0u);
    EXPECT_EQ(exact.text, std::string("a.elf 12345") + std::string(1, '\0'));
}

TEST(Semihosting, GetCmdlineQuotesOnlyWhatNeedsIt) {
    EXPECT_EQ(Semihosting::join_command_line({"fw.elf", "--frames", "3"}), "fw.elf --frames 3")
        << "plain arguments as QEMU joins them";
    EXPECT_EQ(Semihosting::join_command_line({"a b", "", "say \"hi\"", "c:\\x", "it's"}),
              R"("a b" "" "say \"hi\"" "c:\\x" "it's")");
}

std::vector<std::string> split_like_the_firmware(const std::string& line) {
    std::vector<char> buffer(line.begin(), line.end());
    buffer.push_back('\0');
    std::vector<char*> argv(64);
    const int argc = bsp_split_command_line(buffer.data(), argv.data(), static_cast<int>(argv.size()));
    EXPECT_GE(argc, 0);
    return {argv.begin(), argv.begin() + std::max(argc, 0)};
}

TEST(Semihosting, QuotedCommandLineSplitsBackIntoTheSameArguments) {
    const std::vector<std::vector<std::string>> cases = {
        {"fw.elf"},
        {"fw.elf", "", ""},
        {"fw.elf", "two words", "tab\there", "new\nline"},
        {"fw.elf", "\"", "\\", "\\\"", "x\\", "\"quoted\"", "a\"b c\\d"},
        {"fw.elf", "--width", "385", "--height", "333"},
    };
    for (const auto& argv : cases) EXPECT_EQ(split_like_the_firmware(Semihosting::join_command_line(argv)), argv);
    // Random arguments over an alphabet heavy in the characters quoting must survive.
    std::mt19937 rng(8);
    const std::string alphabet = "ab \t\"\\'x-=";
    for (int trial = 0; trial < 500; ++trial) {
        std::vector<std::string> argv = {"fw.elf"};
        for (int n = rng() % 6; n > 0; --n) {
            std::string a;
            for (int k = rng() % 7; k > 0; --k) a += alphabet[rng() % alphabet.size()];
            argv.push_back(a);
        }
        ASSERT_EQ(split_like_the_firmware(Semihosting::join_command_line(argv)), argv) << "trial " << trial;
    }
}

TEST(Semihosting, FirmwareSplitterTakesAPlainLineAndLimitsArgc) {
    EXPECT_EQ(split_like_the_firmware("  kernel.elf  a\tb  "), (std::vector<std::string>{"kernel.elf", "a", "b"}));
    char line[] = "a b c";
    char* argv[2];
    EXPECT_EQ(bsp_split_command_line(line, argv, 2), -1) << "three arguments do not fit two slots";
}

}  // namespace
}  // namespace stereovp
