#pragma once
#include <cstdint>
#include <map>

#include "models/cpu/generic_timer.h"

namespace stereovp {

/// @brief The Cortex-A53's IMPLEMENTATION DEFINED control registers (A53 TRM,
/// DDI 0500, ch. 4: CPUACTLR_EL1, CPUECTLR_EL1, CPUMERRSR_EL1, L2CTLR_EL1,
/// L2ECTLR_EL1, L2MERRSR_EL1) with their reset values. Unicorn's A53 lacks
/// them, so MRS/MSR of one would be UNDEFINED; firmware (the ZynqMP
/// standalone BSP sets SMPEN and prefetch controls) expects them to exist.
/// Values are stored; the prefetch, coherency and ECC controls have no effect here.
class A53ImpdefRegisters {
public:
    static constexpr uint32_t CPUACTLR_EL1 = sysreg(3, 1, 15, 2, 0);
    static constexpr uint32_t CPUECTLR_EL1 = sysreg(3, 1, 15, 2, 1);
    static constexpr uint32_t CPUMERRSR_EL1 = sysreg(3, 1, 15, 2, 2);
    static constexpr uint32_t L2MERRSR_EL1 = sysreg(3, 1, 15, 2, 3);
    static constexpr uint32_t L2CTLR_EL1 = sysreg(3, 1, 11, 0, 2);
    static constexpr uint32_t L2ECTLR_EL1 = sysreg(3, 1, 11, 0, 3);

    /// MRS; false if `reg` is not one of these.
    bool read(uint32_t reg, uint64_t& value) const;
    /// MSR; false if `reg` is not one of these. L2CTLR_EL1's configuration fields are read-only.
    bool write(uint32_t reg, uint64_t value);

private:
    std::map<uint32_t, uint64_t> values_{{CPUACTLR_EL1, 0x090CA000}, {CPUECTLR_EL1, 0}, {CPUMERRSR_EL1, 0},
                                         {L2MERRSR_EL1, 0}, {L2CTLR_EL1, 0}, {L2ECTLR_EL1, 0}};
};

}  // namespace stereovp
