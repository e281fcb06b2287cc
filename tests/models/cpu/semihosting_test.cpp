#include "models/cpu/semihosting.h"

#include <gtest/gtest.h>

#include <cstring>
#include <map>
#include <string>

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

}  // namespace
}  // namespace stereovp
