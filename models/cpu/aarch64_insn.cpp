// A64 load/store decoding (Arm ARM C4.1.4 "Loads and Stores", C6 per-instruction
// encodings): only what an abort needs, the address, size and direction.
#include "models/cpu/aarch64_insn.h"

namespace stereovp {

namespace {

uint32_t bits(uint32_t v, unsigned lsb, unsigned width) { return (v >> lsb) & ((1u << width) - 1); }
int64_t sign_extend(uint64_t v, unsigned width) {
    const uint64_t m = uint64_t{1} << (width - 1);
    return static_cast<int64_t>((v ^ m) - m);
}

constexpr unsigned dc_zva_block = 64;  // Cortex-A53: DCZID_EL0.BS = 4 (16 words)

std::optional<MemoryAccess> exclusive(uint32_t insn, const RegisterReader& x) {
    const unsigned elem = 1u << bits(insn, 30, 2);
    const bool pair = bits(insn, 21, 1) && !bits(insn, 23, 1);
    return MemoryAccess{x(bits(insn, 5, 5)), pair ? 2 * elem : elem, !bits(insn, 22, 1), true};
}

std::optional<MemoryAccess> literal(uint32_t insn, uint64_t pc) {
    const unsigned opc = bits(insn, 30, 2);
    const bool simd = bits(insn, 26, 1);
    if (!simd && opc == 3) return std::nullopt;  // PRFM: no access
    const unsigned size = simd ? 4u << opc : (opc == 1 ? 8 : 4);
    return MemoryAccess{pc + static_cast<uint64_t>(sign_extend(bits(insn, 5, 19), 19) * 4), size, false, false};
}

std::optional<MemoryAccess> pair(uint32_t insn, const RegisterReader& x) {
    const unsigned opc = bits(insn, 30, 2);
    const bool simd = bits(insn, 26, 1);
    const unsigned scale = simd ? 2 + opc : (opc == 2 ? 3 : 2);
    const bool post_index = bits(insn, 23, 2) == 1;
    const int64_t offset = post_index ? 0 : sign_extend(bits(insn, 15, 7), 7) * (int64_t{1} << scale);
    return MemoryAccess{x(bits(insn, 5, 5)) + static_cast<uint64_t>(offset), 2u << scale, !bits(insn, 22, 1), false};
}

uint64_t extended_register(uint32_t insn, const RegisterReader& x, unsigned scale) {
    const unsigned rm = bits(insn, 16, 5);
    const uint64_t m = rm == 31 ? 0 : x(rm);  // Rm = 31 is XZR
    uint64_t v = m;
    switch (bits(insn, 13, 3)) {
    case 2: v = static_cast<uint32_t>(m); break;                                            // UXTW
    case 6: v = static_cast<uint64_t>(static_cast<int64_t>(static_cast<int32_t>(m))); break;  // SXTW
    default: break;                                                                         // LSL / SXTX
    }
    return v << (bits(insn, 12, 1) ? scale : 0);
}

std::optional<MemoryAccess> single_register(uint32_t insn, const RegisterReader& x) {
    const unsigned size = bits(insn, 30, 2), opc = bits(insn, 22, 2);
    const bool simd = bits(insn, 26, 1);
    if (!simd && size == 3 && opc == 2) return std::nullopt;  // PRFM
    const unsigned scale = simd && (opc & 2) ? 4 : size;
    const bool write = simd ? (opc & 1) == 0 : opc == 0;
    const uint64_t base = x(bits(insn, 5, 5));
    uint64_t address = base;
    if (bits(insn, 24, 1)) {
        address = base + (uint64_t{bits(insn, 10, 12)} << scale);
    } else if (!bits(insn, 21, 1)) {
        const bool post_index = bits(insn, 10, 2) == 1;
        address = base + (post_index ? 0 : static_cast<uint64_t>(sign_extend(bits(insn, 12, 9), 9)));
    } else if (bits(insn, 10, 2) == 2) {
        address = base + extended_register(insn, x, scale);
    } else {
        return std::nullopt;  // atomics, pointer authentication: not Armv8.0
    }
    return MemoryAccess{address, 1u << scale, write, false};
}

std::optional<MemoryAccess> simd_structures(uint32_t insn, const RegisterReader& x) {
    const bool single = bits(insn, 24, 1);
    const unsigned q_bytes = bits(insn, 30, 1) ? 16 : 8;
    const bool write = !bits(insn, 22, 1);
    const uint64_t address = x(bits(insn, 5, 5));
    if (!single) {
        unsigned regs = 0;
        switch (bits(insn, 12, 4)) {
        case 0x0: case 0x2: regs = 4; break;
        case 0x4: case 0x6: regs = 3; break;
        case 0x7: regs = 1; break;
        case 0x8: case 0xA: regs = 2; break;
        default: return std::nullopt;
        }
        return MemoryAccess{address, regs * q_bytes, write, false};
    }
    const unsigned opcode = bits(insn, 13, 3);
    const unsigned selem = (((opcode & 1) << 1) | bits(insn, 21, 1)) + 1;
    unsigned scale = opcode >> 1;
    if (scale == 3) scale = bits(insn, 10, 2);             // LDnR: replicate
    else if (scale == 2 && bits(insn, 10, 1)) scale = 3;  // .D lanes
    return MemoryAccess{address, selem << scale, write, false};
}

}  // namespace

std::optional<MemoryAccess> decode_memory_access(uint32_t insn, uint64_t pc, const RegisterReader& x) {
    if ((insn & 0xFFFFFFE0u) == 0xD50B7420u) {  // DC ZVA, Xt
        const unsigned rt = bits(insn, 0, 5);
        return MemoryAccess{(rt == 31 ? 0 : x(rt)) & ~uint64_t{dc_zva_block - 1}, dc_zva_block, true, false};
    }
    if (!bits(insn, 27, 1) || bits(insn, 25, 1)) return std::nullopt;  // not a load or store
    const unsigned op = bits(insn, 23, 7);                            // bits [29:23]
    if (!bits(insn, 31, 1) && (op == 0x18 || op == 0x19 || op == 0x1A || op == 0x1B)) return simd_structures(insn, x);
    switch (bits(insn, 27, 3)) {  // bits [29:27]
    case 0x1: return bits(insn, 24, 2) == 0 && !bits(insn, 26, 1) ? exclusive(insn, x) : std::nullopt;
    case 0x3: return bits(insn, 24, 1) == 0 ? literal(insn, pc) : std::nullopt;
    case 0x5: return pair(insn, x);
    case 0x7: return single_register(insn, x);
    default: return std::nullopt;
    }
}

bool is_fp_simd(uint32_t insn) {
    if (bits(insn, 25, 3) == 0x7) return true;  // data processing, scalar FP and Advanced SIMD
    if (bits(insn, 27, 1) && !bits(insn, 25, 1) && bits(insn, 26, 1)) return true;  // SIMD&FP loads and stores
    const uint32_t sysreg = insn & ~(0x1Fu | (1u << 21));  // MRS / MSR without Rt and direction
    return sysreg == 0xD51B4400u || sysreg == 0xD51B4420u;  // FPCR, FPSR
}

}  // namespace stereovp
