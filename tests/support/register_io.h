#pragma once
// One register access from a test's initiator socket, as a bare-metal driver
// would do it: a single-beat b_transport of `length` bytes.
#include <cstdint>

#include <systemc>
#include <tlm>

namespace stereovp::test {

template <typename Socket>
tlm::tlm_response_status register_access(Socket& socket, bool write, uint64_t address, uint32_t& value,
                                         unsigned length = 4) {
    tlm::tlm_generic_payload t;
    sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
    t.set_command(write ? tlm::TLM_WRITE_COMMAND : tlm::TLM_READ_COMMAND);
    t.set_address(address);
    t.set_data_ptr(reinterpret_cast<unsigned char*>(&value));
    t.set_data_length(length);
    t.set_streaming_width(length);
    socket->b_transport(t, delay);
    return t.get_response_status();
}

}  // namespace stereovp::test
