// GIC-400 prioritisation and the CPU interface's acknowledge / end-of-interrupt
// state machine (IHI 0048B ch. 3 and 4.4), Secure view.
#include <algorithm>

#include "models/periph/gic400.h"
#include "stereovp/regs/gic400_cpu_interface.h"
#include "stereovp/regs/gic400_distributor.h"

namespace stereovp {

namespace gicd = regs::gic400_distributor;
namespace gicc = regs::gic400_cpu_interface;

namespace {
constexpr uint8_t idle_priority = 0xFF;
}  // namespace

bool Gic400::bit(const Words& w, unsigned id) { return (w[id / 32] >> (id % 32)) & 1u; }

void Gic400::assign(Words& w, unsigned id, bool v) {
    if (v) w[id / 32] |= 1u << (id % 32);
    else w[id / 32] &= ~(1u << (id % 32));
}

bool Gic400::edge_triggered(unsigned id) const {
    return (dist_.get(gicd::ICFGR::offset, id / 16) >> ((id % 16) * 2 + 1)) & 1u;
}

bool Gic400::pending(unsigned id) const {
    return bit(latched_, id) || (!edge_triggered(id) && bit(input_, id));
}

unsigned Gic400::group(unsigned id) const { return (dist_.get(gicd::IGROUPR::offset, id / 32) >> (id % 32)) & 1u; }

uint8_t Gic400::priority(unsigned id) const {
    return static_cast<uint8_t>(dist_.get(gicd::IPRIORITYR::offset, id / 4) >> ((id % 4) * 8));
}

bool Gic400::targets_cpu0(unsigned id) const {
    return id < first_spi || ((dist_.get(gicd::ITARGETSR::offset, id / 4) >> ((id % 4) * 8)) & 1u);
}

// Group priority: the bits above the binary point. Group 1 uses ABPR unless
// CBPR is set, and its binary point counts one lower (IHI 0048B 3.3.3).
uint8_t Gic400::group_priority(uint8_t p, unsigned grp) const {
    const bool common = cpu_.get(gicc::CTLR::offset) & gicc::CTLR::CBPR::mask;
    const uint32_t bpr = (grp == 1 && !common) ? cpu_.get(gicc::ABPR::offset) - 1 : cpu_.get(gicc::BPR::offset);
    return static_cast<uint8_t>(p & ((0xFFu << (bpr + 1)) & 0xFFu));
}

uint8_t Gic400::running_priority() const { return running_.empty() ? idle_priority : running_.back().priority; }

unsigned Gic400::highest_pending() const {
    const uint32_t forwarding = dist_.get(gicd::CTLR::offset);
    unsigned best = spurious;
    for (unsigned w = 0; w < enabled_.size(); ++w) {
        // Candidates by word first: most IDs are idle, and this runs on every register write.
        uint32_t candidates = enabled_[w] & ~active_[w] & (latched_[w] | input_[w]);
        for (; candidates; candidates &= candidates - 1) {
            const unsigned id = w * 32 + static_cast<unsigned>(__builtin_ctz(candidates));
            if (!pending(id) || !targets_cpu0(id) || !((forwarding >> group(id)) & 1u)) continue;
            if (best == spurious || priority(id) < priority(best)) best = id;
        }
    }
    return best;
}

// Signalled if its group is enabled at the CPU interface, it beats the
// priority mask and it preempts the running interrupt (IHI 0048B 3.3).
unsigned Gic400::signalled() const {
    const unsigned id = highest_pending();
    if (id == spurious) return spurious;
    const uint8_t p = priority(id);
    const bool enabled = (cpu_.get(gicc::CTLR::offset) >> group(id)) & 1u;
    const uint8_t running = running_.empty() ? idle_priority
                                             : group_priority(running_.back().priority, group(running_.back().id));
    if (!enabled || p >= cpu_.get(gicc::PMR::offset) || group_priority(p, group(id)) >= running) return spurious;
    return id;
}

// IAR (alias = false) acknowledges Group 0, and Group 1 if AckCtl is set;
// otherwise a Group 1 interrupt reads as 1022. AIAR acknowledges Group 1 only.
uint32_t Gic400::acknowledge(bool alias) {
    const unsigned id = signalled();
    if (id == spurious) return spurious;
    const bool ack_ctl = cpu_.get(gicc::CTLR::offset) & gicc::CTLR::ACKCTL::mask;
    if (alias && group(id) == 0) return spurious;
    if (!alias && group(id) == 1 && !ack_ctl) return group1_only;
    // A level input still asserted leaves it active and pending (IHI 0048B 3.2.4).
    assign(latched_, id, false);
    assign(active_, id, true);
    running_.push_back({id, priority(id)});
    update();
    return id;  // CPUID field 0: SGIs come from CPU 0
}

uint32_t Gic400::highest_pending_view(bool alias) const {
    const unsigned id = highest_pending();
    if (id == spurious) return spurious;
    if (alias) return group(id) == 1 ? id : spurious;
    const bool ack_ctl = cpu_.get(gicc::CTLR::offset) & gicc::CTLR::ACKCTL::mask;
    return group(id) == 1 && !ack_ctl ? group1_only : id;
}

// Priority drop, and deactivation too unless the EOI mode splits them (then DIR deactivates).
void Gic400::end_of_interrupt(uint32_t id, bool alias) {
    if (id >= num_interrupts) return;
    auto it = std::find_if(running_.rbegin(), running_.rend(), [id](const Preempted& p) { return p.id == id; });
    if (it == running_.rend()) return;  // not acknowledged: unpredictable in GICv2, ignored
    if (alias && group(id) == 0) return;
    running_.erase(std::next(it).base());
    const uint32_t mode = alias ? gicc::CTLR::EOIMODENS::mask : gicc::CTLR::EOIMODES::mask;
    if (!(cpu_.get(gicc::CTLR::offset) & mode)) assign(active_, id, false);
    update();
}

void Gic400::deactivate(uint32_t id) {
    if (id >= num_interrupts) return;
    assign(active_, id, false);
    update();
}

uint32_t Gic400::active_priorities(unsigned grp) const {
    uint32_t levels = 0;
    for (const Preempted& p : running_)
        if (group(p.id) == grp) levels |= 1u << (group_priority(p.priority, grp) >> 3);
    return levels;
}

void Gic400::update() {
    for (uint32_t i = 0; i < active_.size(); ++i) {
        dist_.set(gicd::ISACTIVER::offset, active_[i], i);
        dist_.set(gicd::ICACTIVER::offset, active_[i], i);
    }
    const unsigned id = signalled();
    const bool fiq_enabled = cpu_.get(gicc::CTLR::offset) & gicc::CTLR::FIQEN::mask;
    const bool fiq = id != spurious && group(id) == 0 && fiq_enabled;
    irq_out.set(id != spurious && !fiq);
    fiq_out.set(fiq);
}

}  // namespace stereovp
