// A64 load/store decoding for abort syndromes. The instruction words come
// from the GNU assembler (aarch64-linux-gnu-as, shown beside each); the
// expected addresses and sizes follow from the instruction's definition.
#include "models/cpu/aarch64_insn.h"

#include <gtest/gtest.h>

namespace stereovp {
namespace {

constexpr uint64_t kPc = 0x1000;

// x<n> = 0x100000 * (n + 1), SP = 0x8000 (and x2 = -8 where a negative index is wanted).
uint64_t reg(unsigned n) { return n == 31 ? 0x8000 : 0x100000ull * (n + 1); }

MemoryAccess decode(uint32_t insn, const RegisterReader& x = reg) {
    const auto a = decode_memory_access(insn, kPc, x);
    EXPECT_TRUE(a.has_value()) << std::hex << insn;
    return a.value_or(MemoryAccess{});
}

void expect(uint32_t insn, uint64_t address, unsigned size, bool write, bool exclusive = false) {
    const MemoryAccess a = decode(insn);
    EXPECT_EQ(a.address, address) << std::hex << insn;
    EXPECT_EQ(a.size, size) << std::hex << insn;
    EXPECT_EQ(a.write, write) << std::hex << insn;
    EXPECT_EQ(a.exclusive, exclusive) << std::hex << insn;
}

TEST(Aarch64Insn, RegisterImmediateForms) {
    expect(0xF94000C7, reg(6), 8, false);            // ldr x7, [x6]
    expect(0xB9000CA6, reg(5) + 12, 4, true);        // str w6, [x5, #12]
    expect(0xF85F8020, reg(1) - 8, 8, false);        // ldur x0, [x1, #-8]
    expect(0xF8408C20, reg(1) + 8, 8, false);        // ldr x0, [x1, #8]!
    expect(0x7D000420, reg(1) + 2, 2, true);         // str h0, [x1, #2]
    expect(0x3DC00000, reg(0), 16, false);           // ldr q0, [x0]
    expect(0xB9800420, reg(1) + 4, 4, false);        // ldrsw x0, [x1, #4]
}

TEST(Aarch64Insn, RegisterOffsetForms) {
    expect(0xF8627820, reg(1) + reg(2) * 8, 8, false);  // ldr x0, [x1, x2, lsl #3]
    const auto negative_w2 = [](unsigned n) { return n == 2 ? 0xFFFFFFF8ull : reg(n); };
    const MemoryAccess a = decode(0x3862C820, negative_w2);  // ldrb w0, [x1, w2, sxtw]
    EXPECT_EQ(a.address, reg(1) - 8) << "SXTW sign-extends the 32-bit index";
    EXPECT_EQ(a.size, 1u);
}

TEST(Aarch64Insn, PairsLiteralsAndExclusives) {
    expect(0xA9FF07E0, 0x8000 - 16, 16, false);     // ldp x0, x1, [sp, #-16]!
    expect(0xAC810400, reg(0), 32, true);           // stp q0, q1, [x0], #32 (post-index: the base)
    expect(0x69410440, reg(2) + 8, 8, false);       // ldpsw x0, x1, [x2, #8]
    expect(0x580002C0, kPc + 0x58, 8, false);       // ldr x0, lit (22 words ahead)
    expect(0x885F7C20, reg(1), 4, false, true);     // ldxr w0, [x1]
    expect(0xC8230440, reg(2), 16, true, true);     // stxp w3, x0, x1, [x2]
    expect(0xC8DFFC20, reg(1), 8, false, true);     // ldar x0, [x1]
    expect(0x889FFC20, reg(1), 4, true, true);      // stlr w0, [x1]
}

TEST(Aarch64Insn, SimdStructuresAndDcZva) {
    expect(0x4C40A000, reg(0), 32, false);          // ld1 {v0.16b, v1.16b}, [x0]
    expect(0x0D009000, reg(0), 4, true);            // st1 {v0.s}[1], [x0]
    expect(0x4D60E800, reg(0), 16, false);          // ld4r {v0.4s-v3.4s}, [x0]: four 4-byte elements
    expect(0x0CDF4000, reg(0), 24, false);          // ld3 {v0.8b-v2.8b}, [x0], #24
    const auto unaligned = [](unsigned n) { return n == 0 ? 0x100075ull : reg(n); };
    const MemoryAccess z = decode(0xD50B7420, unaligned);  // dc zva, x0
    EXPECT_EQ(z.address, 0x100040u) << "the 64-byte block holding x0";
    EXPECT_EQ(z.size, 64u);
    EXPECT_TRUE(z.write);
}

TEST(Aarch64Insn, NotAMemoryAccess) {
    EXPECT_FALSE(decode_memory_access(0xF9800000, kPc, reg)) << "prfm pldl1keep, [x0]";
    EXPECT_FALSE(decode_memory_access(0x91000400, kPc, reg)) << "add x0, x0, #1";
    EXPECT_FALSE(decode_memory_access(0x9E6703E0, kPc, reg)) << "fmov d0, xzr";
}

// Arm ARM D1.11 / C4.1: what CPACR_EL1.FPEN and CPTR_ELx.TFP trap.
TEST(Aarch64Insn, FpSimdInstructions) {
    EXPECT_TRUE(is_fp_simd(0x9E6703E0));   // fmov d0, xzr
    EXPECT_TRUE(is_fp_simd(0x4EA11C20));   // mov v0.16b, v1.16b
    EXPECT_TRUE(is_fp_simd(0x3DC00000));   // ldr q0, [x0]
    EXPECT_TRUE(is_fp_simd(0xAC810400));   // stp q0, q1, [x0], #32
    EXPECT_TRUE(is_fp_simd(0x4C40A000));   // ld1 {v0.16b, v1.16b}, [x0]
    EXPECT_TRUE(is_fp_simd(0xD51B4400));   // msr fpcr, x0
    EXPECT_TRUE(is_fp_simd(0xD53B4420));   // mrs x0, fpsr
    EXPECT_FALSE(is_fp_simd(0x91000400));  // add x0, x0, #1
    EXPECT_FALSE(is_fp_simd(0xF94000C7));  // ldr x7, [x6]
    EXPECT_FALSE(is_fp_simd(0xD50342DF));  // msr daifset, #2
}

}  // namespace
}  // namespace stereovp
