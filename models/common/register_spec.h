#pragma once
#include <cstddef>
#include <cstdint>

namespace stereovp {

/// @brief How a register window answers an offset where the catalog declares
/// no register: an error response (AXI DECERR), or read-as-zero, write-ignored
/// with an OKAY response (what GICv2 and PG021 specify for reserved offsets).
enum class ReservedOffsets { error, raz_wi };

/// @brief One 32-bit register as the block catalog (gen/blocks) declares it.
///
/// The generator emits a table of these per block type; the masks say how each
/// bit behaves so that a RegisterBank needs no per-register decode code.
/// Bits in none of the write masks are read-only.
struct RegisterSpec {
    const char* name;
    uint32_t offset;   ///< byte offset of element 0 in the block's window
    uint32_t count;    ///< number of elements for register arrays, else 1
    uint32_t stride;   ///< byte distance between array elements
    uint32_t reset;    ///< value after reset
    uint32_t rw;       ///< bits stored as written
    uint32_t w1c;      ///< bits cleared by writing 1
    uint32_t w1s;      ///< bits set by writing 1 (e.g. GIC set-enable)
    uint32_t tow;      ///< bits toggled by writing 1 (HLS ISR)
    uint32_t wo;       ///< bits that read as 0 (write-only)
    uint32_t rc;       ///< bits cleared by a read (HLS ap_done)
    /// Bits where a hardware change wins over a bus access in the same clock
    /// cycle (catalog `precedence: hw`, the default of the event fields: ro, rc,
    /// w1c, tow); the others are software first. See RegisterBank.
    uint32_t hw_first;
};

}  // namespace stereovp
