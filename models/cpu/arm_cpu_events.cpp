// What the core does when Unicorn calls back: bus accesses, semihosting, WFI,
// system registers, faults and exception entry.
#include <unicorn/unicorn.h>

#include <cinttypes>
#include <cstdio>

#include "models/cpu/arm_cpu.h"
#include "models/cpu/unicorn_util.h"

namespace stereovp {

namespace {
constexpr uint64_t kPstateDaif = 0xFu << 6;
constexpr uint64_t kPstateSpSel = 1u << 0;
constexpr uint64_t kPstateModeMask = 0xF;
constexpr uint64_t kModeEl1h = 0x5;
constexpr uint64_t kVectorSync = 0x000;
constexpr uint64_t kVectorIrq = 0x080;
constexpr uint64_t kVectorSpx = 0x200;  // "current EL with SPx" group
constexpr uint64_t kEsrIl = 1u << 25;   // 32-bit instruction

// QEMU's exception numbers as Unicorn passes them to UC_HOOK_INTR.
enum : uint32_t { EXCP_UDEF = 1, EXCP_SWI = 2, EXCP_PREFETCH_ABORT = 3, EXCP_DATA_ABORT = 4, EXCP_BKPT = 7 };

const char* exception_name(uint32_t intno) {
    switch (intno) {
    case EXCP_UDEF: return "undefined instruction";
    case EXCP_SWI: return "SVC";
    case EXCP_PREFETCH_ABORT: return "prefetch abort";
    case EXCP_DATA_ABORT: return "data abort";
    case EXCP_BKPT: return "breakpoint";
    default: return "exception";
    }
}

const char* response_name(tlm::tlm_response_status s) {
    switch (s) {
    case tlm::TLM_ADDRESS_ERROR_RESPONSE: return "decode error (no register at this offset)";
    case tlm::TLM_BURST_ERROR_RESPONSE: return "unsupported access size";
    default: return "slave error";
    }
}
}  // namespace

bool ArmCpu::bus_access(const AddressWindow& w, uint64_t offset, unsigned size, uint64_t& value, bool write) {
    account();
    trans_.set_command(write ? tlm::TLM_WRITE_COMMAND : tlm::TLM_READ_COMMAND);
    trans_.set_address(w.base + offset);
    trans_.set_data_ptr(reinterpret_cast<unsigned char*>(&value));
    trans_.set_data_length(size);
    trans_.set_streaming_width(size);
    trans_.set_byte_enable_ptr(nullptr);
    trans_.set_dmi_allowed(false);
    trans_.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
    sc_core::sc_time delay = qk_.get_local_time();
    initiator_socket->b_transport(trans_, delay);
    qk_.set(delay);
    if (trans_.is_response_ok()) return true;
    char buf[256];
    std::snprintf(buf, sizeof buf, "bus error: %s on a %u-byte %s at 0x%" PRIx64 " (%s + 0x%" PRIx64
                  ") by the instruction at PC 0x%" PRIx64,
                  response_name(trans_.get_response_status()), size, write ? "write" : "read", w.base + offset,
                  w.name.c_str(), offset, pc());
    fault(buf);
    return false;
}

uint64_t ArmCpu::mmio_read(const AddressWindow& w, uint64_t offset, unsigned size) {
    uint64_t v = 0;
    bus_access(w, offset, size, v, false);
    return v;
}

void ArmCpu::mmio_write(const AddressWindow& w, uint64_t offset, unsigned size, uint64_t value) {
    if (!bus_access(w, offset, size, value, true)) return;
    // The device may have scheduled work: return to normal quantum steps.
    if (slice_limit_ > icount_ + quantum_instructions_) slice_limit_ = icount_ + quantum_instructions_;
    update_block_limit();
}

void ArmCpu::on_semihosting(uint64_t address) {
    account();
    const uint32_t op = static_cast<uint32_t>(read_reg(uc_, UC_ARM64_REG_X0));
    const uint64_t param = read_reg(uc_, UC_ARM64_REG_X1);
    const Semihosting::Result r = semihosting_.call(op, param, *semihosting_host_);
    if (r.bad_pointer) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "semihosting call 0x%x at PC 0x%" PRIx64 " passed a bad pointer 0x%" PRIx64, op,
                      address, param);
        fault(buf);
        return;
    }
    write_reg(uc_, UC_ARM64_REG_X0, r.x0);
    write_reg(uc_, UC_ARM64_REG_PC, address + 4);
    if (r.exit) halt(CpuStop::Kind::exit, r.exit_code, "");
}

void ArmCpu::on_wfi(uint64_t address) {
    write_reg(uc_, UC_ARM64_REG_PC, address + 4);
    wfi_hit_ = true;
    update_block_limit();
    uc_emu_stop(uc_);
}

bool ArmCpu::on_unmapped(int type, uint64_t address, int size, int64_t) {
    const bool fetch = type == UC_MEM_FETCH_UNMAPPED;
    const bool write = type == UC_MEM_WRITE_UNMAPPED;
    // Unicorn (2.1) restores the PC of the faulting load or store before
    // calling this hook.
    char buf[200];
    if (fetch)
        std::snprintf(buf, sizeof buf, "unmapped instruction fetch at address 0x%" PRIx64, address);
    else
        std::snprintf(buf, sizeof buf, "unmapped access: %d-byte %s at address 0x%" PRIx64
                      " by the instruction at PC 0x%" PRIx64, size, write ? "write" : "read", address, pc());
    fault(buf);
    return false;
}

void ArmCpu::on_exception(uint32_t intno) {
    const uint64_t at = pc();
    uint32_t insn = 0;
    // SVC reports the address after it; the others the faulting instruction.
    const uint64_t insn_address = intno == EXCP_SWI ? at - 4 : at;
    uc_mem_read(uc_, insn_address, &insn, 4);
    const uint64_t imm16 = (insn >> 5) & 0xFFFF;
    switch (intno) {
    case EXCP_SWI: enter_exception(kVectorSync, at, (0x15ull << 26) | kEsrIl | imm16); return;
    case EXCP_UDEF: enter_exception(kVectorSync, at, kEsrIl); return;
    case EXCP_BKPT: enter_exception(kVectorSync, at, (0x3Cull << 26) | kEsrIl | imm16); return;
    default: break;
    }
    char buf[200];
    std::snprintf(buf, sizeof buf, "%s (QEMU exception %u) at PC 0x%" PRIx64 ", instruction 0x%08x; FAR_EL1 0x%" PRIx64,
                  exception_name(intno), intno, at, insn, read_reg(uc_, UC_ARM64_REG_FAR_EL1));
    fault(buf);
}

void ArmCpu::enter_exception(uint64_t vector_offset, uint64_t return_address, uint64_t esr) {
    const uint64_t pstate = read_reg(uc_, UC_ARM64_REG_PSTATE);
    // From EL1 with SP_EL1 selected: the "current EL with SPx" vectors.
    const uint64_t group = (pstate & kPstateSpSel) ? kVectorSpx : 0;
    const uint64_t vector = read_reg(uc_, UC_ARM64_REG_VBAR_EL1) + group + vector_offset;
    // Zeroed or unmapped memory there is no handler (0x00000000 is UDF #0,
    // which would enter the same vector forever): the VP reports it instead.
    uint32_t handler = 0;
    if (uc_mem_read(uc_, vector, &handler, 4) != UC_ERR_OK || handler == 0) {
        char buf[200];
        std::snprintf(buf, sizeof buf, "unhandled exception: %s (ESR 0x%08" PRIx64 ") at PC 0x%" PRIx64
                      ", and no handler at VBAR_EL1 + 0x%03" PRIx64 " = 0x%" PRIx64,
                      vector_offset == kVectorIrq ? "IRQ" : esr >> 26 == 0x15 ? "SVC" : esr >> 26 == 0x3C ? "BRK"
                                                                                              : "undefined instruction",
                      esr, pc(), group + vector_offset, vector);
        fault(buf);
        return;
    }
    write_sysreg(uc_, 3, 0, 4, 0, 0, pstate);  // SPSR_EL1
    write_reg(uc_, UC_ARM64_REG_ELR_EL1, return_address);
    if (vector_offset == kVectorSync) write_reg(uc_, UC_ARM64_REG_ESR_EL1, esr);
    write_reg(uc_, UC_ARM64_REG_PSTATE, (pstate & ~kPstateModeMask) | kModeEl1h | kPstateDaif);
    write_reg(uc_, UC_ARM64_REG_PC, vector);
}

void ArmCpu::take_irq() {
    const uint64_t pstate = read_reg(uc_, UC_ARM64_REG_PSTATE);
    if (!(pstate & kPstateSpSel)) {
        fault("IRQ taken while running on SP_EL0 (EL1t), which this model does not support");
        return;
    }
    enter_exception(kVectorIrq, pc(), 0);
}

bool ArmCpu::on_sysreg(bool write, int reg, uint32_t op0, uint32_t op1, uint32_t crn, uint32_t crm, uint32_t op2) {
    const uint32_t key = sysreg(op0, op1, crn, crm, op2);
    account();
    if (write) return timer.write(key, now(), read_reg(uc_, reg));
    uint64_t value;
    if (!timer.read(key, now(), value)) return false;
    if (reg != UC_ARM64_REG_XZR) write_reg(uc_, reg, value);
    return true;
}

}  // namespace stereovp
