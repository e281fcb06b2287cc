#include "models/cpu/arm_cpu.h"

#include <unicorn/unicorn.h>

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "models/common/trace_recorder.h"
#include "models/cpu/register_dump.h"
#include "models/cpu/unicorn_util.h"
#include "models/debug/insn_tracer.h"
#include "models/debug/symbolizer.h"

namespace stereovp {

using sc_core::sc_time;

using aarch64::kNoUntil;

namespace {
constexpr uint32_t kWfiEncoding = 0xD503207F;
}  // namespace

/// Semihosting sees guest memory and time through the CPU.
class ArmCpu::SemihostingHost : public Semihosting::Host {
public:
    explicit SemihostingHost(ArmCpu& cpu) : cpu_(cpu) {}
    // Semihosting passes virtual addresses: translated as the firmware's own load or store would be.
    bool read_memory(uint64_t a, void* d, uint64_t n) override { return cpu_.read_virtual(a, d, n, MmuAccess::read); }
    bool write_memory(uint64_t a, const void* d, uint64_t n) override { return cpu_.write_virtual(a, d, n); }
    uint64_t now_ps() override { return cpu_.now().value(); }
    void output(int fd, std::string_view text) override {
        if (fd == 2) {
            std::fwrite(text.data(), 1, text.size(), stderr);
        } else {
            cpu_.semihosting_console_.write(text);
        }
    }

private:
    ArmCpu& cpu_;
};

/// Static trampolines from Unicorn's C callbacks into the CPU object.
struct UnicornCallbacks {
    static void block(uc_engine* uc, uint64_t a, uint32_t s, void* u) {
        if (!static_cast<ArmCpu*>(u)->on_block(a, s)) uc_emu_stop(uc);
    }
    static uint64_t mmio_read(uc_engine*, uint64_t off, unsigned size, void* u) {
        auto* m = static_cast<ArmCpu::MmioWindow*>(u);
        return m->cpu->mmio_read(m->window, off, size);
    }
    static void mmio_write(uc_engine*, uint64_t off, unsigned size, uint64_t value, void* u) {
        auto* m = static_cast<ArmCpu::MmioWindow*>(u);
        m->cpu->mmio_write(m->window, off, size, value);
    }
    static void semihosting(uc_engine*, uint64_t a, uint32_t, void* u) { static_cast<ArmCpu*>(u)->on_semihosting(a); }
    static void wfi(uc_engine*, uint64_t a, uint32_t, void* u) { static_cast<ArmCpu*>(u)->on_wfi(a); }
    static void trace_insn(uc_engine*, uint64_t a, uint32_t, void* u) { static_cast<ArmCpu*>(u)->on_trace_insn(a); }
    static void fp_candidate(uc_engine*, uint64_t a, uint32_t, void* u) { static_cast<ArmCpu*>(u)->on_fp_candidate(a); }
    static bool unmapped(uc_engine*, uc_mem_type t, uint64_t a, int s, int64_t v, void* u) {
        return static_cast<ArmCpu*>(u)->on_unmapped(t, a, s, v);
    }
    static void exception(uc_engine*, uint32_t intno, void* u) { static_cast<ArmCpu*>(u)->on_exception(intno); }
    static uint32_t mrs(uc_engine*, uc_arm64_reg reg, const uc_arm64_cp_reg* cp, void* u) {
        return static_cast<ArmCpu*>(u)->on_sysreg(false, reg, cp->op0, cp->op1, cp->crn, cp->crm, cp->op2);
    }
    static uint32_t msr(uc_engine*, uc_arm64_reg reg, const uc_arm64_cp_reg* cp, void* u) {
        return static_cast<ArmCpu*>(u)->on_sysreg(true, reg, cp->op0, cp->op1, cp->crn, cp->crm, cp->op2);
    }
};

ArmCpu::ArmCpu(sc_core::sc_module_name name, const CpuParams& params, std::vector<AddressWindow> address_map,
               ElfImage firmware)
    : sc_module(name),
      initiator_socket("initiator_socket"),
      timer("timer", params.timer_frequency_hz),
      params_(params),
      address_map_(std::move(address_map)),
      firmware_(std::move(firmware)),
      semihosting_host_(std::make_unique<SemihostingHost>(*this)) {
    if (!firmware_.path.empty()) symbols_ = std::make_unique<Symbolizer>(firmware_.path);
    uc_ = open_unicorn_a53();
    quantum_instructions_ =
        static_cast<uint64_t>(params_.quantum.to_seconds() * static_cast<double>(params_.frequency_hz) / params_.cpi);
    qk_.set_global_quantum(params_.quantum);
    qk_.reset();
    SC_HAS_PROCESS(ArmCpu);
    SC_THREAD(run);
}

ArmCpu::~ArmCpu() { close_unicorn(uc_); }

uint64_t ArmCpu::pc() const { return read_reg(uc_, UC_ARM64_REG_PC); }

sc_time ArmCpu::now() const { return sc_core::sc_time_stamp() + qk_.get_local_time(); }

void ArmCpu::set_irq(bool level) {
    irq_level_ = level;
    update_block_limit();
    if (level) irq_event_.notify(sc_core::SC_ZERO_TIME);
}

void ArmCpu::set_fiq(bool level) {
    fiq_level_ = level;
    update_block_limit();
    if (level) irq_event_.notify(sc_core::SC_ZERO_TIME);
}

void ArmCpu::halt(CpuStop::Kind kind, int code, std::string message) {
    if (stop_.kind != CpuStop::Kind::none) return;
    stop_ = CpuStop{kind, code, std::move(message), {}};
    update_block_limit();
    uc_emu_stop(uc_);
}

void ArmCpu::fault(const std::string& what) {
    if (stop_.kind != CpuStop::Kind::none) return;
    const std::string where = symbols_ ? symbols_->describe(pc()) : "";
    std::string registers = dump_registers(uc_);
    // A debugger sees the faulting state first; the run ends whatever it answers.
    if (gdb_ && gdb_->connected()) {
        account();
        gdb_->stopped(*this, GdbServer::StopReason{11});
    }
    halt(CpuStop::Kind::fault, 0, where.empty() ? what : what + " (" + where + ")");
    stop_.registers = std::move(registers);
}

void ArmCpu::run() {
    // An exception must not leave this thread: SystemC would end the run with
    // its own "uncaught exception" report instead of saying what was wrong.
    try {
        map_memory();
        load_firmware();
        if (stop_.kind == CpuStop::Kind::none) install_hooks();
        if (stop_.kind == CpuStop::Kind::none && params_.start_el != 1) change_exception_level(params_.start_el, firmware_.entry);
    } catch (const std::exception& e) {
        halt(CpuStop::Kind::bad_image, 2, std::string("cannot load the firmware: ") + e.what());
    }
    while (stop_.kind == CpuStop::Kind::none) {
        if (debug_stop_) {
            serve_debugger();
            if (stop_.kind != CpuStop::Kind::none) break;
        }
        if ((irq_level_ || fiq_level_) && interrupt_unmasked()) {
            // The core runs ahead of the rest of the SoC: bring SystemC up to its time first, so an
            // interrupt the firmware has just cleared (a timer's IMASK, a device's status) is not taken.
            qk_.sync();
            if ((irq_level_ || fiq_level_) && interrupt_unmasked()) take_interrupt();
        }
        if (gdb_step_)
            execute_step();
        else
            execute_slice();
        take_pending_exception();
        if (stop_.kind != CpuStop::Kind::none) break;
        if (debug_stop_) continue;
        if (wfi_hit_) {
            wfi_hit_ = false;
            idle_until_interrupt();
        } else if (qk_.need_sync() || now() >= time_limit_) {
            qk_.sync();
        }
    }
    qk_.sync();
    sc_core::sc_stop();
}

void ArmCpu::map_memory() {
    check_uc(uc_mem_map(uc_, aarch64::kStepPage, aarch64::kStepPageSize, UC_PROT_READ | UC_PROT_EXEC), "map the EL step page");
    const uint32_t eret = aarch64::kEretEncoding;
    check_uc(uc_mem_write(uc_, aarch64::kStepPage, &eret, sizeof eret), "write the EL step");
    // Windows must not move once Unicorn holds pointers to them.
    ram_windows_.clear();
    mmio_windows_.clear();
    mmio_windows_.reserve(address_map_.size());
    for (const auto& w : address_map_) {
        tlm::tlm_generic_payload t;
        tlm::tlm_dmi dmi;
        t.set_address(w.base);
        t.set_command(tlm::TLM_READ_COMMAND);
        if (initiator_socket->get_direct_mem_ptr(t, dmi) && dmi.get_start_address() <= w.base &&
            dmi.get_end_address() >= w.base + w.size - 1 && dmi.is_read_write_allowed()) {
            uint8_t* host = dmi.get_dmi_ptr() + (w.base - dmi.get_start_address());
            check_uc(uc_mem_map_ptr(uc_, w.base, w.size, UC_PROT_ALL, host), "map " + w.name);
            ram_windows_.push_back(w);
        } else {
            mmio_windows_.push_back({this, w});
            MmioWindow* stable = &mmio_windows_.back();
            check_uc(uc_mmio_map(uc_, w.base, w.size, &UnicornCallbacks::mmio_read, stable,
                                 &UnicornCallbacks::mmio_write, stable),
                     "map " + w.name);
        }
    }
}

void ArmCpu::load_firmware() {
    for (const auto& seg : firmware_.segments) {
        bool inside = false;
        for (const auto& w : ram_windows_)
            inside |= seg.address >= w.base && seg.address - w.base <= w.size && seg.memory_size <= w.size - (seg.address - w.base);
        if (!inside) {
            char buf[160];
            std::snprintf(buf, sizeof buf, "firmware segment [0x%" PRIx64 ", 0x%" PRIx64 ") is outside RAM",
                          seg.address, seg.address + seg.memory_size);
            std::string msg = buf;
            for (const auto& w : ram_windows_) {
                std::snprintf(buf, sizeof buf, " (%s is 0x%" PRIx64 "..0x%" PRIx64 ")", w.name.c_str(), w.base,
                              w.base + w.size - 1);
                msg += buf;
            }
            halt(CpuStop::Kind::bad_image, 2, msg);
            return;
        }
        if (!seg.bytes.empty()) check_uc(uc_mem_write(uc_, seg.address, seg.bytes.data(), seg.bytes.size()), "load segment");
        // The zero-filled rest (.bss) in bounded pieces: p_memsz can be as large as the RAM.
        static const std::vector<uint8_t> zeros(64 * 1024, 0);
        for (uint64_t done = seg.bytes.size(); done < seg.memory_size;) {
            const uint64_t n = std::min<uint64_t>(zeros.size(), seg.memory_size - done);
            check_uc(uc_mem_write(uc_, seg.address + done, zeros.data(), n), "zero segment");
            done += n;
        }
    }
    write_reg(uc_, UC_ARM64_REG_PC, firmware_.entry);
}

void ArmCpu::install_hooks() {
#ifdef UC_STEREOVP_BLOCK_COUNT
    // Counting in the generated code instead of a callback per block: the
    // callback was most of the VP's cost over bare Unicorn (docs/PERFORMANCE.md, ISS).
    check_uc(uc_stereovp_block_count(uc_, &icount_, &block_limit_), "inline instruction count");
#endif
    uc_hook h;
    check_uc(uc_hook_add(uc_, &h, UC_HOOK_BLOCK, reinterpret_cast<void*>(&UnicornCallbacks::block), this, 1, 0),
             "block hook");
    check_uc(uc_hook_add(uc_, &h, UC_HOOK_MEM_UNMAPPED, reinterpret_cast<void*>(&UnicornCallbacks::unmapped), this, 1, 0),
             "unmapped hook");
    check_uc(uc_hook_add(uc_, &h, UC_HOOK_INTR, reinterpret_cast<void*>(&UnicornCallbacks::exception), this, 1, 0),
             "exception hook");
    check_uc(uc_hook_add(uc_, &h, UC_HOOK_INSN, reinterpret_cast<void*>(&UnicornCallbacks::mrs), this, 1, 0,
                         UC_ARM64_INS_MRS),
             "MRS hook");
    check_uc(uc_hook_add(uc_, &h, UC_HOOK_INSN, reinterpret_cast<void*>(&UnicornCallbacks::msr), this, 1, 0,
                         UC_ARM64_INS_MSR),
             "MSR hook");
    if (insn_tracer_)
        check_uc(uc_hook_add(uc_, &h, UC_HOOK_CODE, reinterpret_cast<void*>(&UnicornCallbacks::trace_insn), this, 1, 0),
                 "instruction trace hook");
    // HLT #0xF000 and WFI get a code hook on their own address only, so the
    // rest of the code runs without per-instruction callbacks.
    for (const auto& seg : firmware_.segments) {
        if (!seg.executable) continue;
        for (uint64_t off = 0; off + 4 <= seg.bytes.size(); off += 4) {
            uint32_t insn;
            std::memcpy(&insn, seg.bytes.data() + off, 4);
            const uint64_t a = seg.address + off;
            if (insn == Semihosting::kHltEncoding)
                check_uc(uc_hook_add(uc_, &h, UC_HOOK_CODE, reinterpret_cast<void*>(&UnicornCallbacks::semihosting),
                                     this, a, a),
                         "semihosting hook");
            else if (insn == kWfiEncoding)
                check_uc(uc_hook_add(uc_, &h, UC_HOOK_CODE, reinterpret_cast<void*>(&UnicornCallbacks::wfi), this, a, a),
                         "WFI hook");
        }
    }
}

// Code translated before the hook existed would not call it: drop the firmware's translated code.
void ArmCpu::install_fp_trap_hook() {
    check_uc(uc_hook_add(uc_, &fp_trap_hook_handle_, UC_HOOK_CODE,
                         reinterpret_cast<void*>(&UnicornCallbacks::fp_candidate), this, 1, 0),
             "FP trap hook");
    for (const auto& seg : firmware_.segments)
        if (seg.executable) uc_ctl_remove_cache(uc_, seg.address, seg.address + seg.memory_size);
    fp_trap_hook_ = true;
}

// Unicorn drops the code translated with the hook itself.
void ArmCpu::remove_fp_trap_hook() {
    check_uc(uc_hook_del(uc_, fp_trap_hook_handle_), "remove the FP trap hook");
    fp_trap_hook_ = false;
}

uint64_t ArmCpu::budget_instructions() const {
    // Running past the quantum is exact while no other process has anything
    // scheduled: nobody could observe the difference.
    const sc_time start = sc_core::sc_time_stamp();
    sc_time end = start + params_.quantum;
    const sc_time next = sc_core::sc_time_to_pending_activity();
    if (next != sc_core::sc_max_time() && start + next > end) end = start + next;
    if (next == sc_core::sc_max_time()) end = time_limit_;
    if (end > time_limit_) end = time_limit_;
    const sc_time mine = now();
    if (end <= mine) return 1;
    const double seconds = (end - mine).to_seconds();
    const double n = seconds * static_cast<double>(params_.frequency_hz) / params_.cpi;
    return n < 1 ? 1 : n > 1e15 ? static_cast<uint64_t>(1e15) : static_cast<uint64_t>(n);
}

void ArmCpu::execute_slice() {
    slice_start_ = icount_;
    slice_limit_ = icount_ + budget_instructions();
    update_block_limit();
    resume_pc_.reset();
    const uc_err e = uc_emu_start(uc_, read_reg(uc_, UC_ARM64_REG_PC), kNoUntil, 0, 0);
    if (resume_pc_) write_reg(uc_, UC_ARM64_REG_PC, *resume_pc_);
    account();
    if (e != UC_ERR_OK && stop_.kind == CpuStop::Kind::none) {
        char buf[200];
        std::snprintf(buf, sizeof buf, "CPU stopped: %s at PC 0x%" PRIx64, uc_strerror(e), pc());
        std::string message = buf;
        // A PC in a register window (fetch from MMIO) names the device.
        for (const auto& m : mmio_windows_)
            if (pc() - m.window.base < m.window.size) message += ", in " + m.window.name + " (registers, not memory)";
        fault(message);
    }
}

void ArmCpu::account() {
    // Time from the instruction count, rounded once per call so the sum is
    // exact. A timer-polling loop (usleep) calls this on every counter read:
    // the rounded time of what is already accounted is kept, not recomputed.
    const uint64_t total_ps = static_cast<uint64_t>(std::llround(static_cast<double>(icount_) * params_.cpi * 1e12 /
                                                                 static_cast<double>(params_.frequency_hz)));
    const uint64_t delta = total_ps - accounted_ps_;
    accounted_ = icount_;
    accounted_ps_ = total_ps;
    if (delta) qk_.inc(sc_time::from_value(delta));
}

void ArmCpu::set_trace(TraceRecorder* trace) {
    trace_ = trace;
    if (trace_) trace_track_ = trace_->track(trace_->process("CPU"), "core");
}

void ArmCpu::finish_trace() {
    if (trace_ && !in_wfi_ && sc_core::sc_time_stamp() > running_since_)
        trace_->span(trace_track_, "cpu", "running", running_since_, sc_core::sc_time_stamp() - running_since_);
}

void ArmCpu::idle_until_interrupt() {
    in_wfi_ = true;
    qk_.sync();
    const sc_time idle_from = sc_core::sc_time_stamp();
    if (trace_ && idle_from > running_since_)
        trace_->span(trace_track_, "cpu", "running", running_since_, idle_from - running_since_, {{"pc", pc()}});
    while (!irq_level_ && !fiq_level_ && stop_.kind == CpuStop::Kind::none && sc_core::sc_time_stamp() < time_limit_) {
        // Every model is event driven: with nothing scheduled anywhere, no
        // interrupt can ever come, and waiting for the time limit would hide the bug.
        if (!sc_core::sc_pending_activity()) {
            char buf[160];
            std::snprintf(buf, sizeof buf,
                          "firmware hangs: WFI at PC 0x%" PRIx64 " waits for an interrupt that nothing will raise",
                          pc() - 4);
            halt(CpuStop::Kind::hang, 0, buf);
            break;
        }
        if (time_limit_ == sc_core::sc_max_time())
            wait(irq_event_);
        else
            wait(time_limit_ - sc_core::sc_time_stamp(), irq_event_);
    }
    in_wfi_ = false;
    running_since_ = sc_core::sc_time_stamp();
    if (trace_ && running_since_ > idle_from)
        trace_->span(trace_track_, "cpu", "WFI", idle_from, running_since_ - idle_from, {{"pc", pc()}});
}

void ArmCpu::update_block_limit() {
    // on_block must see every boundary while one of its stop reasons holds (the
    // ERET of an EL change; a pending interrupt waits for the firmware to unmask it), and for GDB and the
    // instruction trace, which need block_address_ and block_icount_.
    const bool every_block =
        stepping_ || wfi_hit_ || stop_.kind != CpuStop::Kind::none || irq_level_ || fiq_level_ || debug_stop_ || gdb_ ||
        insn_tracer_;
    block_limit_ = every_block ? 0 : slice_limit_;
}

bool ArmCpu::on_block(uint64_t address, uint32_t size) {
    if (stepping_) {
        if (address == aarch64::kStepPage) return true;  // the ERET of an EL change
        resume_pc_ = address;                            // the new EL's first block: not run yet
        return false;
    }
    const uint64_t n = size / 4;
    // uc_emu_stop from a code hook that also moved the PC does not end the
    // run; the next block boundary does. A block that would overrun the slice
    // is left for the next slice, unless it is the slice's first.
    // A pending interrupt is taken at the first block boundary after the firmware
    // unmasks it (MSR DAIFClr ends a block with its ISB).
    const bool unmasked_irq = (irq_level_ || fiq_level_) && interrupt_unmasked();
    const bool stop = wfi_hit_ || stop_.kind != CpuStop::Kind::none || unmasked_irq ||
                      (icount_ + n > slice_limit_ && icount_ > slice_start_) || debug_stop_ ||
                      (gdb_ && poll_debugger());
    if (stop) {
        // The block has not run. Unicorn's PC register can still hold an
        // earlier block of a chain, so remember where to resume.
        resume_pc_ = address;
        return false;
    }
    block_address_ = address;
    block_icount_ = icount_;
    icount_ += n;
    return true;
}

void ArmCpu::on_trace_insn(uint64_t address) {
    // Instructions before this one that the quantum keeper has not seen yet
    // (negative when a bus access inside this block accounted the whole block).
    const int64_t pending = static_cast<int64_t>(block_icount_ + (address - block_address_) / 4) -
                            static_cast<int64_t>(accounted_);
    const double ps = static_cast<double>(pending) * params_.cpi * 1e12 / static_cast<double>(params_.frequency_hz);
    const int64_t t = static_cast<int64_t>(now().value()) + std::llround(ps);
    uint32_t insn = 0;
    uc_mem_read(uc_, address, &insn, 4);
    insn_tracer_->record(t < 0 ? 0 : static_cast<uint64_t>(t), address, insn);
}

}  // namespace stereovp
