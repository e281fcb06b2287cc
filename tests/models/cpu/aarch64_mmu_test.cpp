// Stage 1 translation (VMSAv8-64, 4 KiB granule) on hand-built tables. The
// expected faults and fault status codes are the Arm ARM's (DDI 0487, D5.2
// "The VMSAv8-64 address translation system", D5.4 memory access control,
// ESR_ELx.ISS DFSC table in D13.2.37), not the model's own output.
#include "models/cpu/aarch64_mmu.h"

#include <gtest/gtest.h>

#include <map>

namespace stereovp {
namespace {

using Fault = MmuResult::Fault;

constexpr uint64_t kTable = 0x3ull, kBlock = 0x1ull, kPage = 0x3ull, kAf = 1ull << 10;
constexpr uint64_t kApReadOnly = 1ull << 7, kApEl0 = 1ull << 6, kXn = 1ull << 54, kPxn = 1ull << 53;
constexpr uint64_t kApTableNoWrite = 1ull << 62;
constexpr uint64_t kTcrEl3 = 32 | (2ull << 16);  // T0SZ 32 (4 GiB: start at level 1), 4 KiB, PS 40 bits
constexpr uint64_t kSctlrM = 1, kSctlrWxn = 1ull << 19;

// Descriptors in a sparse physical memory.
struct Tables {
    std::map<uint64_t, uint64_t> words;
    void set(uint64_t table, unsigned index, uint64_t desc) { words[table + 8 * index] = desc; }
    DescriptorReader reader() const {
        return [this](uint64_t pa, uint64_t& v) {
            const auto it = words.find(pa);
            v = it == words.end() ? 0 : it->second;
            return pa < 0x80000000;  // "RAM" ends at 2 GiB
        };
    }
};

constexpr uint64_t l1 = 0x10000, l2 = 0x11000, l3 = 0x12000;

// L1[0] -> L2; L2[0] 2 MiB block at 0; L2[1] -> L3; L3[5] page at 0x345000; L1[1] 1 GiB block at 1 GiB.
Tables standard() {
    Tables t;
    t.set(l1, 0, l2 | kTable);
    t.set(l1, 1, 0x40000000 | kBlock | kAf);
    t.set(l2, 0, 0x0 | kBlock | kAf);
    t.set(l2, 1, l3 | kTable);
    t.set(l3, 5, 0x345000 | kPage | kAf);
    return t;
}

TranslationRegime el3(uint64_t sctlr = kSctlrM) { return {3, sctlr, kTcrEl3, l1, 0}; }

MmuResult walk(const Tables& t, const TranslationRegime& r, uint64_t va, MmuAccess a = MmuAccess::read,
               bool el0 = false) {
    return translate_stage1(r, va, a, el0, t.reader());
}

TEST(Aarch64Mmu, TranslationOffIsIdentity) {
    Tables t;
    const MmuResult r = walk(t, el3(0), 0x1234567);
    EXPECT_EQ(r.fault, Fault::none);
    EXPECT_EQ(r.physical, 0x1234567u);
}

// D5.2: with T0SZ = 32 and 4 KiB granules the walk starts at level 1 (1 GiB
// entries); a 2 MiB block at level 2 and a 4 KiB page at level 3.
TEST(Aarch64Mmu, BlocksAndPagesAtEachLevel) {
    const Tables t = standard();
    MmuResult r = walk(t, el3(), 0x40001234);
    EXPECT_EQ(r.fault, Fault::none);
    EXPECT_EQ(r.level, 1u);
    EXPECT_EQ(r.physical, 0x40001234u);
    r = walk(t, el3(), 0x1FFFFF);
    EXPECT_EQ(r.level, 2u);
    EXPECT_EQ(r.physical, 0x1FFFFFu);
    r = walk(t, el3(), 0x205ABC);  // L2[1] -> L3[5]
    EXPECT_EQ(r.fault, Fault::none);
    EXPECT_EQ(r.level, 3u);
    EXPECT_EQ(r.physical, 0x345ABCu) << "a page maps anywhere";
}

// DFSC: translation fault at level n is 0b0001nn; an address beyond
// 2^(64 - T0SZ) faults at level 0.
TEST(Aarch64Mmu, TranslationFaultsNameTheirLevel) {
    const Tables t = standard();
    MmuResult r = walk(t, el3(), 0x80000000);  // L1[2] invalid
    EXPECT_EQ(r.fault, Fault::translation);
    EXPECT_EQ(r.level, 1u);
    EXPECT_EQ(r.status_code(), 0x05u);
    r = walk(t, el3(), 0x00400000);  // L2[2] invalid
    EXPECT_EQ(r.status_code(), 0x06u);
    r = walk(t, el3(), 0x00204000);  // L3[4] invalid
    EXPECT_EQ(r.status_code(), 0x07u);
    r = walk(t, el3(), 0x100000000ull);
    EXPECT_EQ(r.status_code(), 0x04u) << "outside the 4 GiB range";
    Tables bad = standard();
    bad.set(l3, 6, 0x346000 | kBlock | kAf);  // 0b01 at level 3 is reserved
    EXPECT_EQ(walk(bad, el3(), 0x206000).status_code(), 0x07u);
}

// D5.4.4 / DFSC 0b0010nn: Armv8.0 has no hardware Access flag update.
TEST(Aarch64Mmu, AccessFlagFault) {
    Tables t = standard();
    t.set(l2, 3, 0x600000 | kBlock);  // AF = 0
    const MmuResult r = walk(t, el3(), 0x600010);
    EXPECT_EQ(r.fault, Fault::access_flag);
    EXPECT_EQ(r.status_code(), 0x0Au);
}

// D5.4: at EL3, AP[2] = 1 is read-only, XN forbids execution, WXN makes
// writable memory execute-never, APTable[1] removes write access below it.
// DFSC permission fault at level n is 0b0011nn.
TEST(Aarch64Mmu, El3Permissions) {
    Tables t = standard();
    t.set(l2, 3, 0x600000 | kBlock | kAf | kApReadOnly);
    t.set(l2, 4, 0x800000 | kBlock | kAf | kXn);
    EXPECT_EQ(walk(t, el3(), 0x600000, MmuAccess::read).fault, Fault::none);
    MmuResult r = walk(t, el3(), 0x600000, MmuAccess::write);
    EXPECT_EQ(r.fault, Fault::permission);
    EXPECT_EQ(r.status_code(), 0x0Eu);
    EXPECT_EQ(walk(t, el3(), 0x600000, MmuAccess::fetch).fault, Fault::none) << "read-only code runs";
    EXPECT_EQ(walk(t, el3(), 0x800000, MmuAccess::fetch).status_code(), 0x0Eu);
    EXPECT_EQ(walk(t, el3(), 0x800000, MmuAccess::write).fault, Fault::none);
    EXPECT_EQ(walk(t, el3(kSctlrM | kSctlrWxn), 0x0, MmuAccess::fetch).fault, Fault::permission) << "WXN";
    t.set(l1, 0, l2 | kTable | kApTableNoWrite);
    r = walk(t, el3(), 0x100, MmuAccess::write);
    EXPECT_EQ(r.fault, Fault::permission);
    EXPECT_EQ(r.level, 2u) << "reported at the leaf";
}

// D5.2.3: the EL1&0 regime splits the VA space: top bits 0 use TTBR0, all 1
// TTBR1 (T1SZ), anything else faults at level 0; EPD1 disables TTBR1 walks.
// D5.4.1: AP[2:1] = 00 is EL1-only, 01 EL1 and EL0 read/write (and then never
// executable at EL1), 1x read-only.
TEST(Aarch64Mmu, El1RangesAndEl0Permissions) {
    Tables t = standard();
    constexpr uint64_t l1_hi = 0x20000;
    t.set(l1_hi, 3, 0x40000000 | kBlock | kAf | kApEl0);  // top GiB of the upper range
    t.set(l2, 3, 0x600000 | kBlock | kAf | kApEl0);
    t.set(l2, 4, 0x800000 | kBlock | kAf | kPxn);
    const uint64_t tcr = 32 | (32ull << 16) | (2ull << 30) | (2ull << 32);  // T0SZ = T1SZ = 32, TG1 4 KiB
    TranslationRegime el1{1, kSctlrM, tcr, l1, l1_hi};
    MmuResult r = walk(t, el1, 0xFFFFFFFFC0000010ull);
    EXPECT_EQ(r.fault, Fault::none);
    EXPECT_EQ(r.physical, 0x40000010u);
    EXPECT_EQ(walk(t, el1, 0x0000100000000000ull).status_code(), 0x04u) << "between the ranges";
    el1.tcr |= 1ull << 23;  // EPD1
    EXPECT_EQ(walk(t, el1, 0xFFFFFFFFC0000010ull).status_code(), 0x04u);
    el1.tcr &= ~(1ull << 23);

    EXPECT_EQ(walk(t, el1, 0x100, MmuAccess::read, true).fault, Fault::permission) << "AP 00: no EL0 access";
    EXPECT_EQ(walk(t, el1, 0x100, MmuAccess::read, false).fault, Fault::none);
    EXPECT_EQ(walk(t, el1, 0x600000, MmuAccess::write, true).fault, Fault::none) << "AP 01";
    EXPECT_EQ(walk(t, el1, 0x600000, MmuAccess::fetch, true).fault, Fault::none);
    EXPECT_EQ(walk(t, el1, 0x600000, MmuAccess::fetch, false).fault, Fault::permission) << "EL0-writable is PXN";
    EXPECT_EQ(walk(t, el1, 0x800000, MmuAccess::fetch, false).fault, Fault::permission) << "PXN";
    EXPECT_EQ(walk(t, el1, 0x800000, MmuAccess::fetch, true).fault, Fault::permission) << "AP 00 at EL0";
}

// DFSC 0b0000nn: an output address wider than TCR.PS; 0b0101nn: the walk's
// own read got an external abort; other granules are not modelled.
TEST(Aarch64Mmu, AddressSizeWalkAbortAndGranule) {
    Tables t = standard();
    t.set(l2, 3, (1ull << 40) | kBlock | kAf);
    EXPECT_EQ(walk(t, el3(), 0x600000).status_code(), 0x02u);
    t.set(l2, 5, 0x90000000 | kTable);  // next table outside "RAM"
    EXPECT_EQ(walk(t, el3(), 0xA00000).status_code(), 0x17u);
    TranslationRegime r = el3();
    r.tcr |= 2ull << 14;  // TG0 = 16 KiB
    EXPECT_EQ(walk(t, r, 0).fault, Fault::unsupported);
}

}  // namespace
}  // namespace stereovp
