// VMSAv8-64 stage 1 translation with the 4 KiB granule (Arm ARM D5.2 - D5.4),
// as the architecture defines it, so the VP can say which fault a firmware
// access took; Unicorn's own MMU decides whether it faults at all.
#include "models/cpu/aarch64_mmu.h"

#include <algorithm>

namespace stereovp {

namespace {

constexpr unsigned granule_bits = 12;  // 4 KiB
constexpr unsigned bits_per_level = 9;
constexpr unsigned implemented_pa_bits = 40;  // Cortex-A53: ID_AA64MMFR0_EL1.PARange = 0b0010

uint64_t field(uint64_t v, unsigned lsb, unsigned width) { return (v >> lsb) & ((uint64_t{1} << width) - 1); }
uint64_t mask_below(unsigned bits) { return bits >= 64 ? ~uint64_t{0} : (uint64_t{1} << bits) - 1; }

unsigned pa_bits(uint64_t ps) {
    static constexpr unsigned sizes[] = {32, 36, 40, 42, 44, 48, 52};
    return std::min(ps < 7 ? sizes[ps] : 48u, implemented_pa_bits);
}

// The TCR view of one VA range: size, granule, walk disable, top byte ignore, output size.
struct Range {
    unsigned va_bits;
    bool four_k;
    bool disabled;
    bool tbi;
    unsigned pa;
    uint64_t ttbr;
};

// Picks TTBR0 or TTBR1 for `va`; false if the VA is outside both ranges (a level 0 translation fault).
bool select_range(const TranslationRegime& r, uint64_t va, bool data, Range& out) {
    const auto txsz = [](uint64_t t) { return 64u - static_cast<unsigned>(std::clamp<uint64_t>(t, 16, 39)); };
    if (r.el != 1) {
        out = {txsz(field(r.tcr, 0, 6)), field(r.tcr, 14, 2) == 0, false, data && field(r.tcr, 20, 1),
               pa_bits(field(r.tcr, 16, 3)), r.ttbr0};
        const unsigned top = out.tbi ? 56 : 64;
        return field(va, out.va_bits, top - out.va_bits) == 0;
    }
    const bool tbi0 = data && field(r.tcr, 37, 1), tbi1 = data && field(r.tcr, 38, 1);
    const bool upper = (va >> ((tbi0 || tbi1) ? 55 : 63)) & 1;
    if (upper)
        out = {txsz(field(r.tcr, 16, 6)), field(r.tcr, 30, 2) == 2, field(r.tcr, 23, 1) != 0, tbi1,
               pa_bits(field(r.tcr, 32, 3)), r.ttbr1};
    else
        out = {txsz(field(r.tcr, 0, 6)), field(r.tcr, 14, 2) == 0, field(r.tcr, 7, 1) != 0, tbi0,
               pa_bits(field(r.tcr, 32, 3)), r.ttbr0};
    const unsigned top = out.tbi ? 56 : 64;
    const uint64_t high = field(va, out.va_bits, top - out.va_bits);
    return high == (upper ? mask_below(top - out.va_bits) : 0);
}

// Permissions accumulated from the table descriptors on the way down (APTable, XNTable, PXNTable).
struct TableLimits {
    bool no_write = false;
    bool no_el0 = false;
    bool xn = false;
    bool pxn = false;
};

bool permitted(const TranslationRegime& r, uint64_t desc, const TableLimits& t, MmuAccess access, bool el0) {
    const unsigned ap = static_cast<unsigned>(field(desc, 6, 2));  // AP[2:1]
    const bool wxn = field(r.sctlr, 19, 1);
    if (r.el != 1) {  // EL2 / EL3: one privilege level, AP[1] ignored
        const bool writable = !(ap & 2) && !t.no_write;
        if (access == MmuAccess::write) return writable;
        if (access == MmuAccess::fetch) return !field(desc, 54, 1) && !t.xn && !(wxn && writable);
        return true;
    }
    const bool el0_access = (ap & 1) && !t.no_el0;
    const bool writable = !(ap & 2) && !t.no_write;
    switch (access) {
    case MmuAccess::read: return !el0 || el0_access;
    case MmuAccess::write: return writable && (!el0 || el0_access);
    case MmuAccess::fetch:
        if (el0) return el0_access && !field(desc, 54, 1) && !t.xn && !(wxn && writable);
        // Armv8.0: EL1 never executes what EL0 may write.
        return !field(desc, 53, 1) && !t.pxn && !(el0_access && writable) && !(wxn && writable);
    }
    return false;
}

}  // namespace

uint32_t MmuResult::status_code() const {
    switch (fault) {
    case Fault::address_size: return 0x00 + level;
    case Fault::translation: return 0x04 + level;
    case Fault::access_flag: return 0x08 + level;
    case Fault::permission: return 0x0C + level;
    case Fault::walk_external: return 0x14 + level;
    default: return 0;
    }
}

MmuResult translate_stage1(const TranslationRegime& r, uint64_t va, MmuAccess access, bool unprivileged,
                           const DescriptorReader& read) {
    using Fault = MmuResult::Fault;
    if (!(r.sctlr & 1)) return {Fault::none, 0, va};
    Range range{};
    if (!select_range(r, va, access != MmuAccess::fetch, range)) return {Fault::translation, 0, 0};
    if (!range.four_k) return {Fault::unsupported, 0, 0};
    if (range.disabled) return {Fault::translation, 0, 0};

    // The start level resolves the VA bits above what the lower levels cover (D5.2.6).
    const unsigned start = 4 - (range.va_bits - granule_bits + bits_per_level - 1) / bits_per_level;
    const unsigned first_index_bits = range.va_bits - granule_bits - bits_per_level * (3 - start);
    uint64_t table = range.ttbr & mask_below(48) & ~mask_below(first_index_bits + 3);
    if (table >> range.pa) return {Fault::address_size, 0, 0};
    TableLimits limits;
    for (unsigned level = start;; ++level) {
        const unsigned shift = granule_bits + bits_per_level * (3 - level);
        const unsigned index_bits = level == start ? first_index_bits : bits_per_level;
        uint64_t desc = 0;
        if (!read(table + field(va, shift, index_bits) * 8, desc)) return {Fault::walk_external, level, 0};
        const unsigned type = static_cast<unsigned>(desc & 3);
        const bool table_desc = type == 3 && level < 3;
        const bool leaf = (type == 1 && level >= 1 && level < 3) || (type == 3 && level == 3);
        if (!table_desc && !leaf) return {Fault::translation, level, 0};
        const uint64_t address = desc & mask_below(48) & ~mask_below(table_desc ? granule_bits : shift);
        if (address >> range.pa) return {Fault::address_size, level, 0};
        if (table_desc) {
            limits.no_write |= field(desc, 62, 1);
            limits.no_el0 |= field(desc, 61, 1);
            limits.xn |= field(desc, 60, 1);
            limits.pxn |= field(desc, 59, 1);
            table = address;
            continue;
        }
        if (!field(desc, 10, 1)) return {Fault::access_flag, level, 0};
        if (!permitted(r, desc, limits, access, unprivileged)) return {Fault::permission, level, 0};
        return {Fault::none, level, address | (va & mask_below(shift))};
    }
}

}  // namespace stereovp
