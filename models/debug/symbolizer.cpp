#include "models/debug/symbolizer.h"

#include <elfutils/libdw.h>
#include <fcntl.h>
#include <gelf.h>
#include <unistd.h>

#include <algorithm>
#include <cinttypes>
#include <cstdio>

namespace stereovp {

Symbolizer::Symbolizer(const std::string& elf_path) {
    elf_version(EV_CURRENT);
    fd_ = ::open(elf_path.c_str(), O_RDONLY);
    if (fd_ < 0) return;
    elf_ = elf_begin(fd_, ELF_C_READ, nullptr);
    if (!elf_) return;
    read_symbols();
    dwarf_ = dwarf_begin_elf(elf_, DWARF_C_READ, nullptr);
}

Symbolizer::~Symbolizer() {
    if (dwarf_) dwarf_end(dwarf_);
    if (elf_) elf_end(elf_);
    if (fd_ >= 0) ::close(fd_);
}

void Symbolizer::read_symbols() {
    Elf_Scn* scn = nullptr;
    while ((scn = elf_nextscn(elf_, scn)) != nullptr) {
        GElf_Shdr shdr;
        if (!gelf_getshdr(scn, &shdr) || shdr.sh_type != SHT_SYMTAB || shdr.sh_entsize == 0) continue;
        Elf_Data* data = elf_getdata(scn, nullptr);
        if (!data) continue;
        const size_t n = shdr.sh_size / shdr.sh_entsize;
        for (size_t i = 0; i < n; ++i) {
            GElf_Sym sym;
            if (!gelf_getsym(data, static_cast<int>(i), &sym)) continue;
            const int type = GELF_ST_TYPE(sym.st_info);
            if ((type != STT_FUNC && type != STT_OBJECT) || sym.st_shndx == SHN_UNDEF) continue;
            const char* name = elf_strptr(elf_, shdr.sh_link, sym.st_name);
            if (!name || !*name) continue;
            symbols_.push_back({sym.st_value, sym.st_size, name, type == STT_FUNC});
        }
    }
    std::sort(symbols_.begin(), symbols_.end(),
              [](const Symbol& a, const Symbol& b) { return a.address < b.address; });
}

Symbolizer::Location Symbolizer::lookup(uint64_t address) const {
    Location loc;
    // The last function starting at or below the address, if it covers it
    // (assembly labels have size 0: they cover up to the next symbol).
    auto it = std::upper_bound(symbols_.begin(), symbols_.end(), address,
                               [](uint64_t a, const Symbol& s) { return a < s.address; });
    while (it != symbols_.begin()) {
        --it;
        if (!it->function) continue;
        const bool sized_covers = it->size != 0 && address - it->address < it->size;
        const bool label_covers = it->size == 0 && (std::next(it) == symbols_.end() || std::next(it)->address > address);
        if (sized_covers || label_covers) {
            loc.function = it->name;
            loc.offset = address - it->address;
        }
        break;
    }
    if (dwarf_) {
        Dwarf_Die cu;
        if (dwarf_addrdie(dwarf_, address, &cu)) {
            if (Dwarf_Line* line = dwarf_getsrc_die(&cu, address)) {
                int lineno = 0;
                const char* file = dwarf_linesrc(line, nullptr, nullptr);
                if (file && dwarf_lineno(line, &lineno) == 0) {
                    loc.file = file;
                    loc.line = lineno;
                }
            }
        }
    }
    return loc;
}

std::string Symbolizer::describe(uint64_t address) const {
    const Location loc = lookup(address);
    std::string out;
    if (!loc.function.empty()) {
        char off[24];
        std::snprintf(off, sizeof off, "+0x%" PRIx64, loc.offset);
        out = loc.function + (loc.offset ? off : "");
    }
    if (!loc.file.empty()) out += (out.empty() ? "" : " at ") + loc.file + ":" + std::to_string(loc.line);
    return out;
}

std::optional<uint64_t> Symbolizer::symbol_address(const std::string& name) const {
    for (const auto& s : symbols_)
        if (s.name == name) return s.address;
    return std::nullopt;
}

}  // namespace stereovp
