#include "models/periph/gic400.h"

#include <algorithm>

#include "models/common/register_access.h"
#include "stereovp/regs/gic400_cpu_interface.h"
#include "stereovp/regs/gic400_distributor.h"

namespace stereovp {

namespace gicd = regs::gic400_distributor;
namespace gicc = regs::gic400_cpu_interface;

namespace {
constexpr uint32_t implemented_priority_bits = 0xF8;  // GIC-400: 32 priority levels
constexpr uint32_t sgi_mask = 0xFFFF;                 // SGIs are always enabled on the GIC-400
constexpr uint32_t min_binary_point = 2;              // follows from 5 priority bits
bool bit(const std::array<uint32_t, 6>& w, unsigned id) { return (w[id / 32] >> (id % 32)) & 1u; }
void assign(std::array<uint32_t, 6>& w, unsigned id, bool v) {
    if (v) w[id / 32] |= 1u << (id % 32);
    else w[id / 32] &= ~(1u << (id % 32));
}
}  // namespace

Gic400::Gic400(sc_core::sc_module_name name)
    : sc_module(name),
      distributor_socket("distributor_socket"),
      cpu_interface_socket("cpu_interface_socket"),
      dist_(std::string(this->name()) + ".distributor", gicd::registers),
      cpu_(std::string(this->name()) + ".cpu_interface", gicc::registers) {
    static_assert(gicd::num_interrupts == num_interrupts, "catalog and model disagree on the ID count");
    distributor_socket.register_b_transport(this, &Gic400::distributor_transport);
    cpu_interface_socket.register_b_transport(this, &Gic400::cpu_interface_transport);
    enabled_[0] = sgi_mask;
    dist_.set(gicd::ISENABLER::offset, sgi_mask, 0);
    dist_.set(gicd::ICENABLER::offset, sgi_mask, 0);
    attach_distributor_hooks();
    attach_cpu_interface_hooks();
}

void Gic400::mirror_pair(uint32_t set_offset, uint32_t clear_offset, Words& state, bool set, uint32_t index,
                         uint32_t bits) {
    if (set) state[index] |= bits;
    else state[index] &= ~bits;
    dist_.set(set_offset, state[index], index);
    dist_.set(clear_offset, state[index], index);
}

void Gic400::attach_distributor_hooks() {
    dist_.on_write(gicd::CTLR::offset, [this](uint32_t, uint32_t, uint32_t) { update(); });
    dist_.on_write(gicd::ISENABLER::offset, [this](uint32_t i, uint32_t, uint32_t w) {
        mirror_pair(gicd::ISENABLER::offset, gicd::ICENABLER::offset, enabled_, true, i, w);
        update();
    });
    dist_.on_write(gicd::ICENABLER::offset, [this](uint32_t i, uint32_t, uint32_t w) {
        mirror_pair(gicd::ISENABLER::offset, gicd::ICENABLER::offset, enabled_, false, i, i == 0 ? w & ~sgi_mask : w);
        update();
    });
    dist_.on_write(gicd::ISPENDR::offset, [this](uint32_t i, uint32_t, uint32_t w) {
        mirror_pair(gicd::ISPENDR::offset, gicd::ICPENDR::offset, latched_, true, i, w);
        update();
    });
    dist_.on_write(gicd::ICPENDR::offset, [this](uint32_t i, uint32_t, uint32_t w) {
        mirror_pair(gicd::ISPENDR::offset, gicd::ICPENDR::offset, latched_, false, i, w);
        update();
    });
    dist_.on_write(gicd::ISACTIVER::offset, [this](uint32_t i, uint32_t, uint32_t w) {
        mirror_pair(gicd::ISACTIVER::offset, gicd::ICACTIVER::offset, active_, true, i, w);
        update();
    });
    dist_.on_write(gicd::ICACTIVER::offset, [this](uint32_t i, uint32_t, uint32_t w) {
        mirror_pair(gicd::ISACTIVER::offset, gicd::ICACTIVER::offset, active_, false, i, w);
        update();
    });
    // Pending as read includes asserted level-sensitive inputs.
    for (uint32_t offset : {gicd::ISPENDR::offset, gicd::ICPENDR::offset}) {
        dist_.on_read(offset, [this, offset](uint32_t i) {
            uint32_t v = 0;
            for (unsigned b = 0; b < 32; ++b) v |= uint32_t{pending(i * 32 + b)} << b;
            dist_.set(offset, v, i);
        });
    }
    dist_.on_write(gicd::IPRIORITYR::offset, [this](uint32_t i, uint32_t, uint32_t) {
        dist_.set(gicd::IPRIORITYR::offset, dist_.get(gicd::IPRIORITYR::offset, i) & (implemented_priority_bits * 0x01010101u), i);
        update();
    });
    dist_.on_write(gicd::ITARGETSR::offset, [this](uint32_t, uint32_t, uint32_t) { update(); });
    // SGI and PPI targets are read-only and name the reading CPU (CPU 0).
    dist_.on_read(gicd::ITARGETSR::offset, [this](uint32_t i) {
        if (i < first_spi / 4) dist_.set(gicd::ITARGETSR::offset, 0x01010101u, i);
    });
    dist_.on_write(gicd::ICFGR::offset, [this](uint32_t, uint32_t, uint32_t) { update(); });
    dist_.on_write(gicd::SGIR::offset, [this](uint32_t, uint32_t, uint32_t w) {
        const uint32_t filter = (w & gicd::SGIR::TARGETLISTFILTER::mask) >> gicd::SGIR::TARGETLISTFILTER::shift;
        const uint32_t targets = (w & gicd::SGIR::CPUTARGETLIST::mask) >> gicd::SGIR::CPUTARGETLIST::shift;
        // Filter 0: the listed CPUs; 1: all others (none here); 2: the requesting CPU.
        if ((filter == 0 && (targets & 1u)) || filter == 2) assign(latched_, w & gicd::SGIR::SGIINTID::mask, true);
        update();
    });
}

void Gic400::attach_cpu_interface_hooks() {
    cpu_.on_write(gicc::CTLR::offset, [this](uint32_t, uint32_t, uint32_t) { update(); });
    cpu_.on_write(gicc::PMR::offset, [this](uint32_t, uint32_t, uint32_t) {
        cpu_.set(gicc::PMR::offset, cpu_.get(gicc::PMR::offset) & implemented_priority_bits);
        update();
    });
    cpu_.on_write(gicc::BPR::offset, [this](uint32_t, uint32_t, uint32_t) {
        cpu_.set(gicc::BPR::offset, std::max(cpu_.get(gicc::BPR::offset), min_binary_point));
    });
    cpu_.on_read(gicc::IAR::offset, [this](uint32_t) { cpu_.set(gicc::IAR::offset, acknowledge()); });
    cpu_.on_write(gicc::EOIR::offset, [this](uint32_t, uint32_t, uint32_t w) {
        end_of_interrupt(w & gicc::EOIR::INTID::mask);
    });
    cpu_.on_read(gicc::RPR::offset, [this](uint32_t) { cpu_.set(gicc::RPR::offset, running_priority()); });
    cpu_.on_read(gicc::HPPIR::offset, [this](uint32_t) { cpu_.set(gicc::HPPIR::offset, highest_pending()); });
}

void Gic400::distributor_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time&) {
    serve_register_access(dist_, trans);
}

void Gic400::cpu_interface_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time&) {
    serve_register_access(cpu_, trans);
}

void Gic400::set_input(unsigned id, bool level) {
    if (id < 16 || id >= num_interrupts || bit(input_, id) == level) return;
    if (level && edge_triggered(id)) assign(latched_, id, true);
    assign(input_, id, level);
    update();
}

bool Gic400::edge_triggered(unsigned id) const {
    return (dist_.get(gicd::ICFGR::offset, id / 16) >> ((id % 16) * 2 + 1)) & 1u;
}

bool Gic400::pending(unsigned id) const {
    return bit(latched_, id) || (!edge_triggered(id) && bit(input_, id));
}

uint8_t Gic400::priority(unsigned id) const {
    return static_cast<uint8_t>(dist_.get(gicd::IPRIORITYR::offset, id / 4) >> ((id % 4) * 8));
}

bool Gic400::targets_cpu0(unsigned id) const {
    return id < first_spi || ((dist_.get(gicd::ITARGETSR::offset, id / 4) >> ((id % 4) * 8)) & 1u);
}

uint8_t Gic400::group_priority(uint8_t p) const {
    const uint32_t bpr = cpu_.get(gicc::BPR::offset);
    return static_cast<uint8_t>(p & ((0xFFu << (bpr + 1)) & 0xFFu));
}

uint8_t Gic400::running_priority() const { return running_.empty() ? 0xFF : running_.back().priority; }

unsigned Gic400::highest_pending() const {
    unsigned best = spurious;
    for (unsigned w = 0; w < enabled_.size(); ++w) {
        // Candidates by word first: most IDs are idle, and this runs on every register write.
        uint32_t candidates = enabled_[w] & ~active_[w] & (latched_[w] | input_[w]);
        for (; candidates; candidates &= candidates - 1) {
            const unsigned id = w * 32 + static_cast<unsigned>(__builtin_ctz(candidates));
            if (!pending(id) || !targets_cpu0(id)) continue;
            if (best == spurious || priority(id) < priority(best)) best = id;
        }
    }
    return best;
}

// An interrupt is signalled if it beats the priority mask and preempts the running one.
unsigned Gic400::signalled() const {
    const bool enabled = (dist_.get(gicd::CTLR::offset) & 3u) && (cpu_.get(gicc::CTLR::offset) & 3u);
    const unsigned id = highest_pending();
    if (!enabled || id == spurious || priority(id) >= cpu_.get(gicc::PMR::offset) ||
        group_priority(priority(id)) >= group_priority(running_priority()))
        return spurious;
    return id;
}

uint32_t Gic400::acknowledge() {
    const unsigned id = signalled();
    if (id == spurious) return spurious;
    assign(latched_, id, false);
    assign(active_, id, true);
    running_.push_back({id, priority(id)});
    update();
    return id;  // CPUID field 0: SGIs come from CPU 0
}

void Gic400::end_of_interrupt(uint32_t id) {
    if (id >= num_interrupts || !bit(active_, id)) return;  // unpredictable in GICv2: ignored
    assign(active_, id, false);
    auto it = std::find_if(running_.rbegin(), running_.rend(), [id](const Preempted& p) { return p.id == id; });
    if (it != running_.rend()) running_.erase(std::next(it).base());
    update();
}

void Gic400::update() {
    for (uint32_t i = 0; i < active_.size(); ++i) {
        dist_.set(gicd::ISACTIVER::offset, active_[i], i);
        dist_.set(gicd::ICACTIVER::offset, active_[i], i);
    }
    irq_out.set(signalled() != spurious);
}

}  // namespace stereovp
