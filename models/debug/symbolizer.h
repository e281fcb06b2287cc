#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

struct Elf;
struct Dwarf;

namespace stereovp {

/// @brief Addresses of a firmware ELF as function+offset and file:line.
///
/// Function names come from the ELF symbol table, file:line from its DWARF
/// line table (elfutils libdw) when the firmware was built with -g. An ELF
/// without either gives empty answers, never an error.
class Symbolizer {
public:
    struct Location {
        std::string function;  ///< empty when no function symbol covers the address
        uint64_t offset = 0;   ///< address - function start
        std::string file;      ///< empty without DWARF line info
        int line = 0;
    };

    explicit Symbolizer(const std::string& elf_path);
    ~Symbolizer();
    Symbolizer(const Symbolizer&) = delete;
    Symbolizer& operator=(const Symbolizer&) = delete;

    Location lookup(uint64_t address) const;
    /// "main+0x14 at sw/apps/hello/main.c:12", "main+0x14", or "" when nothing is known.
    std::string describe(uint64_t address) const;
    /// Start address of a function or object symbol.
    std::optional<uint64_t> symbol_address(const std::string& name) const;
    bool has_line_info() const { return dwarf_ != nullptr; }

private:
    struct Symbol {
        uint64_t address;
        uint64_t size;
        std::string name;
        bool function;
    };
    void read_symbols();

    int fd_ = -1;
    ::Elf* elf_ = nullptr;
    ::Dwarf* dwarf_ = nullptr;
    std::vector<Symbol> symbols_;  // sorted by address
};

}  // namespace stereovp
