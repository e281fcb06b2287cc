#include "models/cpu/register_dump.h"

#include <cinttypes>
#include <cstdio>

#include "models/cpu/unicorn_util.h"

namespace stereovp {

namespace {
const char* mode_name(uint64_t pstate) {
    static const char* const names[16] = {"EL0t", "?", "?", "?", "EL1t", "EL1h", "?", "?",
                                          "EL2t", "EL2h", "?", "?", "EL3t", "EL3h", "?", "?"};
    return (pstate & 0x10) ? "AArch32" : names[pstate & 0xF];
}
}  // namespace

std::string dump_registers(uc_engine* uc) {
    std::string out;
    char buf[160];
    for (int i = 0; i <= 30; i += 4) {
        out += " ";
        for (int j = i; j < i + 4 && j <= 30; ++j) {
            std::snprintf(buf, sizeof buf, " %sx%d 0x%016" PRIx64, j < 10 ? " " : "", j,
                          read_reg(uc, x_register(j)));
            out += buf;
        }
        out += "\n";
    }
    const uint64_t pstate = read_reg(uc, UC_ARM64_REG_PSTATE);
    std::snprintf(buf, sizeof buf, "   sp 0x%016" PRIx64 "   pc 0x%016" PRIx64 " cpsr 0x%08" PRIx64 " (%s, NZCV %c%c%c%c, DAIF %c%c%c%c)\n",
                  read_reg(uc, UC_ARM64_REG_SP), read_reg(uc, UC_ARM64_REG_PC), pstate, mode_name(pstate),
                  pstate >> 31 & 1 ? 'N' : '-', pstate >> 30 & 1 ? 'Z' : '-', pstate >> 29 & 1 ? 'C' : '-',
                  pstate >> 28 & 1 ? 'V' : '-', pstate >> 9 & 1 ? 'D' : '-', pstate >> 8 & 1 ? 'A' : '-',
                  pstate >> 7 & 1 ? 'I' : '-', pstate >> 6 & 1 ? 'F' : '-');
    out += buf;
    std::snprintf(buf, sizeof buf, "  elr_el1 0x%016" PRIx64 " esr_el1 0x%08" PRIx64 " far_el1 0x%016" PRIx64
                  " spsr_el1 0x%08" PRIx64 " vbar_el1 0x%016" PRIx64 "\n",
                  read_reg(uc, UC_ARM64_REG_ELR_EL1), read_reg(uc, UC_ARM64_REG_ESR_EL1),
                  read_reg(uc, UC_ARM64_REG_FAR_EL1), read_sysreg(uc, 3, 0, 4, 0, 0), read_reg(uc, UC_ARM64_REG_VBAR_EL1));
    out += buf;
    return out;
}

}  // namespace stereovp
