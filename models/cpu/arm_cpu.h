#pragma once
#include <cstdint>
#include <map>
#include <memory>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/tlm_quantumkeeper.h>

#include "models/common/console.h"
#include "models/cpu/a53_impdef_registers.h"
#include "models/cpu/aarch64_insn.h"
#include "models/cpu/aarch64_mmu.h"
#include "models/cpu/arm_cpu_state.h"
#include "models/cpu/elf_image.h"
#include "models/cpu/generic_timer.h"
#include "models/cpu/semihosting.h"
#include "models/debug/gdb_server.h"
#include "models/debug/gdb_target.h"

struct uc_struct;

namespace stereovp {

class InsnTracer;
class RegisterMap;
class Symbolizer;

/// @brief Parameters of the host core, from the config's `cpu` section.
struct CpuParams {
    uint64_t frequency_hz = 1'200'000'000;
    double cpi = 1.0;
    sc_core::sc_time quantum = sc_core::sc_time(1, sc_core::SC_US);
    uint64_t timer_frequency_hz = 100'000'000;
    unsigned start_el = 1;  ///< exception level at reset: 1 (as after a bootloader), 2 or 3 (as on the board)
};

/// @brief One window of the physical address map the core can reach.
struct AddressWindow {
    std::string name;
    uint64_t base;
    uint64_t size;
};

/// @brief Why the core stopped, with what firmware developers need to find the bug.
struct CpuStop {
    enum class Kind { none, exit, fault, hang, bad_image, killed };  ///< hang: WFI that nothing can wake
    Kind kind = Kind::none;
    int exit_code = 0;
    std::string message;  ///< one line, names PC and address for a fault
    std::string registers;  ///< for a fault: the register dump (several lines)
};

/// @brief Cortex-A53 host: Unicorn executing the firmware, as a TLM-2.0 initiator.
///
/// RAM that grants DMI is mapped into Unicorn directly; every other window is
/// uc_mmio_map'ed and each access becomes a b_transport carrying the quantum
/// keeper's local time. Time = instructions x CPI / frequency plus what the bus
/// annotates. WFI idles the core in simulated time until an interrupt is
/// pending. Exception entry is done here (arm_cpu_exceptions.cpp), because
/// Unicorn has no interrupt input and reports exceptions without taking them:
/// IRQ/FIQ routed by SCR_EL3/HCR_EL2 and masked by PSTATE, synchronous
/// exceptions with the ESR (and FAR for aborts) of the target EL, vectors at
/// VBAR_ELx. The core starts at `start_el`; Unicorn's own MMU translates, and
/// its translation, permission and alignment faults reach the firmware's
/// vectors. Firmware code must be identity-mapped for the WFI / semihosting
/// hooks, which sit on the ELF's addresses.
class ArmCpu : public sc_core::sc_module, public GdbTarget {
public:
    tlm_utils::simple_initiator_socket<ArmCpu> initiator_socket;
    GenericTimer timer;

    ArmCpu(sc_core::sc_module_name name, const CpuParams& params, std::vector<AddressWindow> address_map,
           ElfImage firmware);
    ~ArmCpu() override;

    /// Level of the IRQ input (the GIC's nIRQ output, active high here).
    void set_irq(bool level);
    /// Running and WFI slices on a "CPU" process of the trace (null: none).
    void set_trace(class TraceRecorder* trace);
    /// Ends the last running slice at the current time.
    void finish_trace();
    /// Level of the FIQ input (the GIC's nFIQ output, active high here).
    void set_fiq(bool level);
    /// Records every executed instruction (--trace-insn); set before the run.
    void set_insn_tracer(InsnTracer* tracer) { insn_tracer_ = tracer; }
    /// The firmware's symbols and line info (empty answers for an ELF without them).
    const Symbolizer* symbols() const { return symbols_.get(); }
    /// Debugging through GDB (--gdb): `wait_at_entry` stops before the first
    /// instruction (--gdb-wait); otherwise GDB may attach while it runs.
    void attach_debugger(GdbServer* server, bool wait_at_entry);
    /// Register names for the debugger's `monitor regs`.
    void set_register_map(const RegisterMap* map) { register_map_ = map; }
    /// Tells a connected GDB how the run ended (after the simulation stopped).
    void end_debug_session(bool exited, int status_or_signal);

    // GdbTarget (arm_cpu_debug.cpp)
    std::string target_xml() const override;
    bool read_register(int regno, std::vector<uint8_t>& bytes) override;
    bool write_register(int regno, const std::vector<uint8_t>& bytes) override;
    int general_register_count() const override;
    bool read_memory(uint64_t address, uint8_t* data, std::size_t n) override;
    bool write_memory(uint64_t address, const uint8_t* data, std::size_t n) override;
    bool set_breakpoint(uint64_t address, bool insert) override;
    bool set_watchpoint(Watch kind, uint64_t address, uint64_t length, bool insert) override;
    std::string monitor(const std::string& command) override;

    /// The firmware's argv for semihosting SYS_GET_CMDLINE (argv[0] = its path).
    void set_command_line(const std::vector<std::string>& argv) { semihosting_.set_command_line(argv); }
    /// Simulated time after which the core stops on its own (--max-time).
    void set_time_limit(const sc_core::sc_time& limit) { time_limit_ = limit; }

    uint64_t instructions() const { return icount_; }
    const CpuStop& stop() const { return stop_; }
    uint64_t pc() const;
    /// The core's own notion of now: simulation time plus its local offset.
    sc_core::sc_time now() const;

private:
    class SemihostingHost;
    friend struct UnicornCallbacks;
    friend struct DebugCallbacks;

    void run();
    void map_memory();
    void load_firmware();
    void install_hooks();
    void execute_slice();
    void idle_until_interrupt();
    void account();
    void update_block_limit();
    uint64_t budget_instructions() const;
    void halt(CpuStop::Kind kind, int code, std::string message);
    /// Stops with a fault: `what` plus the function:line of the PC and the registers.
    void fault(const std::string& what);

    // Exception entry (arm_cpu_exceptions.cpp).
    using Vector = aarch64::Vector;
    uint64_t pstate() const;
    unsigned current_el() const;
    unsigned interrupt_target(bool fiq) const;
    bool interrupt_deliverable(bool fiq) const;
    bool interrupt_unmasked() const;
    void take_interrupt();
    bool take_exception(unsigned target, Vector kind, uint64_t return_address, uint64_t syndrome,
                        std::optional<uint64_t> fault_address, const std::string& detail);
    bool change_exception_level(unsigned target, uint64_t new_pc);
    void raise_exception(unsigned target, Vector kind, uint64_t return_address, uint64_t syndrome,
                         std::optional<uint64_t> fault_address, const std::string& detail);
    void take_pending_exception();
    void take_undefined(uint64_t at);

    // FP/SIMD access traps, which Unicorn does not raise (arm_cpu_fp_traps.cpp).
    void install_fp_trap_hook();
    void remove_fp_trap_hook();
    void refresh_fp_traps(uint32_t written_key, uint64_t written_value);
    void on_fp_candidate(uint64_t address);
    void take_abort(bool fetch, uint32_t insn, bool have_insn, uint64_t at);
    bool classify_data_abort(const MemoryAccess& access, uint64_t& far, uint32_t& status, std::string& detail);

    // Memory as the core sees it (arm_cpu_memory.cpp).
    using PageVisitor = std::function<bool(uint64_t physical, uint64_t offset, uint64_t bytes)>;
    TranslationRegime regime(unsigned el) const;
    MmuResult translate(uint64_t va, MmuAccess access) const;
    bool read_physical(uint64_t pa, void* data, uint64_t n) const;
    bool write_physical(uint64_t pa, const void* data, uint64_t n);
    bool for_each_page(uint64_t va, uint64_t n, MmuAccess access, const PageVisitor& visit);
    bool read_virtual(uint64_t va, void* data, uint64_t n, MmuAccess access);
    bool write_virtual(uint64_t va, const void* data, uint64_t n);
    uint64_t general_register(unsigned n) const;

    // Unicorn callbacks (static trampolines live in arm_cpu.cpp).
    bool on_block(uint64_t address, uint32_t size);
    uint64_t mmio_read(const AddressWindow& w, uint64_t offset, unsigned size);
    void mmio_write(const AddressWindow& w, uint64_t offset, unsigned size, uint64_t value);
    bool bus_access(const AddressWindow& w, uint64_t offset, unsigned size, uint64_t& value, bool write);
    void on_semihosting(uint64_t address);
    void on_wfi(uint64_t address);
    void on_trace_insn(uint64_t address);
    bool on_unmapped(int type, uint64_t address, int size, int64_t value);
    void on_exception(uint32_t intno);
    bool on_sysreg(bool write, int reg, uint32_t op0, uint32_t op1, uint32_t crn, uint32_t crm, uint32_t op2);
    bool step_over_unknown_sysreg();

    // Debugging (arm_cpu_debug.cpp).
    bool poll_debugger();
    void serve_debugger();
    void execute_step();
    void on_breakpoint(uint64_t address);
    void on_watch(bool write, uint64_t address, int size);
    void clear_debug_hooks();
    bool in_ram(uint64_t address, std::size_t n) const;
    bool debug_bus(uint64_t address, uint8_t* data, std::size_t n, bool write);

    CpuParams params_;
    std::vector<AddressWindow> address_map_;
    struct MmioWindow {
        ArmCpu* cpu;
        AddressWindow window;
    };
    std::vector<MmioWindow> mmio_windows_;
    std::vector<AddressWindow> ram_windows_;
    ElfImage firmware_;
    std::unique_ptr<Symbolizer> symbols_;
    uc_struct* uc_ = nullptr;
    tlm_utils::tlm_quantumkeeper qk_;
    Semihosting semihosting_;
    A53ImpdefRegisters impdef_;
    std::unique_ptr<Semihosting::Host> semihosting_host_;
    Console semihosting_console_;

    uint64_t quantum_instructions_;  // instructions in one quantum at the configured CPI
    sc_core::sc_time time_limit_ = sc_core::sc_max_time();
    uint64_t icount_ = 0;         // instructions executed
    uint64_t accounted_ = 0;      // instructions already added to the quantum keeper
    uint64_t accounted_ps_ = 0;   // their time, rounded as account() rounds it
    uint64_t slice_limit_ = 0;    // stop the current slice when icount_ would pass this
    uint64_t slice_start_ = 0;
    // With the bundled Unicorn, translated blocks add their instructions to
    // icount_ themselves while it stays <= this, and call on_block otherwise:
    // slice_limit_, or 0 while every block boundary needs on_block's checks.
    uint64_t block_limit_ = 0;
    std::optional<uint64_t> resume_pc_;  // block the slice stopped in front of
    uint64_t block_address_ = 0;  // the block running now and icount_ at its start
    uint64_t block_icount_ = 0;
    InsnTracer* insn_tracer_ = nullptr;

    struct Watchpoint {
        Watch kind;
        uint64_t address;
        uint64_t length;
        size_t hook;
    };
    GdbServer* gdb_ = nullptr;
    std::optional<GdbServer::StopReason> debug_stop_;  // stop for GDB at the next chance
    bool gdb_step_ = false;  // GDB asked for one instruction: the next run is execute_step
    uint64_t skip_breakpoint_ = ~uint64_t{0};
    std::map<uint64_t, size_t> breakpoints_;  // address -> Unicorn hook
    std::vector<Watchpoint> watchpoints_;
    uint32_t poll_countdown_ = 0;
    const RegisterMap* register_map_ = nullptr;
    struct PendingException {
        unsigned target;
        Vector kind;
        uint64_t return_address;
        uint64_t syndrome;
        std::optional<uint64_t> fault_address;
        std::string detail;
    };
    std::optional<PendingException> pending_exception_;  // raised in a hook, taken between slices
    bool irq_level_ = false;
    bool fiq_level_ = false;
    bool vbar_written_[4] = {};  // a vector table is installed at that EL
    bool stepping_ = false;      // the single ERET of an EL change is running: hooks stay out
    unsigned fp_trap_el_[4] = {};  // per current EL: where FP/SIMD instructions trap, 0 = nowhere
    bool fp_trap_hook_ = false;    // the per-instruction check is installed
    std::size_t fp_trap_hook_handle_ = 0;
    bool fp_control_written_[3] = {};  // CPACR_EL1, CPTR_EL2, CPTR_EL3 set by the firmware
    bool in_wfi_ = false;
    class TraceRecorder* trace_ = nullptr;
    unsigned trace_track_ = 0;
    sc_core::sc_time running_since_;
    bool wfi_hit_ = false;
    sc_core::sc_event irq_event_;
    CpuStop stop_;
    tlm::tlm_generic_payload trans_;
};

}  // namespace stereovp
