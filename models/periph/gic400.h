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
/// Modelled: per-ID enable, pending, active, priority (5 implemented bits, as
/// the GIC-400 has 32 levels), SPI CPU targets, level or edge configuration
/// (ICFGR), SGIs through SGIR; CPU interface enable, PMR, BPR (group priority
/// for preemption), IAR/EOIR with a running-priority stack, RPR and HPPIR.
/// Not modelled: security extensions, interrupt groups (both enable bits act
/// alike), other CPUs. `irq_out` is high while an interrupt could be acknowledged.
class Gic400 : public sc_core::sc_module {
public:
    static constexpr unsigned num_interrupts = 192;
    static constexpr unsigned first_spi = 32;
    static constexpr unsigned spurious = 1023;

    tlm_utils::simple_target_socket<Gic400> distributor_socket;
    tlm_utils::simple_target_socket<Gic400> cpu_interface_socket;
    InterruptLine irq_out;  ///< nIRQ into the core (active high here)

    explicit Gic400(sc_core::sc_module_name name);

    /// Level of the interrupt input `id` (PPI or SPI), driven by a device's wire.
    void set_input(unsigned id, bool level);

private:
    using Words = std::array<uint32_t, num_interrupts / 32>;

    void distributor_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay);
    void cpu_interface_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay);
    void attach_distributor_hooks();
    void attach_cpu_interface_hooks();
    /// Keeps a set/clear register pair showing `state` after a write to either.
    void mirror_pair(uint32_t set_offset, uint32_t clear_offset, Words& state, bool set, uint32_t index, uint32_t bits);

    bool pending(unsigned id) const;
    bool edge_triggered(unsigned id) const;
    uint8_t priority(unsigned id) const;
    bool targets_cpu0(unsigned id) const;
    uint8_t group_priority(uint8_t priority) const;
    uint8_t running_priority() const;
    /// Highest-priority pending, enabled, inactive ID for this CPU, or `spurious`.
    unsigned highest_pending() const;
    /// The ID the CPU would acknowledge now, or `spurious`.
    unsigned signalled() const;
    uint32_t acknowledge();
    void end_of_interrupt(uint32_t id);
    void update();

    RegisterBank dist_;
    RegisterBank cpu_;
    Words enabled_{};
    Words latched_{};  // software-set and edge-latched pending
    Words active_{};
    Words input_{};
    struct Preempted {
        unsigned id;
        uint8_t priority;
    };
    std::vector<Preempted> running_;  // active interrupts, innermost last
};

}  // namespace stereovp
