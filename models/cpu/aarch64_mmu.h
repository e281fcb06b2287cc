#pragma once
#include <cstdint>
#include <functional>

namespace stereovp {

/// @brief The stage 1 translation regime of one exception level, as its
/// system registers configure it (Arm ARM D5, VMSAv8-64).
struct TranslationRegime {
    unsigned el = 1;        ///< 3, 2 or 1 (EL0 accesses use EL1's regime with `unprivileged`)
    uint64_t sctlr = 0;     ///< SCTLR_ELx: M (bit 0) enables translation, WXN (bit 19)
    uint64_t tcr = 0;       ///< TCR_ELx
    uint64_t ttbr0 = 0;
    uint64_t ttbr1 = 0;     ///< EL1 only
};

enum class MmuAccess { read, write, fetch };

/// @brief Outcome of a stage 1 walk: a physical address, or the fault the
/// hardware would report (the DFSC/IFSC encodings of ESR_ELx.ISS[5:0]).
struct MmuResult {
    enum class Fault { none, address_size, translation, access_flag, permission, walk_external, unsupported };
    Fault fault = Fault::none;
    unsigned level = 0;       ///< lookup level of the fault
    uint64_t physical = 0;    ///< output address when fault == none
    /// ESR_ELx fault status code (DFSC / IFSC) of the fault.
    uint32_t status_code() const;
};

/// Reads one 64-bit descriptor at a physical address; false if nothing answers there.
using DescriptorReader = std::function<bool(uint64_t physical, uint64_t& value)>;

/// @brief Stage 1 walk with the 4 KiB granule: TTBR0/TTBR1 range selection,
/// start level from TxSZ, table/block/page descriptors, Access flag,
/// hierarchical APTable/XNTable and AP/XN/PXN/WXN permissions (Armv8.0: no
/// hardware Access-flag update, no HPD), output address size from PS/IPS.
/// With SCTLR.M = 0 the address is its own physical address. Other granules
/// are reported as `unsupported`.
MmuResult translate_stage1(const TranslationRegime& regime, uint64_t va, MmuAccess access, bool unprivileged,
                           const DescriptorReader& read);

}  // namespace stereovp
