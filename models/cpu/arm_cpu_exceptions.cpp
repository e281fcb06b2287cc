// Exception entry for the core. Unicorn reports exceptions through UC_HOOK_INTR
// without taking them (no syndrome, no vector), and has no interrupt input, so
// the architecture's AArch64.TakeException is done here: the target EL from
// the routing controls, SPSR/ELR/ESR/FAR of that EL, the vector offset, PSTATE
// and the banked stack pointers. Abort syndromes come from the VP's own
// stage 1 walk (aarch64_mmu) and load/store decoding (aarch64_insn).
#include <unicorn/unicorn.h>

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <string>

#include "models/cpu/aarch64_insn.h"
#include "models/cpu/arm_cpu.h"
#include "models/cpu/arm_cpu_state.h"
#include "models/cpu/unicorn_util.h"

namespace stereovp {

using namespace aarch64;

namespace {
// QEMU's exception numbers as Unicorn passes them to UC_HOOK_INTR.
enum : uint32_t {
    EXCP_UDEF = 1, EXCP_SWI = 2, EXCP_PREFETCH_ABORT = 3, EXCP_DATA_ABORT = 4, EXCP_BKPT = 7,
    EXCP_HVC = 11, EXCP_SMC = 13
};
// ESR_ELx.EC (Arm ARM D13.2.37).
enum : uint64_t {
    EC_UNKNOWN = 0x00, EC_ILLEGAL_STATE = 0x0E, EC_SVC = 0x15, EC_HVC = 0x16, EC_SMC = 0x17,
    EC_IABT_LOWER = 0x20, EC_IABT_SAME = 0x21, EC_DABT_LOWER = 0x24, EC_DABT_SAME = 0x25, EC_BRK = 0x3C
};
constexpr uint32_t kAlignmentFault = 0x21;        // DFSC
constexpr uint64_t kSctlrA = 1u << 1;             // alignment check
constexpr uint64_t kVectorLowerAarch64 = 0x400;
constexpr uint64_t kVectorCurrentSpx = 0x200;

std::string hex(uint64_t v) {
    char b[24];
    std::snprintf(b, sizeof b, "0x%" PRIx64, v);
    return b;
}

const char* fault_name(const MmuResult& r) {
    switch (r.fault) {
    case MmuResult::Fault::address_size: return "address size";
    case MmuResult::Fault::translation: return "translation";
    case MmuResult::Fault::access_flag: return "access flag";
    case MmuResult::Fault::permission: return "permission";
    case MmuResult::Fault::walk_external: return "external abort on the table walk,";
    default: return "unclassified";
    }
}

std::string fault_text(const char* name, unsigned level, const std::string& what, uint64_t address) {
    return std::string("; ") + name + " fault (level " + std::to_string(level) + ") on the " + what + " at address " +
           hex(address);
}

const char* vector_name(Vector v) {
    switch (v) {
    case Vector::sync: return "synchronous exception";
    case Vector::irq: return "IRQ";
    case Vector::fiq: return "FIQ";
    default: return "SError";
    }
}
}  // namespace

uint64_t ArmCpu::pstate() const { return read_reg(uc_, UC_ARM64_REG_PSTATE); }

unsigned ArmCpu::current_el() const { return exception_level(pstate()); }

// Where an IRQ or FIQ is taken (Arm ARM D1.13.1): EL3 if SCR_EL3 routes it
// there, EL2 in Non-secure state if HCR_EL2 does, else EL1.
unsigned ArmCpu::interrupt_target(bool fiq) const {
    const uint64_t scr = read_sysreg(uc_, SCR_EL3);
    if (scr & (fiq ? kScrFiq : kScrIrq)) return 3;
    if ((scr & kScrNs) && current_el() <= 2) {
        const uint64_t hcr = read_sysreg(uc_, HCR_EL2);
        if (hcr & ((fiq ? kHcrFmo : kHcrImo) | kHcrTge)) return 2;
    }
    return 1;
}

// Masking (Arm ARM D1.13.2 table): PSTATE.I/F masks an interrupt taken to the
// current EL or to EL1; one routed to a higher EL2/EL3 is never masked, one
// routed below the current EL is not taken.
bool ArmCpu::interrupt_deliverable(bool fiq) const {
    const uint64_t ps = pstate();
    const unsigned el = exception_level(ps);
    const bool masked = ps & (fiq ? kPstateF : kPstateI);
    if (el == 1 && !masked) return true;  // the common case, without reading SCR_EL3
    const unsigned target = interrupt_target(fiq);
    if (target < el) return false;
    if (target > el && target >= 2) return true;
    return !masked;
}

bool ArmCpu::interrupt_unmasked() const {
    return (fiq_level_ && interrupt_deliverable(true)) || (irq_level_ && interrupt_deliverable(false));
}

void ArmCpu::take_interrupt() {
    const bool fiq = fiq_level_ && interrupt_deliverable(true);
    take_exception(interrupt_target(fiq), fiq ? Vector::fiq : Vector::irq, pc(), 0, std::nullopt, "");
}

bool ArmCpu::take_exception(unsigned target, Vector kind, uint64_t return_address, uint64_t syndrome,
                            std::optional<uint64_t> fault_address, const std::string& detail) {
    const uint64_t ps = pstate();
    const unsigned el = exception_level(ps);
    if (!vbar_written_[target]) {
        char buf[200];
        std::snprintf(buf, sizeof buf, "%s to EL%u at PC 0x%" PRIx64 " (ESR 0x%" PRIx64
                      "), but the firmware installed no vector table at EL%u (VBAR_EL%u never written)",
                      vector_name(kind), target, return_address, syndrome, target, target);
        halt(CpuStop::Kind::fault, 0, buf + detail);
        return false;
    }
    const uint64_t offset = target > el ? kVectorLowerAarch64 : (ps & kPstateSpSel ? kVectorCurrentSpx : 0);
    const uint64_t vector = read_reg(uc_, UC_ARM64_REG_VBAR_EL0 + target) + offset + static_cast<uint64_t>(kind);
    // The live SP belongs to SP_EL0 or SP_ELx by PSTATE.SP; bank it before PSTATE changes.
    write_reg(uc_, UC_ARM64_REG_SP_EL0 + ((ps & kPstateSpSel) ? el : 0), read_reg(uc_, UC_ARM64_REG_SP));
    if (target != el && !change_exception_level(target, vector)) return false;
    write_sysreg(uc_, spsr(target), ps);
    write_reg(uc_, UC_ARM64_REG_ELR_EL0 + target, return_address);
    if (kind == Vector::sync) write_reg(uc_, UC_ARM64_REG_ESR_EL0 + target, syndrome);
    if (fault_address) write_reg(uc_, UC_ARM64_REG_FAR_EL0 + target, *fault_address);
    write_reg(uc_, UC_ARM64_REG_PSTATE, (ps & kPstateNzcv) | kPstateDaif | (uint64_t{target} << 2) | kPstateSpSel);
    write_reg(uc_, UC_ARM64_REG_SP, read_reg(uc_, UC_ARM64_REG_SP_EL0 + target));
    write_reg(uc_, UC_ARM64_REG_PC, vector);
    return true;
}

// Unicorn caches the EL in its translation flags and recomputes them only when
// the core itself changes EL, so an EL change from here runs one ERET on the
// core: with PSTATE.EL already the target, SPSR_ELtarget naming ELtarget and
// ELR the new PC, it is a legal same-level return that re-derives the flags
// and leaves the core at `new_pc`. The ERET sits in the VP's own page outside
// every config window (kStepPage, mapped by map_memory); the old EL fetches it
// with its MMU briefly off, so no firmware code or translation is touched.
bool ArmCpu::change_exception_level(unsigned target, uint64_t new_pc) {
    const unsigned el = current_el();
    const uint64_t old_sctlr = read_sysreg(uc_, sctlr(el));
    const uint64_t old_elr = read_reg(uc_, UC_ARM64_REG_ELR_EL0 + el);
    const uint64_t step_pstate = kPstateDaif | (uint64_t{target} << 2) | kPstateSpSel;
    write_sysreg(uc_, sctlr(el), old_sctlr & ~uint64_t{1});
    write_reg(uc_, UC_ARM64_REG_PSTATE, step_pstate);
    write_sysreg(uc_, spsr(target), step_pstate);
    write_reg(uc_, UC_ARM64_REG_ELR_EL0 + el, new_pc);  // the cached flags still name the old EL
    write_reg(uc_, UC_ARM64_REG_ELR_EL0 + target, new_pc);
    write_reg(uc_, UC_ARM64_REG_SP, read_reg(uc_, UC_ARM64_REG_SP_EL0 + target));
    // The block hook ends the run in front of the first block after the ERET (a
    // step count would make Unicorn drop its whole translation cache later).
    stepping_ = true;
    resume_pc_.reset();
    const uc_err e = uc_emu_start(uc_, kStepPage, kNoUntil, 0, 0);
    stepping_ = false;
    const bool arrived = resume_pc_ && *resume_pc_ == new_pc;
    resume_pc_.reset();
    write_reg(uc_, UC_ARM64_REG_PC, new_pc);
    write_sysreg(uc_, sctlr(el), old_sctlr);
    if (el != target) write_reg(uc_, UC_ARM64_REG_ELR_EL0 + el, old_elr);
    if (e != UC_ERR_OK || current_el() != target || !arrived) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "Unicorn did not change from EL%u to EL%u for PC 0x%" PRIx64 " (%s)", el, target,
                      new_pc, uc_strerror(e));
        halt(CpuStop::Kind::fault, 0, buf);
        return false;
    }
    return true;
}

// Called inside Unicorn's run loop, which cannot be re-entered to change EL:
// the exception is taken when the slice has stopped (take_pending_exception).
void ArmCpu::raise_exception(unsigned target, Vector kind, uint64_t return_address, uint64_t syndrome,
                             std::optional<uint64_t> fault_address, const std::string& detail) {
    pending_exception_ = PendingException{target, kind, return_address, syndrome, fault_address, detail};
    uc_emu_stop(uc_);
}

void ArmCpu::take_pending_exception() {
    if (!pending_exception_) return;
    const PendingException e = std::move(*pending_exception_);
    pending_exception_.reset();
    take_exception(e.target, e.kind, e.return_address, e.syndrome, e.fault_address, e.detail);
}

void ArmCpu::on_exception(uint32_t intno) {
    if (stepping_) return;
    const uint64_t at = pc();
    const unsigned el = current_el();
    const unsigned to_el = el == 0 ? 1 : el;
    // SVC, HVC and SMC report the address after them; the others the faulting instruction.
    const bool call = intno == EXCP_SWI || intno == EXCP_HVC || intno == EXCP_SMC;
    const uint64_t insn_address = call ? at - 4 : at;
    uint32_t insn = 0;
    const bool have_insn = read_virtual(insn_address, &insn, 4, MmuAccess::fetch);
    const uint64_t imm16 = (insn >> 5) & 0xFFFF;
    switch (intno) {
    case EXCP_SWI: raise_exception(to_el, Vector::sync, at, esr(EC_SVC, imm16), std::nullopt, ""); return;
    case EXCP_HVC: raise_exception(std::max(2u, el), Vector::sync, at, esr(EC_HVC, imm16), std::nullopt, ""); return;
    case EXCP_SMC: raise_exception(3, Vector::sync, at, esr(EC_SMC, imm16), std::nullopt, ""); return;
    case EXCP_BKPT: raise_exception(to_el, Vector::sync, at, esr(EC_BRK, imm16), std::nullopt, ""); return;
    case EXCP_UDEF: take_undefined(at); return;
    case EXCP_PREFETCH_ABORT:
    case EXCP_DATA_ABORT: take_abort(intno == EXCP_PREFETCH_ABORT, insn, have_insn, at); return;
    default: break;
    }
    char buf[200];
    std::snprintf(buf, sizeof buf, "unsupported exception (QEMU exception %u) at PC 0x%" PRIx64 ", instruction 0x%08x",
                  intno, at, insn);
    halt(CpuStop::Kind::fault, 0, buf);
}

// Unicorn folds illegal execution state and undefined instructions into one
// exception number; the ESR tells them apart again. (FP/SIMD traps never come
// this way: Unicorn does not raise them, arm_cpu_fp_traps.cpp does.)
void ArmCpu::take_undefined(uint64_t at) {
    const unsigned el = current_el();
    const uint64_t ec = (pstate() & kPstateIl) ? EC_ILLEGAL_STATE : EC_UNKNOWN;
    raise_exception(el == 0 ? 1 : el, Vector::sync, at, esr(ec, 0), std::nullopt, "");
}

void ArmCpu::take_abort(bool fetch, uint32_t insn, bool have_insn, uint64_t at) {
    const unsigned el = current_el();
    const unsigned target = el == 0 ? 1 : el;
    const bool lower = target > el;
    if (fetch) {
        const MmuResult r = translate(at, MmuAccess::fetch);
        if (r.fault != MmuResult::Fault::none && r.fault != MmuResult::Fault::unsupported) {
            raise_exception(target, Vector::sync, at, esr(lower ? EC_IABT_LOWER : EC_IABT_SAME, r.status_code()), at,
                           fault_text(fault_name(r), r.level, "instruction fetch", at));
            return;
        }
    } else if (have_insn) {
        const auto access = decode_memory_access(insn, at, [this](unsigned n) { return general_register(n); });
        if (access) {
            uint64_t far = 0;
            uint32_t status = 0;
            std::string detail;
            if (classify_data_abort(*access, far, status, detail)) {
                const uint64_t wnr = access->write ? 1u << 6 : 0;
                raise_exception(target, Vector::sync, at, esr(lower ? EC_DABT_LOWER : EC_DABT_SAME, wnr | status), far,
                               detail);
                return;
            }
        }
    }
    char buf[200];
    std::snprintf(buf, sizeof buf, "%s at PC 0x%" PRIx64 " (instruction 0x%08x) that the VP cannot classify",
                  fetch ? "instruction abort" : "data abort", at, insn);
    halt(CpuStop::Kind::fault, 0, buf);
}

// Which byte of `a` faults, and how: the first page, else the page the access
// runs into; an access that translates is an alignment fault if it is one.
bool ArmCpu::classify_data_abort(const MemoryAccess& a, uint64_t& far, uint32_t& status, std::string& detail) {
    const MmuAccess kind = a.write ? MmuAccess::write : MmuAccess::read;
    const std::string what = std::to_string(a.size) + "-byte " + (a.write ? "write" : "read");
    const uint64_t last = a.address + a.size - 1;
    for (uint64_t address : {a.address, last & ~uint64_t{0xFFF}}) {
        if (address < a.address) continue;
        const MmuResult r = translate(address, kind);
        if (r.fault == MmuResult::Fault::none) continue;
        if (r.fault == MmuResult::Fault::unsupported) return false;
        far = address;
        status = r.status_code();
        detail = fault_text(fault_name(r), r.level, what, address);
        return true;
    }
    const unsigned el = current_el();
    const bool checked = a.exclusive || (read_sysreg(uc_, sctlr(el)) & kSctlrA);
    if (checked && a.address % a.size) {
        far = a.address;
        status = kAlignmentFault;
        detail = "; alignment fault on a " + what + " at address " + hex(a.address);
        return true;
    }
    return false;
}

}  // namespace stereovp
