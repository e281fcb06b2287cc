// The core as a GDB target (--gdb): registers, memory, breakpoints,
// watchpoints, single step and the stop loop. Simulated time stands still
// while GDB holds the core: the stop loop runs inside the CPU's thread
// without returning to the SystemC kernel.
#include <unicorn/unicorn.h>

#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "models/cpu/arm_cpu.h"
#include "models/cpu/unicorn_util.h"
#include "models/debug/register_map.h"

namespace stereovp {

namespace {
constexpr uint64_t kNone = ~uint64_t{0};
constexpr uint32_t kPollBlocks = 1u << 14;  // blocks between checks for Ctrl-C or a new connection
constexpr int kSigInt = 2, kSigTrap = 5, kSigSegv = 11;

// Register numbers of target_xml(), after x0..x30, sp, pc, cpsr.
constexpr int kRegSp = 31, kRegPc = 32, kRegCpsr = 33, kRegV0 = 34, kRegFpsr = 66, kRegFpcr = 67, kRegSys = 68;
struct SysReg {
    const char* name;
    int uc_reg;  // 0: through the CP interface below
    uint32_t op0, op1, crn, crm, op2;
};
// EL2 and EL3 too: firmware started at EL3 (cpu.start_el) takes its
// exceptions there, and its MMU is set up through the EL3 registers.
constexpr SysReg kSysRegs[] = {
    {"elr_el1", UC_ARM64_REG_ELR_EL1, 0, 0, 0, 0, 0}, {"esr_el1", UC_ARM64_REG_ESR_EL1, 0, 0, 0, 0, 0},
    {"far_el1", UC_ARM64_REG_FAR_EL1, 0, 0, 0, 0, 0}, {"spsr_el1", 0, 3, 0, 4, 0, 0},
    {"vbar_el1", UC_ARM64_REG_VBAR_EL1, 0, 0, 0, 0, 0}, {"sctlr_el1", 0, 3, 0, 1, 0, 0},
    {"sp_el0", UC_ARM64_REG_SP_EL0, 0, 0, 0, 0, 0},   {"tpidr_el0", UC_ARM64_REG_TPIDR_EL0, 0, 0, 0, 0, 0},
    {"ttbr0_el1", 0, 3, 0, 2, 0, 0},  {"tcr_el1", 0, 3, 0, 2, 0, 2},  {"mair_el1", 0, 3, 0, 10, 2, 0},
    {"elr_el2", 0, 3, 4, 4, 0, 1},    {"esr_el2", 0, 3, 4, 5, 2, 0},  {"far_el2", 0, 3, 4, 6, 0, 0},
    {"spsr_el2", 0, 3, 4, 4, 0, 0},   {"vbar_el2", 0, 3, 4, 12, 0, 0}, {"sctlr_el2", 0, 3, 4, 1, 0, 0},
    {"hcr_el2", 0, 3, 4, 1, 1, 0},    {"sp_el1", 0, 3, 4, 4, 1, 0},
    {"elr_el3", 0, 3, 6, 4, 0, 1},    {"esr_el3", 0, 3, 6, 5, 2, 0},  {"far_el3", 0, 3, 6, 6, 0, 0},
    {"spsr_el3", 0, 3, 6, 4, 0, 0},   {"vbar_el3", 0, 3, 6, 12, 0, 0}, {"sctlr_el3", 0, 3, 6, 1, 0, 0},
    {"scr_el3", 0, 3, 6, 1, 1, 0},    {"sp_el2", 0, 3, 6, 4, 1, 0},   {"ttbr0_el3", 0, 3, 6, 2, 0, 0},
    {"tcr_el3", 0, 3, 6, 2, 0, 2},    {"mair_el3", 0, 3, 6, 10, 2, 0},
};
constexpr int kRegCount = kRegSys + static_cast<int>(std::size(kSysRegs));

std::vector<uint8_t> le_bytes(uint64_t v, std::size_t n) {
    std::vector<uint8_t> b(n);
    std::memcpy(b.data(), &v, n);
    return b;
}
uint64_t from_le(const std::vector<uint8_t>& b) {
    uint64_t v = 0;
    std::memcpy(&v, b.data(), std::min<std::size_t>(b.size(), 8));
    return v;
}
}  // namespace

struct DebugCallbacks {
    static void breakpoint(uc_engine*, uint64_t a, uint32_t, void* u) { static_cast<ArmCpu*>(u)->on_breakpoint(a); }
    static void watch(uc_engine*, uc_mem_type type, uint64_t a, int size, int64_t, void* u) {
        static_cast<ArmCpu*>(u)->on_watch(type == UC_MEM_WRITE, a, size);
    }
};

void ArmCpu::attach_debugger(GdbServer* server, bool wait_at_entry) {
    gdb_ = server;
    if (wait_at_entry) debug_stop_ = GdbServer::StopReason{kSigTrap};
    poll_countdown_ = kPollBlocks;
}

void ArmCpu::end_debug_session(bool exited, int status_or_signal) {
    if (!gdb_ || !gdb_->connected()) return;
    if (exited)
        gdb_->exited(status_or_signal);
    else
        gdb_->terminated(status_or_signal);
}

bool ArmCpu::poll_debugger() {
    if (--poll_countdown_ != 0) return false;
    poll_countdown_ = kPollBlocks;
    if (!gdb_->connected()) {
        if (gdb_->poll_accept()) debug_stop_ = GdbServer::StopReason{kSigTrap};
    } else if (gdb_->interrupt_requested()) {
        debug_stop_ = GdbServer::StopReason{kSigInt};
    }
    return debug_stop_.has_value();
}

void ArmCpu::serve_debugger() {
    const GdbServer::StopReason why = *debug_stop_;
    debug_stop_.reset();
    if (!gdb_->connected()) gdb_->accept_connection();
    account();
    switch (gdb_->stopped(*this, why)) {
    case GdbServer::Resume::cont: break;
    case GdbServer::Resume::step: gdb_step_ = true; break;
    case GdbServer::Resume::detach: clear_debug_hooks(); break;
    case GdbServer::Resume::kill: halt(CpuStop::Kind::killed, 0, "killed by the debugger"); break;
    }
    skip_breakpoint_ = pc();  // resuming from a breakpoint executes it
}

void ArmCpu::execute_step() {
    gdb_step_ = false;
    const uint64_t before = icount_;
    slice_start_ = icount_;
    slice_limit_ = icount_ + 1;
    update_block_limit();
    resume_pc_.reset();
    // Translated blocks predate the one-instruction count hook Unicorn adds.
    uc_ctl_flush_tb(uc_);
    const uc_err e = uc_emu_start(uc_, pc(), kNone, 0, 1);
    if (resume_pc_) write_reg(uc_, UC_ARM64_REG_PC, *resume_pc_);
    // The block hook counted the whole block; one instruction ran (none if a
    // breakpoint or an interrupt stopped it first).
    if (icount_ > before) icount_ = before + 1;
    account();
    if (e != UC_ERR_OK && stop_.kind == CpuStop::Kind::none) fault(std::string("CPU stopped: ") + uc_strerror(e));
    if (!debug_stop_ && stop_.kind == CpuStop::Kind::none) debug_stop_ = GdbServer::StopReason{kSigTrap};
}

void ArmCpu::on_breakpoint(uint64_t address) {
    if (address == skip_breakpoint_) {
        skip_breakpoint_ = kNone;
        return;
    }
    // The instruction has not run: the block is counted only up to it.
    icount_ = block_icount_ + (address - block_address_) / 4;
    GdbServer::StopReason why{kSigTrap};
    why.breakpoint = true;
    debug_stop_ = why;
    uc_emu_stop(uc_);
}

void ArmCpu::on_watch(bool write, uint64_t address, int size) {
    for (const auto& w : watchpoints_) {
        if (address + static_cast<uint64_t>(size) <= w.address || address >= w.address + w.length) continue;
        const bool hit = w.kind == Watch::access || (w.kind == Watch::write) == write;
        if (!hit || debug_stop_) continue;
        GdbServer::StopReason why{kSigTrap};
        why.watch = w.kind == Watch::write ? "watch" : w.kind == Watch::read ? "rwatch" : "awatch";
        why.watch_address = w.address;
        debug_stop_ = why;
        uc_emu_stop(uc_);  // before the access: the instruction runs again on resume (mmio_read)
    }
}

void ArmCpu::clear_debug_hooks() {
    for (const auto& [address, hook] : breakpoints_) {
        uc_hook_del(uc_, hook);
        uc_ctl_remove_cache(uc_, address, address + 4);
    }
    breakpoints_.clear();
    for (const auto& w : watchpoints_) uc_hook_del(uc_, w.hook);
    if (!watchpoints_.empty()) uc_ctl_flush_tb(uc_);
    watchpoints_.clear();
}

bool ArmCpu::set_breakpoint(uint64_t address, bool insert) {
    auto it = breakpoints_.find(address);
    if (insert) {
        if (it != breakpoints_.end()) return true;
        uc_hook h;
        if (uc_hook_add(uc_, &h, UC_HOOK_CODE, reinterpret_cast<void*>(&DebugCallbacks::breakpoint), this, address,
                        address) != UC_ERR_OK)
            return false;
        breakpoints_[address] = h;
    } else {
        if (it == breakpoints_.end()) return true;
        uc_hook_del(uc_, it->second);
        breakpoints_.erase(it);
    }
    // Hooks are compiled into translated blocks: retranslate the one holding it.
    uc_ctl_remove_cache(uc_, address, address + 4);
    return true;
}

bool ArmCpu::set_watchpoint(Watch kind, uint64_t address, uint64_t length, bool insert) {
    if (length == 0) return false;
    if (insert) {
        const int type = kind == Watch::write ? UC_HOOK_MEM_WRITE
                         : kind == Watch::read ? UC_HOOK_MEM_READ
                                               : UC_HOOK_MEM_READ | UC_HOOK_MEM_WRITE;
        uc_hook h;
        if (uc_hook_add(uc_, &h, type, reinterpret_cast<void*>(&DebugCallbacks::watch), this, address,
                        address + length - 1) != UC_ERR_OK)
            return false;
        watchpoints_.push_back({kind, address, length, h});
    } else {
        for (auto it = watchpoints_.begin(); it != watchpoints_.end(); ++it) {
            if (it->kind != kind || it->address != address || it->length != length) continue;
            uc_hook_del(uc_, it->hook);
            watchpoints_.erase(it);
            break;
        }
    }
    // Memory hooks make translated code take the slow path for every access
    // (and only code translated after they exist does).
    uc_ctl_flush_tb(uc_);
    uc_ctl_flush_tlb(uc_);
    return true;
}

int ArmCpu::general_register_count() const { return kRegCount; }

bool ArmCpu::read_register(int regno, std::vector<uint8_t>& bytes) {
    if (regno < 0 || regno >= kRegCount) return false;
    if (regno <= 30) bytes = le_bytes(read_reg(uc_, x_register(regno)), 8);
    else if (regno == kRegSp) bytes = le_bytes(read_reg(uc_, UC_ARM64_REG_SP), 8);
    else if (regno == kRegPc) bytes = le_bytes(read_reg(uc_, UC_ARM64_REG_PC), 8);
    else if (regno == kRegCpsr) bytes = le_bytes(read_reg(uc_, UC_ARM64_REG_PSTATE), 4);
    else if (regno < kRegFpsr) {
        bytes.assign(16, 0);
        uc_reg_read(uc_, UC_ARM64_REG_Q0 + (regno - kRegV0), bytes.data());
    } else if (regno == kRegFpsr) bytes = le_bytes(read_reg(uc_, UC_ARM64_REG_FPSR), 4);
    else if (regno == kRegFpcr) bytes = le_bytes(read_reg(uc_, UC_ARM64_REG_FPCR), 4);
    else {
        const SysReg& s = kSysRegs[regno - kRegSys];
        bytes = le_bytes(s.uc_reg ? read_reg(uc_, s.uc_reg) : read_sysreg(uc_, s.op0, s.op1, s.crn, s.crm, s.op2), 8);
    }
    return true;
}

bool ArmCpu::write_register(int regno, const std::vector<uint8_t>& bytes) {
    if (regno < 0 || regno >= kRegCount) return false;
    const uint64_t v = from_le(bytes);
    if (regno <= 30) write_reg(uc_, x_register(regno), v);
    else if (regno == kRegSp) write_reg(uc_, UC_ARM64_REG_SP, v);
    else if (regno == kRegPc) write_reg(uc_, UC_ARM64_REG_PC, v);
    else if (regno == kRegCpsr) write_reg(uc_, UC_ARM64_REG_PSTATE, v);
    else if (regno < kRegFpsr) {
        std::vector<uint8_t> q(bytes);
        q.resize(16);
        uc_reg_write(uc_, UC_ARM64_REG_Q0 + (regno - kRegV0), q.data());
    } else if (regno == kRegFpsr) write_reg(uc_, UC_ARM64_REG_FPSR, v);
    else if (regno == kRegFpcr) write_reg(uc_, UC_ARM64_REG_FPCR, v);
    else {
        const SysReg& s = kSysRegs[regno - kRegSys];
        if (s.uc_reg) write_reg(uc_, s.uc_reg, v);
        else write_sysreg(uc_, s.op0, s.op1, s.crn, s.crm, s.op2, v);
    }
    return true;
}

bool ArmCpu::in_ram(uint64_t address, std::size_t n) const {
    for (const auto& w : ram_windows_)
        if (address >= w.base && address - w.base < w.size && n <= w.size - (address - w.base)) return true;
    return false;
}

bool ArmCpu::debug_bus(uint64_t address, uint8_t* data, std::size_t n, bool write) {
    // Register slaves answer 32-bit debug accesses; memories any length.
    auto access = [&](uint64_t a, uint8_t* d, unsigned len) {
        tlm::tlm_generic_payload t;
        t.set_command(write ? tlm::TLM_WRITE_COMMAND : tlm::TLM_READ_COMMAND);
        t.set_address(a);
        t.set_data_ptr(d);
        t.set_data_length(len);
        t.set_streaming_width(len);
        return initiator_socket->transport_dbg(t) == len;
    };
    if (access(address, data, static_cast<unsigned>(n))) return true;
    if (address % 4 || n % 4) return false;
    for (std::size_t off = 0; off < n; off += 4)
        if (!access(address + off, data + off, 4)) return false;
    return true;
}

bool ArmCpu::read_memory(uint64_t address, uint8_t* data, std::size_t n) {
    if (in_ram(address, n)) return uc_mem_read(uc_, address, data, n) == UC_ERR_OK;
    return debug_bus(address, data, n, false);
}

bool ArmCpu::write_memory(uint64_t address, const uint8_t* data, std::size_t n) {
    if (in_ram(address, n)) {
        if (uc_mem_write(uc_, address, data, n) != UC_ERR_OK) return false;
        uc_ctl_remove_cache(uc_, address, address + n);  // GDB may patch code
        return true;
    }
    std::vector<uint8_t> copy(data, data + n);
    return debug_bus(address, copy.data(), n, true);
}

std::string ArmCpu::target_xml() const {
    std::ostringstream x;
    x << "<?xml version=\"1.0\"?>\n<!DOCTYPE target SYSTEM \"gdb-target.dtd\">\n<target>\n"
         "<architecture>aarch64</architecture>\n<feature name=\"org.gnu.gdb.aarch64.core\">\n";
    for (int i = 0; i <= 30; ++i) x << "<reg name=\"x" << i << "\" bitsize=\"64\" type=\"int\" regnum=\"" << i << "\"/>\n";
    x << "<reg name=\"sp\" bitsize=\"64\" type=\"data_ptr\"/>\n<reg name=\"pc\" bitsize=\"64\" type=\"code_ptr\"/>\n"
         "<reg name=\"cpsr\" bitsize=\"32\" type=\"int\"/>\n</feature>\n<feature name=\"org.gnu.gdb.aarch64.fpu\">\n"
         "<vector id=\"v2d\" type=\"ieee_double\" count=\"2\"/><vector id=\"v2u\" type=\"uint64\" count=\"2\"/>"
         "<vector id=\"v4f\" type=\"ieee_single\" count=\"4\"/><vector id=\"v4u\" type=\"uint32\" count=\"4\"/>"
         "<vector id=\"v16u\" type=\"uint8\" count=\"16\"/>\n<union id=\"aarch64v\"><field name=\"d\" type=\"v2d\"/>"
         "<field name=\"u\" type=\"v2u\"/><field name=\"s\" type=\"v4f\"/><field name=\"w\" type=\"v4u\"/>"
         "<field name=\"b\" type=\"v16u\"/><field name=\"q\" type=\"uint128\"/></union>\n";
    for (int i = 0; i < 32; ++i) x << "<reg name=\"v" << i << "\" bitsize=\"128\" type=\"aarch64v\" regnum=\"" << kRegV0 + i << "\"/>\n";
    x << "<reg name=\"fpsr\" bitsize=\"32\" type=\"int\"/>\n<reg name=\"fpcr\" bitsize=\"32\" type=\"int\"/>\n</feature>\n"
         "<feature name=\"org.stereovp.aarch64.system\">\n";
    for (const auto& s : kSysRegs) x << "<reg name=\"" << s.name << "\" bitsize=\"64\" type=\"int\" group=\"system\"/>\n";
    x << "</feature>\n</target>\n";
    return x.str();
}

std::string ArmCpu::monitor(const std::string& command) {
    std::istringstream in(command);
    std::string verb, arg;
    in >> verb >> arg;
    char buf[200];
    if (verb == "help")
        return "monitor time              simulated time and instructions\n"
               "monitor components        register windows of the SoC\n"
               "monitor regs COMPONENT    a component's registers (debug reads, no side effects)\n";
    if (verb == "time") {
        std::snprintf(buf, sizeof buf, "simulated time %s (%" PRIu64 " ps), %" PRIu64 " instructions\n",
                      now().to_string().c_str(), static_cast<uint64_t>(now().value()), icount_);
        return buf;
    }
    if (!register_map_ && (verb == "components" || verb == "regs")) return "no register map in this build\n";
    if (verb == "components") {
        std::string out;
        for (const auto& w : register_map_->windows()) {
            std::snprintf(buf, sizeof buf, "%-24s 0x%08" PRIx64 " size 0x%" PRIx64 "\n", w.label.c_str(), w.base, w.size);
            out += buf;
        }
        return out;
    }
    if (verb == "regs") {
        const auto windows = register_map_->windows_of(arg);
        if (windows.empty()) return "no component '" + arg + "' with registers; see 'monitor components'\n";
        std::string out;
        for (const auto* w : windows) {
            if (!w->registers) continue;
            for (std::size_t i = 0; i < w->registers->count; ++i) {
                const RegisterSpec& r = w->registers->registers[i];
                for (uint32_t k = 0; k < std::min<uint32_t>(r.count, 4); ++k) {
                    const uint64_t a = w->base + r.offset + uint64_t{k} * r.stride;
                    uint32_t v = 0;
                    if (debug_bus(a, reinterpret_cast<uint8_t*>(&v), 4, false))
                        std::snprintf(buf, sizeof buf, "%-36s 0x%08" PRIx64 " = 0x%08" PRIx32 "\n",
                                      register_map_->name(a).c_str(), a, v);
                    else
                        std::snprintf(buf, sizeof buf, "%-36s 0x%08" PRIx64 " = (no debug read)\n",
                                      register_map_->name(a).c_str(), a);
                    out += buf;
                }
            }
        }
        return out;
    }
    return "";
}

}  // namespace stereovp
