#include "models/cpu/elf_image.h"

#include <cstring>

#include "models/common/input_file.h"

namespace stereovp {
namespace {

constexpr uint16_t kMachineAArch64 = 183;
constexpr uint16_t kTypeExec = 2;
constexpr uint32_t kPtLoad = 1;
constexpr uint32_t kPfExecute = 1;
constexpr uint64_t kMaxFileSize = uint64_t{1} << 30;  // far beyond any bare-metal firmware

template <typename T>
T read_le(const std::vector<uint8_t>& f, uint64_t off) {
    T v{};
    std::memcpy(&v, f.data() + off, sizeof(T));  // host is little-endian x86_64, like the ELF
    return v;
}

// [off, off + len) inside a buffer of `size` bytes, without the sum wrapping
// (offsets come from the file and may be anything).
bool fits(uint64_t off, uint64_t len, uint64_t size) { return off <= size && len <= size - off; }

// The desc of note section .note.stereovp.config, if present and well formed.
std::string config_note(const std::vector<uint8_t>& f) {
    const uint64_t shoff = read_le<uint64_t>(f, 0x28);
    const uint16_t shentsize = read_le<uint16_t>(f, 0x3A), shnum = read_le<uint16_t>(f, 0x3C),
                   shstrndx = read_le<uint16_t>(f, 0x3E);
    if (shoff == 0 || shentsize < 64 || shstrndx >= shnum || !fits(shoff, uint64_t{shnum} * shentsize, f.size())) return "";
    auto section = [&](uint16_t i, uint64_t field) { return shoff + uint64_t{i} * shentsize + field; };
    const uint64_t strtab = read_le<uint64_t>(f, section(shstrndx, 0x18));
    const std::string wanted = ".note.stereovp.config";
    for (uint16_t i = 0; i < shnum; ++i) {
        const uint32_t name_off = read_le<uint32_t>(f, section(i, 0));
        if (!fits(strtab, name_off, f.size())) continue;
        const uint64_t name = strtab + name_off;
        if (!fits(name, wanted.size() + 1, f.size()) || std::memcmp(f.data() + name, wanted.c_str(), wanted.size() + 1) != 0)
            continue;
        const uint64_t off = read_le<uint64_t>(f, section(i, 0x18)), size = read_le<uint64_t>(f, section(i, 0x20));
        if (size < 12 || !fits(off, size, f.size())) return "";
        const uint32_t namesz = read_le<uint32_t>(f, off), descsz = read_le<uint32_t>(f, off + 4);
        const uint64_t desc = off + 12 + ((namesz + 3u) & ~3u);
        if (!fits(desc, descsz, off + size)) return "";
        return std::string(reinterpret_cast<const char*>(f.data() + desc), descsz);
    }
    return "";
}

}  // namespace

ElfImage ElfImage::load(const std::string& path) {
    try {
        ElfImage img = parse(read_input_file(path, kMaxFileSize), path);
        img.path = path;
        return img;
    } catch (const InputFileError& e) {
        throw ElfError(path + ": " + e.what());
    }
}

ElfImage ElfImage::parse(const std::vector<uint8_t>& f, const std::string& name) {
    auto fail = [&](const std::string& why) { return ElfError(name + ": " + why); };
    if (f.size() < 64 || std::memcmp(f.data(), "\x7f" "ELF", 4) != 0) throw fail("not an ELF file (bad magic)");
    if (f[4] != 2) throw fail("not a 64-bit ELF (EI_CLASS " + std::to_string(f[4]) + "); AArch64 firmware is ELF64");
    if (f[5] != 1) throw fail("not a little-endian ELF");
    const uint16_t type = read_le<uint16_t>(f, 16);
    const uint16_t machine = read_le<uint16_t>(f, 18);
    if (machine != kMachineAArch64)
        throw fail("wrong machine " + std::to_string(machine) + " (expected EM_AARCH64 = 183)");
    if (type != kTypeExec) throw fail("not an executable (e_type " + std::to_string(type) + ", expected ET_EXEC)");

    ElfImage img;
    img.entry = read_le<uint64_t>(f, 24);
    const uint64_t phoff = read_le<uint64_t>(f, 32);
    const uint16_t phentsize = read_le<uint16_t>(f, 54);
    const uint16_t phnum = read_le<uint16_t>(f, 56);
    // Subtract rather than add: e_phoff near 2^64 must not wrap past the check.
    const uint64_t table = uint64_t{phnum} * phentsize;
    if (phentsize < 56 || phoff > f.size() || table > f.size() - phoff) throw fail("program headers truncated");
    for (uint16_t i = 0; i < phnum; ++i) {
        const uint64_t ph = phoff + uint64_t{i} * phentsize;
        if (read_le<uint32_t>(f, ph) != kPtLoad) continue;
        const uint32_t flags = read_le<uint32_t>(f, ph + 4);
        const uint64_t offset = read_le<uint64_t>(f, ph + 8);
        const uint64_t paddr = read_le<uint64_t>(f, ph + 24);
        const uint64_t filesz = read_le<uint64_t>(f, ph + 32);
        const uint64_t memsz = read_le<uint64_t>(f, ph + 40);
        if (offset > f.size() || filesz > f.size() - offset) throw fail("segment " + std::to_string(i) + " truncated");
        if (filesz > memsz) throw fail("segment " + std::to_string(i) + " has p_filesz > p_memsz");
        if (memsz == 0) continue;
        if (memsz - 1 > ~uint64_t{0} - paddr)
            throw fail("segment " + std::to_string(i) + " wraps past the end of the address space");
        Segment s{paddr, memsz, (flags & kPfExecute) != 0,
                  std::vector<uint8_t>(f.begin() + static_cast<long>(offset),
                                       f.begin() + static_cast<long>(offset + filesz))};
        img.segments.push_back(std::move(s));
    }
    if (img.segments.empty()) throw fail("no PT_LOAD segments");
    img.config_sha256 = config_note(f);
    return img;
}

}  // namespace stereovp
