#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>

#include "models/common/interrupt_line.h"
#include "models/common/register_bank.h"

namespace stereovp {

/// @brief Arm GIC-400 (GICv2) for one CPU: distributor and CPU interface.
///
/// Modelled as the Secure view (every access is Secure; the firmware runs at
/// EL3 or Secure EL1): interrupt groups (IGROUPR, per-group enables in both
/// CTLRs, AckCtl, FIQEn, CBPR with ABPR, AIAR/AEOIR/AHPPIR), per-ID enable,
/// pending, active, priority (bits [7:3], 32 levels), SPI CPU targets, level
/// or edge SPIs (ICFGR), SGIs through SGIR and SPENDSGIR/CPENDSGIR, PMR, BPR,
/// IAR/EOIR with a running-priority stack, EOImodeS with DIR, RPR, HPPIR,
/// APR0/NSAPR0 (read-only here), PPISR/SPISR. Implemented IDs: SGIs 0..15,
/// PPIs 25..31 and SPIs 32..191; the registers of the others, and reserved
/// offsets, are RAZ/WI (IHI 0048B 4.1.2). Not modelled: other CPUs, the
/// Non-secure view, the legacy bypass inputs, saving/restoring APRs.
/// `irq_out` / `fiq_out` are high while an interrupt could be acknowledged
/// (Group 0 goes to `fiq_out` when GICC_CTLR.FIQEn is set).
class Gic400 : public sc_core::sc_module {
public:
    static constexpr unsigned num_interrupts = 192;
    static constexpr unsigned first_ppi = 16;
    static constexpr unsigned first_implemented_ppi = 25;
    static constexpr unsigned first_spi = 32;
    static constexpr unsigned group1_only = 1022;  ///< IAR/HPPIR: a Group 1 interrupt that AckCtl = 0 hides
    static constexpr unsigned spurious = 1023;

    tlm_utils::simple_target_socket<Gic400> distributor_socket;
    tlm_utils::simple_target_socket<Gic400> cpu_interface_socket;
    InterruptLine irq_out;  ///< nIRQ into the core (active high here)
    InterruptLine fiq_out;  ///< nFIQ into the core (active high here)

    explicit Gic400(sc_core::sc_module_name name);

    /// Level of the interrupt input `id` (PPI or SPI), driven by a device's wire.
    /// Inputs of unimplemented IDs are not connected.
    void set_input(unsigned id, bool level);

    /// True for the IDs this GIC-400 implements (SGIs, PPIs 25..31, SPIs up to 191).
    static bool implemented(unsigned id);

private:
    using Words = std::array<uint32_t, num_interrupts / 32>;
    struct Preempted {
        unsigned id;
        uint8_t priority;
    };

    static bool bit(const Words& w, unsigned id);
    static void assign(Words& w, unsigned id, bool v);

    void distributor_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay);
    void cpu_interface_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay);
    unsigned distributor_debug(tlm::tlm_generic_payload& trans);
    unsigned cpu_interface_debug(tlm::tlm_generic_payload& trans);
    void attach_distributor_hooks();
    void attach_state_hooks();
    void attach_sgi_hooks();
    void attach_cpu_interface_hooks();
    void reset_fixed_fields();
    /// Keeps a set/clear register pair showing `state` after a write to either.
    void mirror_pair(uint32_t set_offset, uint32_t clear_offset, Words& state, bool set, uint32_t index, uint32_t bits);
    void mirror_sgi_pending();

    // Prioritisation and the CPU interface's state machine (gic400_cpu_interface.cpp).
    bool pending(unsigned id) const;
    bool edge_triggered(unsigned id) const;
    unsigned group(unsigned id) const;
    uint8_t priority(unsigned id) const;
    bool targets_cpu0(unsigned id) const;
    uint8_t group_priority(uint8_t priority, unsigned group) const;
    uint8_t running_priority() const;
    /// Highest-priority pending interrupt the distributor forwards to this CPU, or `spurious`.
    unsigned highest_pending() const;
    /// The ID the CPU interface signals now (beats PMR and the running priority), or `spurious`.
    unsigned signalled() const;
    uint32_t acknowledge(bool alias);
    uint32_t highest_pending_view(bool alias) const;
    void end_of_interrupt(uint32_t id, bool alias);
    void deactivate(uint32_t id);
    uint32_t active_priorities(unsigned group) const;
    void update();

    RegisterBank dist_;
    RegisterBank cpu_;
    Words enabled_{};
    Words latched_{};  // software-set and edge-latched pending
    Words active_{};
    Words input_{};
    std::vector<Preempted> running_;  // priority-dropped-not-yet interrupts, innermost last
};

}  // namespace stereovp
