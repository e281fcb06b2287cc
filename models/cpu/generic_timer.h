#pragma once
#include <cstdint>

#include <systemc>

#include "models/common/interrupt_line.h"

namespace stereovp {

/// @brief System register encoding op0:op1:CRn:CRm:op2 as MRS/MSR name it.
constexpr uint32_t sysreg(uint32_t op0, uint32_t op1, uint32_t crn, uint32_t crm, uint32_t op2) {
    return (op0 << 14) | (op1 << 11) | (crn << 7) | (crm << 3) | op2;
}

/// @brief ARM generic timer of one core (CNTFRQ/CNTPCT/CNTVCT, physical and
/// virtual EL0 timers) counting simulated time.
///
/// The CPU forwards MRS/MSR of these registers with its own notion of "now"
/// (simulation time plus its temporally decoupled offset). The compare
/// condition drives a PPI line at the simulated time it becomes true.
class GenericTimer : public sc_core::sc_module {
public:
    static constexpr uint32_t CNTFRQ_EL0 = sysreg(3, 3, 14, 0, 0);
    static constexpr uint32_t CNTPCT_EL0 = sysreg(3, 3, 14, 0, 1);
    static constexpr uint32_t CNTVCT_EL0 = sysreg(3, 3, 14, 0, 2);
    static constexpr uint32_t CNTP_TVAL_EL0 = sysreg(3, 3, 14, 2, 0);
    static constexpr uint32_t CNTP_CTL_EL0 = sysreg(3, 3, 14, 2, 1);
    static constexpr uint32_t CNTP_CVAL_EL0 = sysreg(3, 3, 14, 2, 2);
    static constexpr uint32_t CNTV_TVAL_EL0 = sysreg(3, 3, 14, 3, 0);
    static constexpr uint32_t CNTV_CTL_EL0 = sysreg(3, 3, 14, 3, 1);
    static constexpr uint32_t CNTV_CVAL_EL0 = sysreg(3, 3, 14, 3, 2);

    static constexpr uint64_t CTL_ENABLE = 1u << 0;
    static constexpr uint64_t CTL_IMASK = 1u << 1;
    static constexpr uint64_t CTL_ISTATUS = 1u << 2;

    GenericTimer(sc_core::sc_module_name name, uint64_t frequency_hz);

    InterruptLine physical_irq;  ///< non-secure physical timer, PPI 30 on a GIC-400
    InterruptLine virtual_irq;   ///< virtual timer, PPI 27

    uint64_t frequency() const { return frequency_; }
    uint64_t count(const sc_core::sc_time& now) const;

    /// MRS of `reg` at time `now`; false if `reg` is not a timer register.
    bool read(uint32_t reg, const sc_core::sc_time& now, uint64_t& value) const;
    /// MSR of `reg` at time `now`; false if `reg` is not a timer register.
    bool write(uint32_t reg, const sc_core::sc_time& now, uint64_t value);

private:
    struct Channel {
        uint64_t ctl = 0;
        uint64_t cval = 0;
        InterruptLine* line = nullptr;
        sc_core::sc_event change;
    };
    Channel* channel(uint32_t reg);
    const Channel* channel(uint32_t reg) const;
    bool condition(const Channel& c, const sc_core::sc_time& now) const;
    void reschedule(Channel& c, const sc_core::sc_time& now);
    void update(Channel& c);
    void update_physical() { update(phys_); }
    void update_virtual() { update(virt_); }

    uint64_t frequency_;
    uint64_t period_ps_;  // 10^12 / frequency_ when that is whole, else 0
    Channel phys_;
    Channel virt_;
};

}  // namespace stereovp
