#pragma once
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/tlm_quantumkeeper.h>

#include "models/common/console.h"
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
};

/// @brief One window of the physical address map the core can reach.
struct AddressWindow {
    std::string name;
    uint64_t base;
    uint64_t size;
};

/// @brief Why the core stopped, with what firmware developers need to find the bug.
struct CpuStop {
    enum class Kind { none, exit, fault, bad_image, killed };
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
/// pending; IRQ entry (ELR/SPSR/PSTATE, VBAR_EL1 + 0x280) is done here because
/// Unicorn has no interrupt controller input.
class ArmCpu : public sc_core::sc_module, public GdbTarget {
public:
    tlm_utils::simple_initiator_socket<ArmCpu> initiator_socket;
    GenericTimer timer;

    ArmCpu(sc_core::sc_module_name name, const CpuParams& params, std::vector<AddressWindow> address_map,
           ElfImage firmware);
    ~ArmCpu() override;

    /// Level of the IRQ input (the GIC's nIRQ output, active high here).
    void set_irq(bool level);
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
    bool waiting_for_interrupt() const { return in_wfi_; }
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
    void take_irq();
    void account();
    void update_block_limit();
    uint64_t budget_instructions() const;
    void enter_exception(uint64_t vector_offset, uint64_t return_address, uint64_t esr);
    void halt(CpuStop::Kind kind, int code, std::string message);
    /// Stops with a fault: `what` plus the function:line of the PC and the registers.
    void fault(const std::string& what);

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
    std::unique_ptr<Semihosting::Host> semihosting_host_;
    Console semihosting_console_;

    uint64_t quantum_instructions_;  // instructions in one quantum at the configured CPI
    sc_core::sc_time time_limit_ = sc_core::sc_max_time();
    uint64_t icount_ = 0;         // instructions executed
    uint64_t accounted_ = 0;      // instructions already added to the quantum keeper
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
    bool stepping_ = false;
    uint64_t skip_breakpoint_ = ~uint64_t{0};
    std::map<uint64_t, size_t> breakpoints_;  // address -> Unicorn hook
    std::vector<Watchpoint> watchpoints_;
    uint32_t poll_countdown_ = 0;
    const RegisterMap* register_map_ = nullptr;
    bool irq_level_ = false;
    bool in_wfi_ = false;
    bool wfi_hit_ = false;
    sc_core::sc_event irq_event_;
    CpuStop stop_;
    tlm::tlm_generic_payload trans_;
};

}  // namespace stereovp
