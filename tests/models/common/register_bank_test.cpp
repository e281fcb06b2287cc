#include "models/common/register_bank.h"

#include <gtest/gtest.h>

#include <vector>

namespace stereovp {
namespace {

// A hand-written table with one register per access mode; expected values
// follow from the mode definitions, bit by bit.
const RegisterSpec kSpecs[] = {
    // name, offset, count, stride, reset, rw, w1c, w1s, tow, wo, rc, hw_first
    {"RW", 0x00, 1, 4, 0x00000012, 0x000000FF, 0, 0, 0, 0, 0, 0},
    {"RO", 0x04, 1, 4, 0xCAFEF00D, 0, 0, 0, 0, 0, 0, 0xFFFFFFFF},
    {"W1C", 0x08, 1, 4, 0x0000000F, 0, 0x0000000F, 0, 0, 0, 0, 0x0000000F},
    {"TOW", 0x0C, 1, 4, 0x00000001, 0, 0, 0, 0x3, 0, 0, 0x3},
    {"ARR", 0x100, 4, 4, 0, 0xFFFFFFFF, 0, 0, 0, 0, 0, 0},
    {"WO", 0x200, 1, 4, 0, 0, 0, 0, 0, 0xFFFFFFFF, 0, 0},
    {"RC", 0x204, 1, 4, 0x2, 0, 0, 0, 0, 0, 0x2, 0x2},
    {"SET", 0x208, 1, 4, 0x0, 0, 0, 0xF0, 0, 0, 0, 0x30},   // bits 5:4 hardware first, 7:6 software first
    // Every mode in one register, each in a hardware-first and a software-first
    // nibble: rw 7:0, w1c 15:8, w1s 23:16, tow 31:24; bits 3:0 of each byte hw first.
    {"MIX", 0x300, 1, 4, 0x0, 0x000000FF, 0x0000FF00, 0x00FF0000, 0xFF000000, 0, 0, 0x0F0F0F0F},
};

uint32_t read32(RegisterBank& b, uint64_t off) {
    uint8_t d[4];
    EXPECT_EQ(b.read(off, d, 4), RegisterBank::Status::ok);
    return d[0] | d[1] << 8 | d[2] << 16 | uint32_t(d[3]) << 24;
}
void write32(RegisterBank& b, uint64_t off, uint32_t v) {
    uint8_t d[4] = {uint8_t(v), uint8_t(v >> 8), uint8_t(v >> 16), uint8_t(v >> 24)};
    EXPECT_EQ(b.write(off, d, 4), RegisterBank::Status::ok);
}

TEST(RegisterBank, ResetValues) {
    RegisterBank b("t", kSpecs);
    EXPECT_EQ(read32(b, 0x00), 0x12u);
    EXPECT_EQ(read32(b, 0x04), 0xCAFEF00Du);
    EXPECT_EQ(read32(b, 0x08), 0xFu);
}

TEST(RegisterBank, AccessModes) {
    RegisterBank b("t", kSpecs);
    write32(b, 0x00, 0xFFFFFFAB);
    EXPECT_EQ(read32(b, 0x00), 0xABu) << "only rw bits store";
    write32(b, 0x04, 0);
    EXPECT_EQ(read32(b, 0x04), 0xCAFEF00Du) << "ro ignores writes";
    write32(b, 0x08, 0x5);
    EXPECT_EQ(read32(b, 0x08), 0xAu) << "w1c clears written ones";
    write32(b, 0x0C, 0x3);
    EXPECT_EQ(read32(b, 0x0C), 0x2u) << "tow toggles";
    write32(b, 0x200, 0x1234);
    EXPECT_EQ(read32(b, 0x200), 0u) << "wo reads as zero";
    EXPECT_EQ(b.get(0x200), 0x1234u) << "but the device sees the value";
    EXPECT_EQ(read32(b, 0x204), 0x2u);
    EXPECT_EQ(read32(b, 0x204), 0u) << "rc clears on read";
    write32(b, 0x208, 0x30);
    write32(b, 0x208, 0x0);
    EXPECT_EQ(read32(b, 0x208), 0x30u) << "w1s sets, zeros do nothing";
}

TEST(RegisterBank, ArraysAndByteLanes) {
    RegisterBank b("t", kSpecs);
    write32(b, 0x10C, 0x11223344);
    EXPECT_EQ(b.get(0x100, 3), 0x11223344u);
    uint8_t byte = 0xAA;
    EXPECT_EQ(b.write(0x10D, &byte, 1), RegisterBank::Status::ok);
    EXPECT_EQ(b.get(0x100, 3), 0x1122AA44u) << "a byte write touches one lane";
    uint8_t half[2];
    EXPECT_EQ(b.read(0x10E, half, 2), RegisterBank::Status::ok);
    EXPECT_EQ(half[0], 0x22);
    EXPECT_EQ(half[1], 0x11);
}

TEST(RegisterBank, Errors) {
    RegisterBank b("t", kSpecs);
    uint8_t d[8] = {};
    EXPECT_EQ(b.read(0x10, d, 4), RegisterBank::Status::unmapped);
    EXPECT_EQ(b.write(0x110, d, 4), RegisterBank::Status::unmapped) << "past the array";
    EXPECT_EQ(b.read(0x04, d, 8), RegisterBank::Status::bad_size) << "a doubleword must be 8-byte aligned";
    EXPECT_EQ(b.read(0x01, d, 2), RegisterBank::Status::bad_size) << "misaligned halfword";
    EXPECT_EQ(b.read(0x00, d, 3), RegisterBank::Status::bad_size);
    EXPECT_EQ(b.write(0x208, d, 8), RegisterBank::Status::unmapped) << "SET is at 0x208, nothing at 0x20C";
}

// A 64-bit store (the ZynqMP BSP writes RVBARADDR0L/H with one STR Xn) reaches
// a 32-bit register slave as two word writes, low word first.
TEST(RegisterBank, DoublewordIsTwoWordsLowFirst) {
    RegisterBank b("t", kSpecs);
    std::vector<uint32_t> order;
    b.on_write(0x100, [&](uint32_t index, uint32_t, uint32_t) { order.push_back(index); });
    const uint8_t d[8] = {0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x07, 0x08};
    EXPECT_EQ(b.write(0x108, d, 8), RegisterBank::Status::ok);
    EXPECT_EQ(b.get(0x100, 2), 0x04030201u);
    EXPECT_EQ(b.get(0x100, 3), 0x08070605u);
    ASSERT_EQ(order.size(), 2u);
    EXPECT_EQ(order[0], 2u);
    EXPECT_EQ(order[1], 3u);
    uint8_t r[8] = {};
    EXPECT_EQ(b.read(0x108, r, 8), RegisterBank::Status::ok);
    EXPECT_EQ(std::vector<uint8_t>(r, r + 8), std::vector<uint8_t>(d, d + 8));
}

// Reserved offsets of a RAZ/WI window answer OKAY: reads give 0 (also over
// stale buffer contents), writes change no register.
TEST(RegisterBank, ReservedOffsetsRazWi) {
    RegisterBank b("t", kSpecs, ReservedOffsets::raz_wi);
    uint8_t d[4] = {0xAA, 0xBB, 0xCC, 0xDD};
    EXPECT_EQ(b.read(0x10, d, 4), RegisterBank::Status::ok);
    EXPECT_EQ(d[0] | d[1] | d[2] | d[3], 0);
    const uint8_t ones[4] = {0xFF, 0xFF, 0xFF, 0xFF};
    EXPECT_EQ(b.write(0x110, ones, 4), RegisterBank::Status::ok);
    EXPECT_EQ(b.write(0x111, ones, 1), RegisterBank::Status::ok) << "byte lanes of a reserved word";
    EXPECT_EQ(read32(b, 0x00), 0x12u);
    for (uint32_t i = 0; i < 4; ++i) EXPECT_EQ(b.get(0x100, i), 0u);
    EXPECT_EQ(b.read(0x12, d, 4), RegisterBank::Status::bad_size) << "sizes are still checked";
}

TEST(RegisterBank, HooksSeeOldAndWritten) {
    RegisterBank b("t", kSpecs);
    uint32_t seen_old = 0, seen_written = 0;
    b.on_write(0x00, [&](uint32_t, uint32_t old, uint32_t written) {
        seen_old = old;
        seen_written = written;
    });
    write32(b, 0x00, 0x77);
    EXPECT_EQ(seen_old, 0x12u);
    EXPECT_EQ(seen_written, 0x77u);
}

uint32_t peek32(RegisterBank& b, uint64_t off) {
    uint8_t d[4];
    EXPECT_EQ(b.peek(off, d, 4), RegisterBank::Status::ok);
    return d[0] | d[1] << 8 | d[2] << 16 | uint32_t(d[3]) << 24;
}

TEST(RegisterBank, APeekReturnsWhatAReadWouldWithoutItsSideEffects) {
    RegisterBank b("t", kSpecs);
    int pops = 0, views = 0;
    b.on_read(0x00, [&](uint32_t) { ++pops; });
    b.on_read_view(0x04, [&](uint32_t) { ++views; });
    EXPECT_EQ(peek32(b, 0x204), 0x2u);
    EXPECT_EQ(peek32(b, 0x204), 0x2u) << "an rc bit survives a peek";
    EXPECT_EQ(read32(b, 0x204), 0x2u) << "and the bus read still sees it";
    EXPECT_EQ(peek32(b, 0x00), 0x12u);
    EXPECT_EQ(pops, 0) << "a read hook with a side effect does not run";
    EXPECT_EQ(peek32(b, 0x04), 0xCAFEF00Du);
    EXPECT_EQ(views, 1) << "a view hook computes the value and runs";
    write32(b, 0x200, 0x1234);
    EXPECT_EQ(peek32(b, 0x200), 0u) << "write-only bits read as zero, as on the bus";
    uint8_t byte = 0;
    EXPECT_EQ(b.peek(0x05, &byte, 1), RegisterBank::Status::ok);
    EXPECT_EQ(byte, 0xF0u) << "byte lanes as a bus read";
    EXPECT_EQ(b.peek(0x40, &byte, 1), RegisterBank::Status::unmapped);
    EXPECT_EQ(b.peek(0x01, &byte, 4), RegisterBank::Status::bad_size);
}

// Same-instant precedence. Each case is one instant of the bank's time source;
// `next()` moves it on. Hardware-first bits end as the generated RTL ends a
// clock cycle (gen/templates/axil_regs.v.j2), hardware(bus(v)), whichever
// call comes first; software-first bits change in call order.
class SameInstant : public ::testing::Test {
protected:
    SameInstant() { b.set_instant_source([this] { return instant; }); }
    void next() { ++instant; }
    uint64_t instant = 0;
    RegisterBank b{"t", kSpecs};
};

TEST_F(SameInstant, AnInterruptBitSetWhileSoftwareTogglesItStaysSet) {
    EXPECT_EQ(b.get(0x0C), 0x1u);        // ISR-like tow, bit 0 pending
    next();
    write32(b, 0x0C, 0x1);               // software acknowledges it ...
    b.set_bits(0x0C, 0x1);               // ... as hardware raises it again
    EXPECT_EQ(b.get(0x0C), 0x1u);
    next();
    b.set_bits(0x0C, 0x1);               // the other call order
    write32(b, 0x0C, 0x1);
    EXPECT_EQ(b.get(0x0C), 0x1u);
    next();
    write32(b, 0x0C, 0x1);               // a toggle at an instant of its own clears it
    EXPECT_EQ(b.get(0x0C), 0x0u);
}

TEST_F(SameInstant, AWriteOneToClearDoesNotClearAnEventOfTheSameInstant) {
    write32(b, 0x08, 0xF);
    next();
    b.set_bits(0x08, 0x4);
    write32(b, 0x08, 0x4);
    EXPECT_EQ(b.get(0x08), 0x4u);
    next();
    b.clear_bits(0x08, 0x4);             // a hardware clear stands over a write too
    write32(b, 0x08, 0x0);
    EXPECT_EQ(b.get(0x08), 0x0u);
}

TEST_F(SameInstant, SoftwareFirstBitsChangeInCallOrder) {
    b.clear_bits(0x00, 0x01);            // rw, software first: like AP_START, cleared at ap_ready ...
    write32(b, 0x00, 0x01);              // ... as software writes it: the write stands
    EXPECT_EQ(b.get(0x00), 0x01u);
    next();
    write32(b, 0x00, 0x00);              // a write, then hardware's zero-time reaction to it
    b.set_bits(0x00, 0x01);
    EXPECT_EQ(b.get(0x00), 0x01u);
}

TEST_F(SameInstant, AClearOnReadSeesEveryEventOnce) {
    EXPECT_EQ(read32(b, 0x204), 0x2u);
    next();
    EXPECT_EQ(read32(b, 0x204), 0x0u);   // the read, then AP_DONE-like set at the same instant:
    b.set_bits(0x204, 0x2);
    next();
    EXPECT_EQ(read32(b, 0x204), 0x2u) << "the next read sees it";
    next();
    b.set_bits(0x204, 0x2);              // set, then read at the same instant: this read sees it
    EXPECT_EQ(read32(b, 0x204), 0x2u);
    EXPECT_EQ(b.get(0x204), 0x0u) << "and only this one";
}

TEST_F(SameInstant, PrecedenceIsPerField) {
    b.set_bits(0x208, 0xF0);
    next();
    b.clear_bits(0x208, 0xF0);           // hardware clears all four, software sets all four (w1s)
    write32(b, 0x208, 0xF0);
    EXPECT_EQ(b.get(0x208), 0xC0u) << "bits 5:4 take the hardware clear, 7:6 the bus set";
}

// Bit by bit, one mode at a time: hardware-first bits as the RTL ends a cycle,
// software-first bits in call order.
uint32_t expected_next(uint32_t v, uint32_t data, uint32_t set, uint32_t clr, bool hw_call_first) {
    uint32_t out = 0;
    for (unsigned bit = 0; bit < 32; ++bit) {
        const bool x = v >> bit & 1, d = data >> bit & 1, s = set >> bit & 1, c = clr >> bit & 1;
        const unsigned mode = bit / 8;   // rw, w1c, w1s, tow
        auto bus = [&](bool y) { return mode == 0 ? d : mode == 1 ? (y && !d) : mode == 2 ? (y || d) : (y != d); };
        auto hw = [&](bool y) { return s || (y && !c); };
        const bool hw_first = (bit % 8) < 4;
        out |= uint32_t(hw_first || !hw_call_first ? hw(bus(x)) : bus(hw(x))) << bit;
    }
    return out;
}

TEST_F(SameInstant, EveryModeInEitherCallOrder) {
    // Per nibble: a start value, bus data and a hardware set and clear (set
    // wins over clear in one call, as hw_set | (v & ~hw_clr) does).
    const uint32_t starts[] = {0x00000000, 0xFFFFFFFF, 0x5A5A5A5A, 0xC3C3C3C3};
    const uint32_t datas[] = {0x00000000, 0xFFFFFFFF, 0x33333333, 0x0F0F0F0F};
    const uint32_t hws[][2] = {{0xFFFFFFFF, 0}, {0, 0xFFFFFFFF}, {0x11111111, 0x22222222}, {0x66666666, 0x0}};
    unsigned checked = 0;
    for (uint32_t start : starts)
        for (uint32_t data : datas)
            for (const auto& h : hws)
                for (bool hw_call_first : {true, false}) {
                    next();
                    b.set(0x300, start);
                    next();
                    if (hw_call_first) {
                        b.clear_bits(0x300, h[1]);
                        b.set_bits(0x300, h[0]);
                    }
                    write32(b, 0x300, data);
                    if (!hw_call_first) {
                        b.clear_bits(0x300, h[1]);
                        b.set_bits(0x300, h[0]);
                    }
                    EXPECT_EQ(b.get(0x300), expected_next(start, data, h[0], h[1], hw_call_first))
                        << std::hex << "start " << start << " data " << data << " set " << h[0] << " clr " << h[1]
                        << (hw_call_first ? " hardware call first" : " bus call first");
                    ++checked;
                }
    EXPECT_EQ(checked, 4u * 4u * 4u * 2u);
}

TEST(RegisterBank, WithoutATimeSourceEveryCallIsAnInstantOfItsOwn) {
    RegisterBank b("t", kSpecs);
    b.set_bits(0x0C, 0x2);
    write32(b, 0x0C, 0x2);
    EXPECT_EQ(b.get(0x0C) & 0x2, 0u);
}

}  // namespace
}  // namespace stereovp
