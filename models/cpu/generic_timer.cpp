#include "models/cpu/generic_timer.h"

namespace stereovp {

using sc_core::sc_time;
// Ticks x 10^12 overflows 64 bits after a few seconds of simulated time.
__extension__ typedef unsigned __int128 uint128;

GenericTimer::GenericTimer(sc_core::sc_module_name name, uint64_t frequency_hz)
    : sc_module(name),
      frequency_(frequency_hz),
      period_ps_(frequency_hz && 1'000'000'000'000ull % frequency_hz == 0 ? 1'000'000'000'000ull / frequency_hz : 0) {
    phys_.line = &physical_irq;
    virt_.line = &virtual_irq;
    SC_HAS_PROCESS(GenericTimer);
    SC_METHOD(update_physical);
    sensitive << phys_.change;
    dont_initialize();
    SC_METHOD(update_virtual);
    sensitive << virt_.change;
    dont_initialize();
}

uint64_t GenericTimer::count(const sc_time& now) const {
    // Integer arithmetic in picoseconds keeps the count exact and deterministic.
    const uint64_t ps = now.value();
    // The same floor without a 128-bit division when a tick is a whole number
    // of picoseconds (100 MHz: 10,000 ps); firmware polling the counter reads it
    // in every iteration.
    if (period_ps_) return ps / period_ps_;
    const uint128 ticks = static_cast<uint128>(ps) * frequency_ / 1'000'000'000'000ull;
    return static_cast<uint64_t>(ticks);
}

GenericTimer::Channel* GenericTimer::channel(uint32_t reg) {
    return const_cast<Channel*>(static_cast<const GenericTimer*>(this)->channel(reg));
}

const GenericTimer::Channel* GenericTimer::channel(uint32_t reg) const {
    switch (reg) {
    case CNTP_TVAL_EL0: case CNTP_CTL_EL0: case CNTP_CVAL_EL0: return &phys_;
    case CNTV_TVAL_EL0: case CNTV_CTL_EL0: case CNTV_CVAL_EL0: return &virt_;
    default: return nullptr;
    }
}

bool GenericTimer::condition(const Channel& c, const sc_time& now) const { return count(now) >= c.cval; }

bool GenericTimer::read(uint32_t reg, const sc_time& now, uint64_t& value) const {
    switch (reg) {
    case CNTFRQ_EL0: value = frequency_; return true;
    case CNTPCT_EL0:
    case CNTVCT_EL0: value = count(now); return true;
    default: break;
    }
    const Channel* c = channel(reg);
    if (!c) return false;
    switch (reg & 7) {
    case 0: value = static_cast<uint32_t>(c->cval - count(now)); break;  // TVAL: signed 32-bit view
    case 1: value = (c->ctl & (CTL_ENABLE | CTL_IMASK)) | ((c->ctl & CTL_ENABLE) && condition(*c, now) ? CTL_ISTATUS : 0); break;
    default: value = c->cval; break;
    }
    return true;
}

bool GenericTimer::write(uint32_t reg, const sc_time& now, uint64_t value) {
    if (reg == CNTFRQ_EL0) return true;  // writable only at the highest EL on hardware; the config owns it
    Channel* c = channel(reg);
    if (!c) return false;
    switch (reg & 7) {
    case 0: c->cval = count(now) + static_cast<uint64_t>(static_cast<int64_t>(static_cast<int32_t>(value))); break;
    case 1: c->ctl = value & (CTL_ENABLE | CTL_IMASK); break;
    default: c->cval = value; break;
    }
    reschedule(*c, now);
    return true;
}

void GenericTimer::reschedule(Channel& c, const sc_time& now) {
    c.change.cancel();
    const sc_time base = sc_core::sc_time_stamp();
    const sc_time local = now > base ? now - base : sc_core::SC_ZERO_TIME;
    if (!(c.ctl & CTL_ENABLE) || (c.ctl & CTL_IMASK) || condition(c, now)) {
        // The level changes at the CPU's local time of the write.
        c.change.notify(local);
        return;
    }
    // First picosecond at which count() reaches cval (ceil of cval / f in ps).
    const uint128 ps = (static_cast<uint128>(c.cval) * 1'000'000'000'000ull + frequency_ - 1) / frequency_;
    const sc_time when = sc_time::from_value(static_cast<uint64_t>(ps));
    c.change.notify(when > base ? when - base : sc_core::SC_ZERO_TIME);
}

void GenericTimer::update(Channel& c) {
    const sc_time now = sc_core::sc_time_stamp();
    c.line->set((c.ctl & CTL_ENABLE) && !(c.ctl & CTL_IMASK) && condition(c, now));
}

}  // namespace stereovp
