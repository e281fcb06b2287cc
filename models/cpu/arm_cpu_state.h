#pragma once
// AArch64 architectural state the CPU wrapper reads and writes around Unicorn:
// PSTATE bits, routing controls and the system registers Unicorn has no enum for.
#include <cstdint>

#include "models/cpu/generic_timer.h"

namespace stereovp::aarch64 {

inline constexpr uint64_t kPstateSpSel = 1u << 0;
inline constexpr uint64_t kPstateF = 1u << 6;
inline constexpr uint64_t kPstateI = 1u << 7;
inline constexpr uint64_t kPstateDaif = 0xFu << 6;
inline constexpr uint64_t kPstateIl = 1u << 20;
inline constexpr uint64_t kPstateNzcv = 0xFull << 28;

inline constexpr uint64_t kScrNs = 1u << 0;
inline constexpr uint64_t kScrIrq = 1u << 1;
inline constexpr uint64_t kScrFiq = 1u << 2;
inline constexpr uint64_t kHcrFmo = 1u << 3;
inline constexpr uint64_t kHcrImo = 1u << 4;
inline constexpr uint64_t kHcrTge = uint64_t{1} << 27;

inline constexpr uint32_t kEretEncoding = 0xD69F03E0;
/// The VP's own page holding an ERET for EL changes: the top of the A53's
/// 40-bit physical space (an MMU-off fetch above it is an address size fault).
inline constexpr uint64_t kStepPage = 0x000000FFFFFFF000ull;
inline constexpr uint64_t kStepPageSize = 0x1000;
inline constexpr uint64_t kNoUntil = ~uint64_t{0};  // never a 4-byte aligned PC

/// Offsets of the exception kinds within a vector group (Arm ARM D1.10.2).
enum class Vector : uint64_t { sync = 0x000, irq = 0x080, fiq = 0x100, serror = 0x180 };

/// ESR_ELx of a synchronous exception from a 32-bit instruction (IL = 1).
inline uint64_t esr(uint64_t ec, uint64_t iss) { return (ec << 26) | (uint64_t{1} << 25) | iss; }

inline unsigned exception_level(uint64_t pstate) { return static_cast<unsigned>((pstate >> 2) & 3); }

/// An op0:op1:CRn:CRm:op2 system register encoding, for read_sysreg / write_sysreg.
struct SysReg {
    uint32_t op0, op1, crn, crm, op2;
    constexpr uint32_t key() const { return sysreg(op0, op1, crn, crm, op2); }
};

inline constexpr SysReg SCR_EL3{3, 6, 1, 1, 0};
inline constexpr SysReg HCR_EL2{3, 4, 1, 1, 0};
inline constexpr SysReg CPACR_EL1{3, 0, 1, 0, 2};
inline constexpr SysReg CPTR_EL2{3, 4, 1, 1, 2};
inline constexpr SysReg CPTR_EL3{3, 6, 1, 1, 2};
inline constexpr SysReg TTBR1_EL1{3, 0, 2, 0, 1};

// Per-EL registers; index 0 is EL1's for the EL0 accesses that use EL1's regime.
inline constexpr SysReg kSpsr[4] = {{3, 0, 4, 0, 0}, {3, 0, 4, 0, 0}, {3, 4, 4, 0, 0}, {3, 6, 4, 0, 0}};
inline constexpr SysReg kSctlr[4] = {{3, 0, 1, 0, 0}, {3, 0, 1, 0, 0}, {3, 4, 1, 0, 0}, {3, 6, 1, 0, 0}};
inline constexpr SysReg kTcr[4] = {{3, 0, 2, 0, 2}, {3, 0, 2, 0, 2}, {3, 4, 2, 0, 2}, {3, 6, 2, 0, 2}};
inline constexpr SysReg kTtbr0[4] = {{3, 0, 2, 0, 0}, {3, 0, 2, 0, 0}, {3, 4, 2, 0, 0}, {3, 6, 2, 0, 0}};
inline constexpr SysReg kVbar[4] = {{3, 0, 12, 0, 0}, {3, 0, 12, 0, 0}, {3, 4, 12, 0, 0}, {3, 6, 12, 0, 0}};

inline SysReg spsr(unsigned el) { return kSpsr[el & 3]; }
inline SysReg sctlr(unsigned el) { return kSctlr[el & 3]; }

}  // namespace stereovp::aarch64
