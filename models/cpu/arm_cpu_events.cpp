// What the core does when Unicorn calls back: bus accesses, semihosting, WFI,
// system registers and unmapped accesses (exceptions: arm_cpu_exceptions.cpp).
#include <unicorn/unicorn.h>

#include <cinttypes>
#include <cstdio>

#include "models/cpu/arm_cpu.h"
#include "models/cpu/unicorn_util.h"

namespace stereovp {

namespace {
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

// A watchpoint's memory hook runs before the access and stops the core; the
// instruction is then abandoned after its access and runs again on resume (GDB
// steps over it). Its first access must not reach the device: a read that
// clears (GICC_IAR, a clear-on-read status) or a write that toggles would
// otherwise act twice.
uint64_t ArmCpu::mmio_read(const AddressWindow& w, uint64_t offset, unsigned size) {
    uint64_t v = 0;
    if (!debug_stop_) bus_access(w, offset, size, v, false);
    return v;
}

void ArmCpu::mmio_write(const AddressWindow& w, uint64_t offset, unsigned size, uint64_t value) {
    if (debug_stop_ || !bus_access(w, offset, size, value, true)) return;
    // The device may have scheduled work: return to normal quantum steps.
    if (slice_limit_ > icount_ + quantum_instructions_) slice_limit_ = icount_ + quantum_instructions_;
    update_block_limit();
}

void ArmCpu::on_semihosting(uint64_t address) {
    if (stepping_) return;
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
    if (stepping_) return;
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

// For a register Unicorn does not know, its "skip" path leaves the PC on the
// instruction; moving it on here also ends the slice, which resumes after it.
bool ArmCpu::step_over_unknown_sysreg() {
    write_reg(uc_, UC_ARM64_REG_PC, pc() + 4);
    return true;
}

bool ArmCpu::on_sysreg(bool write, int reg, uint32_t op0, uint32_t op1, uint32_t crn, uint32_t crm, uint32_t op2) {
    const uint32_t key = sysreg(op0, op1, crn, crm, op2);
    account();
    if (write) {
        // Exception entry needs to know which ELs have a vector table; Unicorn still does the write.
        for (unsigned el = 1; el < 4; ++el)
            if (key == aarch64::kVbar[el].key()) vbar_written_[el] = true;
        for (const aarch64::SysReg& r : {aarch64::CPACR_EL1, aarch64::CPTR_EL2, aarch64::CPTR_EL3, aarch64::SCR_EL3})
            if (key == r.key()) refresh_fp_traps(key, read_reg(uc_, reg));
        // CNTFRQ_EL0 is writable only at the highest EL; below it the write is ignored here.
        if (key == GenericTimer::CNTFRQ_EL0 && current_el() != 3) return true;
        const uint64_t value = read_reg(uc_, reg);
        if (timer.write(key, now(), value)) return true;
        return current_el() > 0 && impdef_.write(key, value) && step_over_unknown_sysreg();
    }
    uint64_t value;
    if (!timer.read(key, now(), value)) {
        if (current_el() == 0 || !impdef_.read(key, value)) return false;
        step_over_unknown_sysreg();
    }
    if (reg != UC_ARM64_REG_XZR) write_reg(uc_, reg, value);
    return true;
}

}  // namespace stereovp
