// Exception levels on the CPU model: the reset EL, IRQ routing by SCR_EL3,
// an IRQ taken from EL1 to EL3, an FP/SIMD trap, and translation faults with
// and without a vector table, on hand-encoded programs (encodings from the
// Arm ARM's A64 tables; each word's assembly is beside it, checked with GNU as).
// Expected syndromes follow the Arm ARM (ESR_ELx D13.2.37, vector offsets D1.10.2).
#include <gtest/gtest.h>

#include <cstring>

#include "models/bus/router.h"
#include "models/cpu/arm_cpu.h"
#include "models/mem/memory.h"

namespace stereovp {
namespace {

using sc_core::sc_time;
using sc_core::SC_US;

struct Sys {
    uint32_t op0, op1, crn, crm, op2;
};
constexpr Sys kCurrentEl{3, 0, 4, 2, 2}, kScrEl3{3, 6, 1, 1, 0}, kVbarEl3{3, 6, 12, 0, 0}, kEsrEl3{3, 6, 5, 2, 0},
    kFarEl3{3, 6, 6, 0, 0}, kElrEl3{3, 6, 4, 0, 1}, kSpsrEl3{3, 6, 4, 0, 0}, kTtbr0El3{3, 6, 2, 0, 0},
    kTcrEl3{3, 6, 2, 0, 2}, kMairEl3{3, 6, 10, 2, 0}, kSctlrEl3{3, 6, 1, 0, 0}, kCptrEl3{3, 6, 1, 1, 2};

uint32_t movz(unsigned rd, uint32_t imm16, unsigned shift = 0) { return 0xD2800000u | (shift / 16) << 21 | imm16 << 5 | rd; }
uint32_t msr(Sys r, unsigned rt) {
    return 0xD5100000u | (r.op0 & 1) << 19 | r.op1 << 16 | r.crn << 12 | r.crm << 8 | r.op2 << 5 | rt;
}
uint32_t mrs(Sys r, unsigned rt) { return msr(r, rt) | 1u << 21; }
uint32_t str_x(unsigned rt, unsigned rn, unsigned offset) { return 0xF9000000u | (offset / 8) << 10 | rn << 5 | rt; }
constexpr uint32_t kIsb = 0xD5033FDF;            // isb
constexpr uint32_t kEret = 0xD69F03E0;           // eret
constexpr uint32_t kDaifClrI = 0xD50342FF;       // msr daifclr, #2
constexpr uint32_t kSubX0 = 0xD1000400;          // sub x0, x0, #1
constexpr uint32_t kCbnzBack1 = 0xB5FFFFE0;      // cbnz x0, .-4
constexpr uint32_t kLdrX6X5 = 0xF94000A6;        // ldr x6, [x5]
constexpr uint32_t kFmovD0Xzr = 0x9E6703E0;      // fmov d0, xzr
constexpr uint32_t kStrX2X1_8 = 0xF9000422;      // str x2, [x1, #8]
constexpr uint32_t kHlt = 0xD45E0000;            // hlt #0xf000
constexpr uint32_t kBranchSelf = 0x14000000;     // b .

constexpr uint64_t kCode = 0x1000, kExitBlock = 0x2000, kVectors = 0x3000, kResults = 0x4000;
constexpr uint64_t kL1 = 0x10000, kL2 = 0x11000, kProbe = 0x200000;

// exit(code) through SYS_EXIT: x2 = code, {reason, code} at kExitBlock.
void exit_with(std::vector<uint32_t>& p, uint16_t code) {
    for (uint32_t w : {movz(2, code), movz(1, kExitBlock), kStrX2X1_8, movz(0, 0x18), kHlt, kBranchSelf}) p.push_back(w);
}

// Stores ESR/FAR/ELR/SPSR_EL3 and CurrentEL at kResults, then exits with `code`.
std::vector<uint32_t> recording_handler(uint16_t code) {
    std::vector<uint32_t> h = {movz(9, kResults)};
    const Sys regs[] = {kEsrEl3, kFarEl3, kElrEl3, kSpsrEl3, kCurrentEl};
    for (unsigned i = 0; i < 5; ++i) {
        h.push_back(mrs(regs[i], 2));
        h.push_back(str_x(2, 9, 8 * i));
    }
    exit_with(h, code);
    return h;
}

struct Image {
    ElfImage elf;
    void add(uint64_t address, const void* bytes, std::size_t n, bool code) {
        ElfImage::Segment s{address, n, code, std::vector<uint8_t>(n)};
        std::memcpy(s.bytes.data(), bytes, n);
        elf.segments.push_back(std::move(s));
    }
    void code(uint64_t address, const std::vector<uint32_t>& words) { add(address, words.data(), words.size() * 4, true); }
};

Image image(const std::vector<uint32_t>& main) {
    Image img;
    img.elf.entry = kCode;
    img.code(kCode, main);
    const uint64_t block[2] = {Semihosting::kApplicationExit, 0};
    img.add(kExitBlock, block, sizeof block, false);
    return img;
}

// Identity map of the first 2 MiB (Normal memory, MAIR attribute 0) with T0SZ = 32:
// the window at kProbe (2 MiB) has no entry, so a load there is a level 2 translation fault.
void add_tables(Image& img) {
    const uint64_t l1[4] = {kL2 | 3, 0, 0, 0};
    const uint64_t l2[2] = {0x0 | (1u << 10) | 1, 0};  // block, AF
    img.add(kL1, l1, sizeof l1, false);
    img.add(kL2, l2, sizeof l2, false);
}
std::vector<uint32_t> mmu_on_then_load_probe() {
    return {movz(1, kL1 >> 16, 16), msr(kTtbr0El3, 1), movz(1, 0x20), msr(kTcrEl3, 1),  // T0SZ 32, 4 KiB, PS 32 bits
            movz(1, 0xFF),         msr(kMairEl3, 1),  kIsb,          movz(1, 1),
            msr(kSctlrEl3, 1),     kIsb,              movz(5, kProbe >> 16, 16),      kLdrX6X5,
            kBranchSelf};
}
constexpr uint64_t kFaultingLoad = kCode + 11 * 4;

struct Soc {
    Memory ram{"ram", 1 << 20, sc_core::SC_ZERO_TIME};
    Memory probe{"probe", 1 << 12, sc_core::SC_ZERO_TIME};
    Router router{"router"};
    std::unique_ptr<ArmCpu> cpu;
    Soc(Image img, unsigned start_el) {
        router.add_target("ram", 0, 1 << 20).bind(ram.target_socket);
        router.add_target("probe", kProbe, 1 << 12).bind(probe.target_socket);
        CpuParams params;
        params.start_el = start_el;
        cpu = std::make_unique<ArmCpu>("cpu", params,
                                       std::vector<AddressWindow>{{"ram", 0, 1 << 20}, {"probe", kProbe, 1 << 12}},
                                       std::move(img.elf));
        cpu->initiator_socket.bind(router.add_master("cpu"));
    }
    uint64_t result(unsigned i) {
        uint64_t v;
        std::memcpy(&v, ram.data() + kResults + 8 * i, 8);
        return v;
    }
    void run() { sc_core::sc_start(sc_time(1, sc_core::SC_SEC)); }
    int exit_code() {
        EXPECT_EQ(cpu->stop().kind, CpuStop::Kind::exit) << cpu->stop().message;
        return cpu->stop().exit_code;
    }
};

// Raises the CPU's IRQ input at 1 us, as the GIC would.
struct IrqSource : sc_core::sc_module {
    SC_HAS_PROCESS(IrqSource);
    IrqSource(sc_core::sc_module_name n, ArmCpu& cpu) : sc_module(n), cpu_(cpu) { SC_THREAD(run); }
    void run() {
        wait(sc_time(1, SC_US));
        cpu_.set_irq(true);
    }
    ArmCpu& cpu_;
};

TEST(ArmCpuEl, StartsAtTheConfiguredEl) {
    std::vector<uint32_t> p = {mrs(kCurrentEl, 2), movz(1, kExitBlock), kStrX2X1_8, movz(0, 0x18), kHlt, kBranchSelf};
    Soc soc(image(p), 3);
    soc.run();
    EXPECT_EQ(soc.exit_code(), 0xC) << "CurrentEL.EL = 3";
}

// D1.10.2: a synchronous exception from EL3 with SP_EL3 uses VBAR_EL3 + 0x200;
// a level 2 translation fault on a load is EC 0x25 (data abort, same EL), IL,
// WnR 0, DFSC 0b000110; FAR the address, ELR the load, SPSR the PSTATE before.
TEST(ArmCpuEl, TranslationFaultReachesTheEl3VectorWithItsSyndrome) {
    std::vector<uint32_t> p = {movz(1, kVectors), msr(kVbarEl3, 1)};
    for (uint32_t w : mmu_on_then_load_probe()) p.push_back(w);
    Image img = image(p);
    add_tables(img);
    img.code(kVectors + 0x200, recording_handler(7));
    Soc soc(std::move(img), 3);
    soc.run();
    EXPECT_EQ(soc.exit_code(), 7);
    EXPECT_EQ(soc.result(0), 0x96000006u) << "ESR_EL3";
    EXPECT_EQ(soc.result(1), kProbe) << "FAR_EL3";
    EXPECT_EQ(soc.result(2), kFaultingLoad + 8) << "ELR_EL3 (the load, two words later in this program)";
    EXPECT_EQ(soc.result(3), 0x3CDu) << "SPSR_EL3: EL3h, DAIF masked as at reset";
}

TEST(ArmCpuEl, TranslationFaultWithoutVectorsIsACleanStop) {
    Image img = image(mmu_on_then_load_probe());
    add_tables(img);
    Soc soc(std::move(img), 3);
    soc.run();
    ASSERT_EQ(soc.cpu->stop().kind, CpuStop::Kind::fault);
    const std::string& m = soc.cpu->stop().message;
    EXPECT_NE(m.find("synchronous exception to EL3 at PC 0x102c"), std::string::npos) << m;
    EXPECT_NE(m.find("VBAR_EL3 never written"), std::string::npos) << m;
    EXPECT_NE(m.find("translation fault (level 2) on the 8-byte read at address 0x200000"), std::string::npos) << m;
}

// D1.13: with SCR_EL3.IRQ = 1 an IRQ is taken to EL3 (VBAR_EL3 + 0x280 from
// EL3h) once PSTATE.I is clear; with SCR_EL3.IRQ = 0 it targets EL1, below
// the current EL, and is not taken at EL3.
std::vector<uint32_t> irq_wait_program(bool route_to_el3) {
    std::vector<uint32_t> p = {movz(1, kVectors), msr(kVbarEl3, 1), movz(1, route_to_el3 ? 0x402 : 0x400),
                               msr(kScrEl3, 1), kDaifClrI, kIsb, movz(0, 0xFFFF), kSubX0, kCbnzBack1};
    exit_with(p, 1);
    return p;
}

TEST(ArmCpuEl, IrqRoutedToEl3BySCR) {
    Image img = image(irq_wait_program(true));
    img.code(kVectors + 0x280, recording_handler(0x55));
    Soc soc(std::move(img), 3);
    IrqSource irq("irq", *soc.cpu);
    soc.run();
    EXPECT_EQ(soc.exit_code(), 0x55);
    EXPECT_EQ(soc.result(3), 0x34Du) << "SPSR_EL3: EL3h with I clear";
    EXPECT_EQ(soc.result(4), 0xCu) << "handled at EL3";
}

TEST(ArmCpuEl, IrqRoutedBelowEl3IsNotTakenThere) {
    Image img = image(irq_wait_program(false));
    img.code(kVectors + 0x280, recording_handler(0x55));
    Soc soc(std::move(img), 3);
    IrqSource irq("irq", *soc.cpu);
    soc.run();
    EXPECT_EQ(soc.exit_code(), 1) << "the loop ran to its end";
}

// From EL1 an IRQ routed to EL3 ignores PSTATE.I and uses the lower-EL group:
// VBAR_EL3 + 0x400 + 0x80, with SPSR_EL3 naming EL1h.
TEST(ArmCpuEl, IrqFromEl1TakenToEl3) {
    constexpr uint64_t el1_code = 0x1800;
    std::vector<uint32_t> p = {movz(1, kVectors), msr(kVbarEl3, 1), movz(1, 0x402), msr(kScrEl3, 1),
                               movz(1, 0x3C5), msr(kSpsrEl3, 1),  // EL1h, DAIF masked
                               movz(1, el1_code), msr(kElrEl3, 1), kEret};
    std::vector<uint32_t> el1 = {movz(0, 0xFFFF), kSubX0, kCbnzBack1};
    exit_with(el1, 1);
    Image img = image(p);
    img.code(el1_code, el1);
    img.code(kVectors + 0x480, recording_handler(0x66));
    Soc soc(std::move(img), 3);
    IrqSource irq("irq", *soc.cpu);
    soc.run();
    EXPECT_EQ(soc.exit_code(), 0x66);
    EXPECT_EQ(soc.result(3) & 0xF, 0x5u) << "SPSR_EL3.M = EL1h";
    EXPECT_EQ(soc.result(4), 0xCu) << "now at EL3";
    EXPECT_GE(soc.result(2), el1_code) << "ELR_EL3 in the EL1 loop";
    EXPECT_LT(soc.result(2), el1_code + 12);
}

// D1.11 / ESR EC 0x07: with CPTR_EL3.TFP set an FP instruction at EL3 traps
// to EL3 (CV = 1, COND = 0b1110 from AArch64), ELR = the instruction.
TEST(ArmCpuEl, FpAccessTrappedByCptrEl3) {
    std::vector<uint32_t> p = {movz(1, kVectors), msr(kVbarEl3, 1), movz(1, 1u << 10), msr(kCptrEl3, 1), kIsb,
                               kFmovD0Xzr, kBranchSelf};
    Image img = image(p);
    img.code(kVectors + 0x200, recording_handler(9));
    Soc soc(std::move(img), 3);
    soc.run();
    EXPECT_EQ(soc.exit_code(), 9);
    EXPECT_EQ(soc.result(0), 0x1FE00000u) << "ESR_EL3";
    EXPECT_EQ(soc.result(2), kCode + 5 * 4) << "ELR_EL3 = the fmov";
}

// Cortex-A53 TRM (DDI 0500J) 4.3.64 CPUACTLR_EL1 resets to 0x00000000090CA000
// and 4.3.65 CPUECTLR_EL1 to 0; the ZynqMP standalone BSP sets CPUECTLR_EL1.SMPEN
// (bit 6) at EL3. Both are readable and writable at EL1 and above; after each
// MRS/MSR execution continues with the next instruction.
TEST(ArmCpuEl, A53ImplementationDefinedRegistersExist) {
    constexpr Sys kCpuactlr{3, 1, 15, 2, 0}, kCpuectlr{3, 1, 15, 2, 1};
    std::vector<uint32_t> p = {movz(9, kResults),  mrs(kCpuactlr, 2), str_x(2, 9, 0), movz(1, 1u << 6),
                               msr(kCpuectlr, 1), mrs(kCpuectlr, 3), str_x(3, 9, 8)};
    exit_with(p, 4);
    Soc soc(image(p), 3);
    soc.run();
    EXPECT_EQ(soc.exit_code(), 4);
    EXPECT_EQ(soc.result(0), 0x090CA000u) << "CPUACTLR_EL1 reset value";
    EXPECT_EQ(soc.result(1), 1u << 6) << "CPUECTLR_EL1.SMPEN written and read back";
}

}  // namespace
}  // namespace stereovp
