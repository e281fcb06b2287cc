// FP/SIMD access traps (CPACR_EL1.FPEN, CPTR_EL2.TFP, CPTR_EL3.TFP). Unicorn
// executes FP/SIMD instructions whatever these say, and firmware relies on the
// trap, e.g. the ZynqMP standalone BSP's lazy FP context save at EL3. So once
// firmware configures a trap anywhere, and as long as one is configured, every
// instruction passes a check here first (a per-instruction hook, which costs
// speed only then), and an FP/SIMD one under a trap enters the target EL's
// vector with EC 0x07.
// A control counts once the firmware has written it: until then FP/SIMD is
// usable, as Unicorn's core leaves reset (the architecture's reset CPACR_EL1
// would trap at EL1; firmware that never enables FP/SIMD is not caught here).
#include <unicorn/unicorn.h>

#include "models/cpu/aarch64_insn.h"
#include "models/cpu/arm_cpu.h"
#include "models/cpu/unicorn_util.h"

namespace stereovp {

using namespace aarch64;

namespace {
constexpr uint64_t kEcFpAccess = 0x07;
constexpr uint64_t kFpTrapIss = 0x1E00000;  // CV = 1, COND = 0b1110 (trap from AArch64)
constexpr uint64_t kCptrTfp = 1u << 10;

// The EL an FP/SIMD instruction at `el` traps to, or 0 (Arm ARM D1.11: CPACR_EL1.FPEN
// for EL0/EL1, then CPTR_EL2.TFP in Non-secure state up to EL2, then CPTR_EL3.TFP).
unsigned fp_trap_target(unsigned el, uint64_t cpacr, uint64_t cptr_el2, uint64_t cptr_el3, uint64_t scr) {
    if (el <= 1) {
        const uint64_t fpen = (cpacr >> 20) & 3;
        if (fpen == 0 || fpen == 2 || (fpen == 1 && el == 0)) return 1;
    }
    if (el <= 2 && (scr & kScrNs) && (cptr_el2 & kCptrTfp)) return 2;
    if (cptr_el3 & kCptrTfp) return 3;
    return 0;
}
}  // namespace

// Called before the MSR writes `written_value` to `written_key`.
void ArmCpu::refresh_fp_traps(uint32_t written_key, uint64_t written_value) {
    const SysReg controls[3] = {CPACR_EL1, CPTR_EL2, CPTR_EL3};
    uint64_t v[3];
    for (unsigned i = 0; i < 3; ++i) {
        fp_control_written_[i] |= controls[i].key() == written_key;
        if (!fp_control_written_[i]) v[i] = i == 0 ? 3u << 20 : 0;  // FPEN = 0b11, TFP = 0
        else v[i] = controls[i].key() == written_key ? written_value : read_sysreg(uc_, controls[i]);
    }
    const uint64_t scr = SCR_EL3.key() == written_key ? written_value : read_sysreg(uc_, SCR_EL3);
    const uint64_t cpacr = v[0], cptr2 = v[1], cptr3 = v[2];
    bool any = false;
    for (unsigned el = 0; el < 4; ++el) {
        fp_trap_el_[el] = fp_trap_target(el, cpacr, cptr2, cptr3, scr);
        any |= fp_trap_el_[el] != 0;
    }
    if (any && !fp_trap_hook_) install_fp_trap_hook();
    if (!any && fp_trap_hook_) remove_fp_trap_hook();
}

void ArmCpu::on_fp_candidate(uint64_t address) {
    if (stepping_) return;
    const unsigned trap_el = fp_trap_el_[current_el()];
    uint32_t insn = 0;
    if (!trap_el || !read_virtual(address, &insn, 4, MmuAccess::fetch) || !is_fp_simd(insn)) return;
    const uint64_t syndrome = esr(kEcFpAccess, kFpTrapIss);
    if (trap_el == current_el()) {
        take_exception(trap_el, Vector::sync, address, syndrome, std::nullopt, "");  // writing the PC skips the insn
        return;
    }
    // A higher EL: taken between slices; keep the instruction from running meanwhile.
    write_reg(uc_, UC_ARM64_REG_PC, address);
    raise_exception(trap_el, Vector::sync, address, syndrome, std::nullopt, "");
}

}  // namespace stereovp
