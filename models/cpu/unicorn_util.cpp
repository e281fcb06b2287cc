#include "models/cpu/unicorn_util.h"

#include <stdexcept>

namespace stereovp {

void check_uc(uc_err err, const std::string& what) {
    if (err != UC_ERR_OK) throw std::runtime_error("unicorn: " + what + ": " + uc_strerror(err));
}

uc_engine* open_unicorn_a53() {
    uc_engine* uc = nullptr;
    check_uc(uc_open(UC_ARCH_ARM64, UC_MODE_ARM, &uc), "open");
    // Unicorn leaves QEMU's ARM target at its 1 KiB minimum page (its choice of
    // 4 KiB for v7+ is compiled out). The A53 has no 1 KiB pages, and 1 KiB
    // quarters what a TLB entry and a translated block may span: a streaming
    // store refills the TLB every 1 KiB, and a loop crossing a 1 KiB line
    // leaves its block by a lookup instead of a chained jump.
    check_uc(uc_ctl_set_page_size(uc, 4096), "set the 4 KiB page size");
    check_uc(uc_ctl_set_cpu_model(uc, UC_CPU_ARM64_A53), "select Cortex-A53");
    // Unicorn's model has EL2/EL3 with SCR_EL3.RW = 0, which makes EL1 AArch32
    // for ERET's legality check. Firmware handed over by a bootloader runs
    // with EL1 in AArch64, so set what that bootloader would have set.
    write_sysreg(uc, 3, 6, 1, 1, 0, 1u << 10);          // SCR_EL3.RW
    write_sysreg(uc, 3, 4, 1, 1, 0, uint64_t{1} << 31);  // HCR_EL2.RW
    return uc;
}

void close_unicorn(uc_engine* uc) {
    if (uc) uc_close(uc);
}

int x_register(int n) { return n < 29 ? UC_ARM64_REG_X0 + n : n == 29 ? UC_ARM64_REG_X29 : UC_ARM64_REG_X30; }

uint64_t read_reg(uc_engine* uc, int reg) {
    uint64_t v = 0;
    uc_reg_read(uc, reg, &v);
    return v;
}

void write_reg(uc_engine* uc, int reg, uint64_t value) { uc_reg_write(uc, reg, &value); }

uint64_t read_sysreg(uc_engine* uc, uint32_t op0, uint32_t op1, uint32_t crn, uint32_t crm, uint32_t op2) {
    uc_arm64_cp_reg r{crn, crm, op0, op1, op2, 0};
    check_uc(uc_reg_read(uc, UC_ARM64_REG_CP_REG, &r), "read system register");
    return r.val;
}

void write_sysreg(uc_engine* uc, uint32_t op0, uint32_t op1, uint32_t crn, uint32_t crm, uint32_t op2, uint64_t value) {
    uc_arm64_cp_reg r{crn, crm, op0, op1, op2, value};
    check_uc(uc_reg_write(uc, UC_ARM64_REG_CP_REG, &r), "write system register");
}

}  // namespace stereovp
