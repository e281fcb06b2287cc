#pragma once
#include <cstdint>
#include <functional>
#include <optional>

namespace stereovp {

/// @brief The memory access an A64 instruction makes: what an abort's FAR and
/// WnR report.
struct MemoryAccess {
    uint64_t address = 0;  ///< first byte (for a pre-index/offset form after the offset)
    unsigned size = 0;     ///< bytes in all
    bool write = false;
    bool exclusive = false;  ///< exclusive or acquire/release: alignment is checked
};

/// Value of X<n> (n < 31) or, for n == 31, SP; an instruction decoder asks for base registers.
using RegisterReader = std::function<uint64_t(unsigned n)>;

/// @brief Decodes the A64 loads and stores (Arm ARM C4.1.4: exclusive,
/// literal, pair, register with immediate / register offset, SIMD multiple and
/// single structures) and DC ZVA into the access they make, from the registers
/// before the instruction ran. Other instructions, and atomics, give nothing.
std::optional<MemoryAccess> decode_memory_access(uint32_t insn, uint64_t pc, const RegisterReader& x);

/// @brief True for the instructions CPACR_EL1.FPEN / CPTR_ELx.TFP trap:
/// scalar FP and Advanced SIMD data processing, SIMD&FP loads and stores, and
/// MRS/MSR of FPCR/FPSR (Arm ARM D1.11.x, C4.1).
bool is_fp_simd(uint32_t insn);

}  // namespace stereovp
