// GIC-400 registers: construction and the register hooks. What the hooks keep
// in sync is the state in gic400.h; prioritisation is in gic400_cpu_interface.cpp.
#include "models/periph/gic400.h"

#include "models/common/register_access.h"
#include "stereovp/regs/gic400_cpu_interface.h"
#include "stereovp/regs/gic400_distributor.h"

namespace stereovp {

namespace gicd = regs::gic400_distributor;
namespace gicc = regs::gic400_cpu_interface;

namespace {
constexpr uint32_t sgi_mask = 0xFFFF;                      // SGIs are always enabled on the GIC-400
constexpr uint32_t implemented_priority_bits = 0xF8F8F8F8;  // 32 priority levels per byte
constexpr uint32_t cpu0_targets = 0x01010101;               // one CPU interface: target bit 0 only
constexpr uint32_t sgi_config = 0xAAAAAAAA;                 // ICFGR0: SGIs are edge-triggered, read-only
constexpr uint32_t ppi_config = 0x55540000;                 // ICFGR1: PPIs 25..31 level, read-only
constexpr uint32_t model_bits = 0x55555555;                 // ICFGR bit 0 of each pair: read-only 1
constexpr uint32_t min_binary_point = 2;                    // follows from 5 priority bits
constexpr uint32_t min_alias_binary_point = 3;              // Group 1's, one more (IHI 0048B 4.4.3)

// Implemented IDs of word `w` of the one-bit-per-ID arrays.
constexpr uint32_t implemented_bits(uint32_t w) { return w == 0 ? 0xFE00FFFFu : 0xFFFFFFFFu; }

// One byte per ID: the bytes of word `w` that belong to implemented IDs.
uint32_t implemented_bytes(uint32_t w) {
    uint32_t mask = 0;
    for (unsigned b = 0; b < 4; ++b)
        if (Gic400::implemented(w * 4 + b)) mask |= 0xFFu << (8 * b);
    return mask;
}
}  // namespace

bool Gic400::implemented(unsigned id) {
    return id < first_ppi || (id >= first_implemented_ppi && id < num_interrupts);
}

Gic400::Gic400(sc_core::sc_module_name name)
    : sc_module(name),
      distributor_socket("distributor_socket"),
      cpu_interface_socket("cpu_interface_socket"),
      dist_(std::string(this->name()) + ".distributor", gicd::registers, gicd::reserved),
      cpu_(std::string(this->name()) + ".cpu_interface", gicc::registers, gicc::reserved) {
    static_assert(gicd::num_interrupts == num_interrupts, "catalog and model disagree on the ID count");
    distributor_socket.register_b_transport(this, &Gic400::distributor_transport);
    cpu_interface_socket.register_b_transport(this, &Gic400::cpu_interface_transport);
    distributor_socket.register_transport_dbg(this, &Gic400::distributor_debug);
    cpu_interface_socket.register_transport_dbg(this, &Gic400::cpu_interface_debug);
    reset_fixed_fields();
    attach_distributor_hooks();
    attach_state_hooks();
    attach_sgi_hooks();
    attach_cpu_interface_hooks();
}

// Reset values that differ per array element, which one catalog reset per array cannot say.
void Gic400::reset_fixed_fields() {
    enabled_[0] = sgi_mask;
    dist_.set(gicd::ISENABLER::offset, sgi_mask, 0);
    dist_.set(gicd::ICENABLER::offset, sgi_mask, 0);
    dist_.set(gicd::ICFGR::offset, sgi_config, 0);
    dist_.set(gicd::ICFGR::offset, ppi_config, 1);
    for (uint32_t i = 0; i < first_spi / 4; ++i) dist_.set(gicd::ITARGETSR::offset, cpu0_targets & implemented_bytes(i), i);
}

void Gic400::mirror_pair(uint32_t set_offset, uint32_t clear_offset, Words& state, bool set, uint32_t index,
                         uint32_t bits) {
    bits &= implemented_bits(index);
    if (set) state[index] |= bits;
    else state[index] &= ~bits;
    dist_.set(set_offset, state[index], index);
    dist_.set(clear_offset, state[index], index);
}

void Gic400::attach_distributor_hooks() {
    dist_.on_write(gicd::CTLR::offset, [this](uint32_t, uint32_t, uint32_t) { update(); });
    dist_.on_write(gicd::IGROUPR::offset, [this](uint32_t i, uint32_t, uint32_t) {
        dist_.set(gicd::IGROUPR::offset, dist_.get(gicd::IGROUPR::offset, i) & implemented_bits(i), i);
        update();
    });
    dist_.on_write(gicd::IPRIORITYR::offset, [this](uint32_t i, uint32_t, uint32_t) {
        const uint32_t v = dist_.get(gicd::IPRIORITYR::offset, i);
        dist_.set(gicd::IPRIORITYR::offset, v & implemented_priority_bits & implemented_bytes(i), i);
        update();
    });
    // SGI and PPI targets are read-only and name the reading CPU; SPIs can only target CPU 0.
    dist_.on_write(gicd::ITARGETSR::offset, [this](uint32_t i, uint32_t old, uint32_t) {
        const uint32_t v = i < first_spi / 4 ? old : dist_.get(gicd::ITARGETSR::offset, i) & cpu0_targets;
        dist_.set(gicd::ITARGETSR::offset, v, i);
        update();
    });
    dist_.on_write(gicd::ICFGR::offset, [this](uint32_t i, uint32_t old, uint32_t) {
        const uint32_t v = i < first_spi / 16 ? old : dist_.get(gicd::ICFGR::offset, i) | model_bits;
        dist_.set(gicd::ICFGR::offset, v, i);
        update();
    });
    dist_.on_read_view(gicd::PPISR::offset, [this](uint32_t) {
        dist_.set(gicd::PPISR::offset, (input_[0] >> first_implemented_ppi) << 9);
    });
    dist_.on_read_view(gicd::SPISR::offset, [this](uint32_t i) { dist_.set(gicd::SPISR::offset, input_[i + 1], i); });
}

// Enable, pending and active: set/clear pairs over the model's state words.
void Gic400::attach_state_hooks() {
    dist_.on_write(gicd::ISENABLER::offset, [this](uint32_t i, uint32_t, uint32_t w) {
        mirror_pair(gicd::ISENABLER::offset, gicd::ICENABLER::offset, enabled_, true, i, w);
        update();
    });
    dist_.on_write(gicd::ICENABLER::offset, [this](uint32_t i, uint32_t, uint32_t w) {
        mirror_pair(gicd::ISENABLER::offset, gicd::ICENABLER::offset, enabled_, false, i, i == 0 ? w & ~sgi_mask : w);
        update();
    });
    // SGI pending bits are read-only here: SGIR and S/CPENDSGIR set and clear them.
    dist_.on_write(gicd::ISPENDR::offset, [this](uint32_t i, uint32_t, uint32_t w) {
        mirror_pair(gicd::ISPENDR::offset, gicd::ICPENDR::offset, latched_, true, i, i == 0 ? w & ~sgi_mask : w);
        mirror_sgi_pending();
        update();
    });
    dist_.on_write(gicd::ICPENDR::offset, [this](uint32_t i, uint32_t, uint32_t w) {
        mirror_pair(gicd::ISPENDR::offset, gicd::ICPENDR::offset, latched_, false, i, i == 0 ? w & ~sgi_mask : w);
        mirror_sgi_pending();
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
        dist_.on_read_view(offset, [this, offset](uint32_t i) {
            uint32_t v = 0;
            for (unsigned b = 0; b < 32; ++b) v |= uint32_t{pending(i * 32 + b)} << b;
            dist_.set(offset, v, i);
        });
    }
}

void Gic400::attach_sgi_hooks() {
    dist_.on_write(gicd::SGIR::offset, [this](uint32_t, uint32_t, uint32_t w) {
        const uint32_t filter = (w & gicd::SGIR::TARGETLISTFILTER::mask) >> gicd::SGIR::TARGETLISTFILTER::shift;
        const uint32_t targets = (w & gicd::SGIR::CPUTARGETLIST::mask) >> gicd::SGIR::CPUTARGETLIST::shift;
        const unsigned id = w & gicd::SGIR::SGIINTID::mask;
        // A Secure write forwards the SGI only if NSATT names its group (IHI 0048B 4.3.15).
        const bool group_matches = group(id) == ((w & gicd::SGIR::NSATT::mask) ? 1u : 0u);
        // Filter 0: the listed CPUs; 1: all others (none here); 2: the requesting CPU.
        if (group_matches && ((filter == 0 && (targets & 1u)) || filter == 2)) assign(latched_, id, true);
        mirror_sgi_pending();
        update();
    });
    // One byte per SGI, bit 0 = source CPU 0, the only source.
    auto sgi_bytes = [this](uint32_t i, uint32_t w, bool set) {
        for (unsigned b = 0; b < 4; ++b)
            if ((w >> (8 * b)) & 1u) assign(latched_, i * 4 + b, set);
        mirror_sgi_pending();
        update();
    };
    dist_.on_write(gicd::SPENDSGIR::offset, [sgi_bytes](uint32_t i, uint32_t, uint32_t w) { sgi_bytes(i, w, true); });
    dist_.on_write(gicd::CPENDSGIR::offset, [sgi_bytes](uint32_t i, uint32_t, uint32_t w) { sgi_bytes(i, w, false); });
}

void Gic400::mirror_sgi_pending() {
    for (uint32_t i = 0; i < gicd::SPENDSGIR::count; ++i) {
        uint32_t v = 0;
        for (unsigned b = 0; b < 4; ++b) v |= ((latched_[0] >> (i * 4 + b)) & 1u) << (8 * b);
        dist_.set(gicd::SPENDSGIR::offset, v, i);
        dist_.set(gicd::CPENDSGIR::offset, v, i);
    }
}

void Gic400::attach_cpu_interface_hooks() {
    cpu_.on_write(gicc::CTLR::offset, [this](uint32_t, uint32_t, uint32_t) { update(); });
    cpu_.on_write(gicc::PMR::offset, [this](uint32_t, uint32_t, uint32_t) {
        cpu_.set(gicc::PMR::offset, cpu_.get(gicc::PMR::offset) & implemented_priority_bits & 0xFF);
        update();
    });
    // A binary point below the minimum reads back as the minimum (IHI 0048B 4.4.3).
    cpu_.on_write(gicc::BPR::offset, [this](uint32_t, uint32_t, uint32_t) {
        cpu_.set(gicc::BPR::offset, std::max(cpu_.get(gicc::BPR::offset), min_binary_point));
        update();
    });
    cpu_.on_write(gicc::ABPR::offset, [this](uint32_t, uint32_t, uint32_t) {
        cpu_.set(gicc::ABPR::offset, std::max(cpu_.get(gicc::ABPR::offset), min_alias_binary_point));
        update();
    });
    cpu_.on_read(gicc::IAR::offset, [this](uint32_t) { cpu_.set(gicc::IAR::offset, acknowledge(false)); });
    cpu_.on_read(gicc::AIAR::offset, [this](uint32_t) { cpu_.set(gicc::AIAR::offset, acknowledge(true)); });
    cpu_.on_write(gicc::EOIR::offset, [this](uint32_t, uint32_t, uint32_t w) {
        end_of_interrupt(w & gicc::EOIR::INTID::mask, false);
    });
    cpu_.on_write(gicc::AEOIR::offset, [this](uint32_t, uint32_t, uint32_t w) {
        end_of_interrupt(w & gicc::AEOIR::INTID::mask, true);
    });
    cpu_.on_write(gicc::DIR::offset, [this](uint32_t, uint32_t, uint32_t w) {
        if (cpu_.get(gicc::CTLR::offset) & gicc::CTLR::EOIMODES::mask) deactivate(w & gicc::DIR::INTID::mask);
    });
    cpu_.on_read_view(gicc::RPR::offset, [this](uint32_t) { cpu_.set(gicc::RPR::offset, running_priority()); });
    cpu_.on_read_view(gicc::HPPIR::offset, [this](uint32_t) { cpu_.set(gicc::HPPIR::offset, highest_pending_view(false)); });
    cpu_.on_read_view(gicc::AHPPIR::offset, [this](uint32_t) { cpu_.set(gicc::AHPPIR::offset, highest_pending_view(true)); });
    cpu_.on_read_view(gicc::APR0::offset, [this](uint32_t) { cpu_.set(gicc::APR0::offset, active_priorities(0)); });
    cpu_.on_read_view(gicc::NSAPR0::offset, [this](uint32_t) { cpu_.set(gicc::NSAPR0::offset, active_priorities(1)); });
}

void Gic400::distributor_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time&) {
    serve_register_access(dist_, trans);
}

void Gic400::cpu_interface_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time&) {
    serve_register_access(cpu_, trans);
}

unsigned Gic400::distributor_debug(tlm::tlm_generic_payload& trans) { return serve_register_debug(dist_, trans); }

unsigned Gic400::cpu_interface_debug(tlm::tlm_generic_payload& trans) { return serve_register_debug(cpu_, trans); }

void Gic400::set_input(unsigned id, bool level) {
    if (id < first_ppi || !implemented(id) || bit(input_, id) == level) return;
    if (level && edge_triggered(id)) assign(latched_, id, true);
    assign(input_, id, level);
    update();
}

}  // namespace stereovp
