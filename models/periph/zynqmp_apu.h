#pragma once
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>

#include "models/common/register_bank.h"

namespace stereovp {

/// @brief ZynqMP APU control registers (UG1087 "APU"): reset vector bases and
/// power control, as the standalone BSP programs them at EL3.
///
/// One core and no power management here, so the values are only stored;
/// IEN/IDS set and clear the interrupt mask as on the device.
class ZynqmpApu : public sc_core::sc_module {
public:
    tlm_utils::simple_target_socket<ZynqmpApu> target_socket;

    explicit ZynqmpApu(sc_core::sc_module_name name);

private:
    void b_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay);
    unsigned transport_dbg(tlm::tlm_generic_payload& trans);

    RegisterBank regs_;
};

}  // namespace stereovp
