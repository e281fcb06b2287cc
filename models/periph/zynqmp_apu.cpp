#include "models/periph/zynqmp_apu.h"

#include "models/common/register_access.h"
#include "stereovp/regs/zynqmp_apu.h"

namespace stereovp {

namespace apu = regs::zynqmp_apu;

ZynqmpApu::ZynqmpApu(sc_core::sc_module_name name)
    : sc_module(name), target_socket("target_socket"), regs_(this->name(), apu::registers, apu::reserved) {
    target_socket.register_b_transport(this, &ZynqmpApu::b_transport);
    target_socket.register_transport_dbg(this, &ZynqmpApu::transport_dbg);
    // IMR bits set mean masked: IEN unmasks, IDS masks.
    regs_.on_write(apu::IEN::offset, [this](uint32_t, uint32_t, uint32_t w) { regs_.clear_bits(apu::IMR::offset, w); });
    regs_.on_write(apu::IDS::offset, [this](uint32_t, uint32_t, uint32_t w) { regs_.set_bits(apu::IMR::offset, w); });
}

void ZynqmpApu::b_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time&) { serve_register_access(regs_, trans); }

unsigned ZynqmpApu::transport_dbg(tlm::tlm_generic_payload& trans) { return serve_register_debug(regs_, trans); }

}  // namespace stereovp
