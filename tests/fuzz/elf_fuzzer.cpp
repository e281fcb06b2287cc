// The ELF loader on arbitrary bytes: a parsed image or an ElfError, nothing
// else, and what it returns holds together.
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "models/cpu/elf_image.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
    const std::vector<uint8_t> file(data, data + size);
    stereovp::ElfImage img;
    try {
        img = stereovp::ElfImage::parse(file, "fuzz.elf");
    } catch (const stereovp::ElfError&) {
        return 0;
    }
    if (img.segments.empty()) std::abort();
    for (const auto& s : img.segments) {
        // File bytes within the segment, and the segment within the address space.
        if (s.bytes.size() > s.memory_size || s.bytes.size() > size || s.memory_size == 0) std::abort();
        if (s.memory_size - 1 > ~uint64_t{0} - s.address) std::abort();
    }
    return 0;
}
