#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace stereovp {

/// @brief Thrown for a file that is not a loadable AArch64 executable.
class ElfError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// @brief The PT_LOAD segments and entry point of an AArch64 ELF64 executable.
struct ElfImage {
    struct Segment {
        uint64_t address;           ///< physical load address (p_paddr)
        uint64_t memory_size;       ///< bytes in memory; beyond the file bytes is zero
        bool executable;
        std::vector<uint8_t> bytes;  ///< file contents (p_filesz bytes)
    };
    uint64_t entry = 0;
    std::vector<Segment> segments;
    std::string path;  ///< file it was loaded from (symbols, debug info); empty when parsed from memory
    /// SOC_CONFIG_SHA256 of the soc.h it was built against (note section
    /// .note.stereovp.config); empty for an ELF without one.
    std::string config_sha256;

    /// Parses `path`; throws ElfError naming the file and what is wrong.
    static ElfImage load(const std::string& path);
    static ElfImage parse(const std::vector<uint8_t>& file, const std::string& name);
};

}  // namespace stereovp
