#include "models/cpu/a53_impdef_registers.h"

namespace stereovp {

namespace {
// L2CTLR_EL1: only ECC enable (bit 21) and the data/tag RAM latency controls of an
// L2 with those options are writable; this one (1 core, no L2 options) keeps them 0.
constexpr uint64_t kL2ctlrWritable = 0;
}  // namespace

bool A53ImpdefRegisters::read(uint32_t reg, uint64_t& value) const {
    const auto it = values_.find(reg);
    if (it == values_.end()) return false;
    value = it->second;
    return true;
}

bool A53ImpdefRegisters::write(uint32_t reg, uint64_t value) {
    const auto it = values_.find(reg);
    if (it == values_.end()) return false;
    it->second = reg == L2CTLR_EL1 ? (it->second & ~kL2ctlrWritable) | (value & kL2ctlrWritable) : value;
    return true;
}

}  // namespace stereovp
