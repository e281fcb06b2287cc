#pragma once
#include <cstdint>
#include <string>

#include <unicorn/unicorn.h>

#include "models/cpu/arm_cpu_state.h"

namespace stereovp {

/// Unicorn engine for a Cortex-A53 at EL1 in AArch64, as after a bootloader
/// (ArmCpu moves it to another start EL).
uc_engine* open_unicorn_a53();
void close_unicorn(uc_engine* uc);

/// Throws std::runtime_error naming `what` when Unicorn reports an error.
void check_uc(uc_err err, const std::string& what);

uint64_t read_reg(uc_engine* uc, int reg);
void write_reg(uc_engine* uc, int reg, uint64_t value);
/// System registers Unicorn has no enum for (SPSR_EL1, SCR_EL3, ...).
uint64_t read_sysreg(uc_engine* uc, uint32_t op0, uint32_t op1, uint32_t crn, uint32_t crm, uint32_t op2);
void write_sysreg(uc_engine* uc, uint32_t op0, uint32_t op1, uint32_t crn, uint32_t crm, uint32_t op2, uint64_t value);
inline uint64_t read_sysreg(uc_engine* uc, const aarch64::SysReg& r) {
    return read_sysreg(uc, r.op0, r.op1, r.crn, r.crm, r.op2);
}
inline void write_sysreg(uc_engine* uc, const aarch64::SysReg& r, uint64_t value) {
    write_sysreg(uc, r.op0, r.op1, r.crn, r.crm, r.op2, value);
}

}  // namespace stereovp
