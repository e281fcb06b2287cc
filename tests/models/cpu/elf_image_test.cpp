#include "models/cpu/elf_image.h"

#include <gtest/gtest.h>

#include <cstring>

namespace stereovp {
namespace {

// A minimal ELF64 AArch64 executable with one PT_LOAD segment, built field by
// field from the ELF specification.
std::vector<uint8_t> make_elf(uint16_t machine = 183, uint8_t cls = 2, uint64_t paddr = 0x1000) {
    std::vector<uint8_t> f(64 + 56 + 8, 0);
    std::memcpy(f.data(), "\x7f" "ELF", 4);
    f[4] = cls;
    f[5] = 1;
    f[6] = 1;
    auto put16 = [&](size_t o, uint16_t v) { std::memcpy(&f[o], &v, 2); };
    auto put32 = [&](size_t o, uint32_t v) { std::memcpy(&f[o], &v, 4); };
    auto put64 = [&](size_t o, uint64_t v) { std::memcpy(&f[o], &v, 8); };
    put16(16, 2);
    put16(18, machine);
    put64(24, paddr);  // entry
    put64(32, 64);     // phoff
    put16(54, 56);
    put16(56, 1);
    put32(64, 1);        // PT_LOAD
    put32(68, 5);        // R+X
    put64(72, 120);      // offset
    put64(88, paddr);    // paddr
    put64(96, 8);        // filesz
    put64(104, 16);      // memsz
    put64(120, 0x1122334455667788ull);
    return f;
}

TEST(ElfImage, ParsesSegmentsAndEntry) {
    ElfImage img = ElfImage::parse(make_elf(), "fw.elf");
    EXPECT_EQ(img.entry, 0x1000u);
    ASSERT_EQ(img.segments.size(), 1u);
    EXPECT_EQ(img.segments[0].address, 0x1000u);
    EXPECT_EQ(img.segments[0].memory_size, 16u);
    EXPECT_EQ(img.segments[0].bytes.size(), 8u);
    EXPECT_TRUE(img.segments[0].executable);
}

void expect_error(const std::vector<uint8_t>& f, const std::string& text) {
    try {
        ElfImage::parse(f, "fw.elf");
        FAIL() << "no error for " << text;
    } catch (const ElfError& e) {
        EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
        EXPECT_EQ(std::string(e.what()).rfind("fw.elf: ", 0), 0u) << "names the file";
    }
}

TEST(ElfImage, RejectsNonElf) { expect_error(std::vector<uint8_t>(100, 'x'), "not an ELF file"); }
TEST(ElfImage, RejectsElf32) { expect_error(make_elf(183, 1), "not a 64-bit ELF"); }
TEST(ElfImage, RejectsWrongMachine) { expect_error(make_elf(62), "wrong machine 62 (expected EM_AARCH64 = 183)"); }
TEST(ElfImage, RejectsTruncatedSegment) {
    auto f = make_elf();
    f.resize(124);
    expect_error(f, "segment 0 truncated");
}
TEST(ElfImage, ProgramHeaderOffsetNear2To64DoesNotWrapTheCheck) {
    auto f = make_elf();
    const uint64_t phoff = ~uint64_t{0} - 0x3F;  // phoff + 56 wraps to a small number
    std::memcpy(&f[32], &phoff, 8);
    expect_error(f, "program headers truncated");
}
TEST(ElfImage, RejectsASegmentThatWrapsTheAddressSpace) {
    auto f = make_elf(183, 2, 0xFFFFFFFFFFFFFFF8ull);  // 16 bytes of memory from 2^64 - 8
    expect_error(f, "segment 0 wraps past the end of the address space");
}
std::string load_error(const std::string& path) {
    try {
        ElfImage::load(path);
    } catch (const ElfError& e) {
        return e.what();
    }
    return "";
}
TEST(ElfImage, ADirectoryOrADeviceIsNoFirmwareFile) {
    EXPECT_EQ(load_error("/"), "/: is a directory");
    EXPECT_EQ(load_error("/dev/zero"), "/dev/zero: is not a regular file");
}
TEST(ElfImage, MissingFile) {
    EXPECT_THROW(ElfImage::load("/nonexistent/fw.elf"), ElfError);
}

}  // namespace
}  // namespace stereovp
