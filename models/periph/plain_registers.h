#pragma once
#include <cstddef>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>

#include "models/common/register_bank.h"

namespace stereovp {

/// @brief A register window whose values are only stored: for blocks the
/// firmware programs but whose effect this VP does not model (the catalog
/// entry says which). Access modes and reset values come from the catalog.
class PlainRegisters : public sc_core::sc_module {
public:
    tlm_utils::simple_target_socket<PlainRegisters> target_socket;

    template <std::size_t N>
    PlainRegisters(sc_core::sc_module_name name, const RegisterSpec (&specs)[N], ReservedOffsets reserved)
        : sc_module(name), target_socket("target_socket"), regs_(this->name(), specs, reserved) {
        target_socket.register_b_transport(this, &PlainRegisters::b_transport);
        target_socket.register_transport_dbg(this, &PlainRegisters::transport_dbg);
    }

private:
    void b_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay);
    unsigned transport_dbg(tlm::tlm_generic_payload& trans);

    RegisterBank regs_;
};

}  // namespace stereovp
