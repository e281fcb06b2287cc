// Runs hand-encoded AArch64 programs on the CPU model, one simulation per test
// (SystemC cannot elaborate twice in a process; ctest runs each test alone).
#include "models/cpu/arm_cpu.h"

#include <gtest/gtest.h>
#include <tlm_utils/simple_target_socket.h>

#include <cstring>
#include <utility>

#include "models/bus/router.h"
#include "models/mem/memory.h"
#include "tests/support/sc_bench.h"
#include "tests/support/tlm_protocol_checker.h"

namespace stereovp {
namespace {

using sc_core::sc_time;
using sc_core::SC_NS;

// Encodings from the ARMv8-A ARM, so the programs need no assembler.
uint32_t movz(int rd, uint32_t imm16, int shift = 0) { return 0xD2800000u | (shift / 16) << 21 | imm16 << 5 | rd; }
uint32_t movk(int rd, uint32_t imm16, int shift) { return 0xF2800000u | (shift / 16) << 21 | imm16 << 5 | rd; }
constexpr uint32_t kSubX0 = 0xD1000400;       // sub x0, x0, #1
constexpr uint32_t kAddX1X0 = 0x8B000021;     // add x1, x1, x0
constexpr uint32_t kEorX2X1 = 0xCA010042;     // eor x2, x2, x1
constexpr uint32_t kCbnzBack3 = 0xB5FFFFA0;   // cbnz x0, .-12
constexpr uint32_t kStrX2X1_8 = 0xF9000422;   // str x2, [x1, #8]
constexpr uint32_t kLdrW6X5_8 = 0xB94008A6;   // ldr w6, [x5, #8]
constexpr uint32_t kStrW6X5_12 = 0xB9000CA6;  // str w6, [x5, #12]
constexpr uint32_t kMrsCntpct = 0xD53BE024;   // mrs x4, cntpct_el0
constexpr uint32_t kHlt = 0xD45E0000;         // hlt #0xf000
constexpr uint32_t kBranchSelf = 0x14000000;  // b .

constexpr uint64_t kCode = 0x1000;
constexpr uint64_t kBlock = 0x2000;  // semihosting exit block {reason, code}

// exit(x2 & 0xff) through SYS_EXIT with the block at kBlock.
void append_exit_with_x2(std::vector<uint32_t>& p) {
    for (uint32_t w : {movz(1, kBlock), kStrX2X1_8, movz(0, 0x18), kHlt, kBranchSelf}) p.push_back(w);
}

ElfImage program(const std::vector<uint32_t>& code) {
    ElfImage img;
    img.entry = kCode;
    ElfImage::Segment text{kCode, code.size() * 4, true, std::vector<uint8_t>(code.size() * 4)};
    std::memcpy(text.bytes.data(), code.data(), text.bytes.size());
    const uint64_t block[2] = {Semihosting::kApplicationExit, 0};
    ElfImage::Segment data{kBlock, 16, false, std::vector<uint8_t>(16)};
    std::memcpy(data.bytes.data(), block, 16);
    img.segments = {text, data};
    return img;
}

// A register slave that remembers what reached it and when.
struct Probe : sc_core::sc_module {
    tlm_utils::simple_target_socket<Probe> socket{"socket"};
    uint64_t last_address = 0;
    sc_time last_time;
    uint32_t stored = 0;
    explicit Probe(sc_core::sc_module_name n) : sc_module(n) { socket.register_b_transport(this, &Probe::access); }
    void access(tlm::tlm_generic_payload& t, sc_time& delay) {
        last_address = t.get_address();
        last_time = sc_core::sc_time_stamp() + delay;
        if (t.is_read()) {
            const uint32_t v = 0x5A5A0000u | static_cast<uint32_t>(t.get_address());
            std::memcpy(t.get_data_ptr(), &v, 4);
        } else {
            std::memcpy(&stored, t.get_data_ptr(), 4);
        }
        delay += sc_time(100, SC_NS);
        t.set_response_status(tlm::TLM_OK_RESPONSE);
    }
};

// The core's bus traffic (MMIO b_transport, the DMI request for RAM) passes a
// TLM protocol checker; a bench is complete when the core has stopped.
struct Soc {
    Memory ram{"ram", 1 << 20, sc_core::SC_ZERO_TIME};
    Probe probe{"probe"};
    Router router{"router"};
    test::TlmProtocolChecker checker{"checker"};
    std::unique_ptr<ArmCpu> cpu;
    test::BenchCompletion stopped{"the core stopped (exit or fault)",
                                  [this] { return cpu->stop().kind != CpuStop::Kind::none; }};
    explicit Soc(const std::vector<uint32_t>& code, CpuParams params = {}) : Soc(program(code), params) {}
    Soc(ElfImage image, CpuParams params) {
        router.add_target("ram", 0, 1 << 20).bind(ram.target_socket);
        router.add_target("probe", 0x200000, 0x1000).bind(probe.socket);
        cpu = std::make_unique<ArmCpu>("cpu", params,
                                       std::vector<AddressWindow>{{"ram", 0, 1 << 20}, {"probe", 0x200000, 0x1000}},
                                       std::move(image));
        cpu->initiator_socket.bind(checker.target_socket);
        checker.initiator_socket.bind(router.add_master("cpu"));
    }
};

// The loop computes x2 with a recurrence the test recomputes independently.
std::vector<uint32_t> loop_program(uint32_t n) {
    std::vector<uint32_t> p = {movz(0, n & 0xFFFF), movk(0, n >> 16, 16), kSubX0, kAddX1X0, kEorX2X1, kCbnzBack3};
    append_exit_with_x2(p);
    return p;
}

uint64_t expected_x2(uint32_t n) {
    uint64_t x0 = n, x1 = 0, x2 = 0;
    do {
        --x0;
        x1 += x0;
        x2 ^= x1;
    } while (x0 != 0);
    return x2;
}

TEST(ArmCpu, RunsLoopAcrossManyQuantaAndExits) {
    const uint32_t n = 3'000'000;
    CpuParams params;
    params.quantum = sc_time(100, SC_NS);  // many slices: the result must not depend on them
    Soc soc(loop_program(n), params);
    test::run_bench(sc_time(1, sc_core::SC_SEC));
    ASSERT_EQ(soc.cpu->stop().kind, CpuStop::Kind::exit) << soc.cpu->stop().message;
    EXPECT_EQ(soc.cpu->stop().exit_code, static_cast<int>(expected_x2(n) & 0xFF));
    // 4 instructions per iteration plus set-up and exit, counted per block.
    const double instructions = static_cast<double>(soc.cpu->instructions());
    EXPECT_NEAR(instructions, 4.0 * n + 7, 8);
    // Simulated time is instructions x CPI / f.
    EXPECT_NEAR(soc.cpu->now().to_seconds(), instructions / 1.2e9, 1e-9);
}

TEST(ArmCpu, CpiScalesTime) {
    CpuParams params;
    params.cpi = 2.0;
    params.frequency_hz = 500'000'000;
    Soc soc(loop_program(100'000), params);
    test::run_bench(sc_time(1, sc_core::SC_SEC));
    ASSERT_EQ(soc.cpu->stop().kind, CpuStop::Kind::exit);
    EXPECT_NEAR(soc.cpu->now().to_seconds(), soc.cpu->instructions() * 2.0 / 500e6, 1e-9);
}

TEST(ArmCpu, MmioBecomesBTransportWithLocalTime) {
    // movz x5, #0x20, lsl 16 (x5 = 0x200000); ldr w6, [x5, #8]; str w6, [x5, #12]; exit
    std::vector<uint32_t> p = {movz(5, 0x20, 16), kLdrW6X5_8, kStrW6X5_12, movz(2, 7)};
    append_exit_with_x2(p);
    Soc soc(p);
    test::run_bench(sc_time(1, sc_core::SC_SEC));
    ASSERT_EQ(soc.cpu->stop().kind, CpuStop::Kind::exit) << soc.cpu->stop().message;
    EXPECT_EQ(soc.cpu->stop().exit_code, 7);
    EXPECT_EQ(soc.probe.last_address, 12u) << "region-relative address";
    EXPECT_EQ(soc.probe.stored, 0x5A5A0008u) << "the read value came back from the probe";
    EXPECT_EQ(soc.checker.transactions(), 2u) << "both accesses passed the checker";
    // Two 100 ns slave accesses are in the core's time.
    EXPECT_GE(soc.cpu->now(), sc_time(200, SC_NS));
    EXPECT_LT(soc.cpu->now(), sc_time(220, SC_NS));
}

TEST(ArmCpu, UnmappedReadStopsWithPcAndAddress) {
    // movz x5, #0x40, lsl 16 (0x400000 is in no window); ldr w6, [x5, #8]
    Soc soc({movz(5, 0x40, 16), kLdrW6X5_8, kBranchSelf});
    test::run_bench(sc_time(1, sc_core::SC_SEC));
    ASSERT_EQ(soc.cpu->stop().kind, CpuStop::Kind::fault);
    const std::string& m = soc.cpu->stop().message;
    EXPECT_NE(m.find("4-byte read at address 0x400008"), std::string::npos) << m;
    // The load is the program's second instruction.
    EXPECT_NE(m.find("by the instruction at PC 0x1004"), std::string::npos) << m;
}

// A store to a page the TLB first saw as data only, after code was
// translated from that page, must still reach the translated code (the ISS
// decides at the fill whether a page's stores may skip the code check).
TEST(ArmCpu, StoreRetranslatesCodeOnAPageFirstStoredToAsData) {
    constexpr uint64_t kPage = 0x3000;
    const uint32_t movz_x2_2 = movz(2, 2);
    std::vector<uint32_t> main_code = {
        movz(1, kPage),                     // 0x1000
        0xF9008022,                         // str x2, [x1, #0x100]: the page's TLB entry, no code on it yet
        movz(5, 0),                         // pass 0
        0x140007FD,                         // b 0x3000
        0xB50000C5,                         // 0x1010: cbnz x5, 0x1028
        0x52800003u | (movz_x2_2 & 0xFFFF) << 5,        // movz w3, #lo16
        0x72A00003u | (movz_x2_2 >> 16) << 5,           // movk w3, #hi16, lsl 16
        0xB9000023,                         // str w3, [x1]: 0x3000 becomes movz x2, #2
        movz(5, 1),                         // pass 1
        0x140007F7,                         // b 0x3000
    };
    ASSERT_EQ(main_code.size() * 4, 0x28u);  // the exit starts at 0x1028, where cbnz goes
    append_exit_with_x2(main_code);
    ElfImage img = program(main_code);
    const uint32_t callee[2] = {movz(2, 1), 0x17FFF803};  // movz x2, #1; b 0x1010
    ElfImage::Segment code{kPage, 8, true, std::vector<uint8_t>(8)};
    std::memcpy(code.bytes.data(), callee, 8);
    img.segments.push_back(code);
    Soc soc(std::move(img), CpuParams{});
    test::run_bench(sc_time(1, sc_core::SC_SEC));
    ASSERT_EQ(soc.cpu->stop().kind, CpuStop::Kind::exit) << soc.cpu->stop().message;
    EXPECT_EQ(soc.cpu->stop().exit_code, 2);  // 1 if the second pass ran the stale translation
}

TEST(ArmCpu, GenericTimerCountsSimulatedTime) {
    // Spin n iterations, then read CNTPCT_EL0 into x4 and exit with x2 = x4.
    const uint32_t n = 1'200'000;  // ~4.8 M instructions = 4 ms at 1.2 GHz
    std::vector<uint32_t> p = {movz(0, n & 0xFFFF), movk(0, n >> 16, 16), kSubX0, kCbnzBack3 + (1u << 5), kMrsCntpct,
                               0xAA0403E2 /* mov x2, x4 */};
    // cbnz x0, .-4 loops on the sub alone: 2 instructions per iteration.
    p[3] = 0xB5FFFFE0;
    append_exit_with_x2(p);
    Soc soc(p);
    test::run_bench(sc_time(1, sc_core::SC_SEC));
    ASSERT_EQ(soc.cpu->stop().kind, CpuStop::Kind::exit);
    // 100 MHz timer: ticks = instructions before the MRS / 1.2 GHz x 100 MHz.
    const double expected_ticks = (2.0 * n + 3) / 1.2e9 * 100e6;
    const uint64_t low_byte = static_cast<uint64_t>(expected_ticks) & 0xFF;
    EXPECT_NEAR(static_cast<double>(soc.cpu->stop().exit_code), static_cast<double>(low_byte), 1.0);
}

}  // namespace
}  // namespace stereovp
