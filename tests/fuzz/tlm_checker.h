#pragma once
// A pass-through module that checks the TLM-2.0 base-protocol rules a target
// must keep in b_transport (IEEE 1666-2011, 14.x): it returns with a response
// status other than INCOMPLETE, and leaves the attributes that belong to the
// initiator alone (command, address, data pointer and length, streaming
// width, byte enables, and the data of a write). A violation aborts with the
// transaction, so the fuzzer keeps the input.
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>

namespace stereovp::fuzz {

class TlmChecker : public sc_core::sc_module {
public:
    tlm_utils::simple_target_socket<TlmChecker> target_socket{"target_socket"};
    tlm_utils::simple_initiator_socket<TlmChecker> initiator_socket{"initiator_socket"};
    uint64_t transactions = 0;

    explicit TlmChecker(sc_core::sc_module_name name) : sc_module(name) {
        target_socket.register_b_transport(this, &TlmChecker::b_transport);
    }

private:
    void b_transport(tlm::tlm_generic_payload& t, sc_core::sc_time& delay) {
        const tlm::tlm_command command = t.get_command();
        const uint64_t address = t.get_address();
        unsigned char* data = t.get_data_ptr();
        const unsigned length = t.get_data_length(), width = t.get_streaming_width();
        unsigned char* byte_enable = t.get_byte_enable_ptr();
        const unsigned byte_enable_length = t.get_byte_enable_length();
        const std::vector<unsigned char> written(data, data + (command == tlm::TLM_WRITE_COMMAND ? length : 0));
        const sc_core::sc_time start = sc_core::sc_time_stamp() + delay;
        t.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
        initiator_socket->b_transport(t, delay);
        ++transactions;
        const char* broken = nullptr;
        if (t.get_response_status() == tlm::TLM_INCOMPLETE_RESPONSE) broken = "returned TLM_INCOMPLETE_RESPONSE";
        else if (t.get_command() != command) broken = "changed the command";
        else if (t.get_address() != address) broken = "changed the address";
        else if (t.get_data_ptr() != data || t.get_data_length() != length) broken = "changed the data pointer or length";
        else if (t.get_streaming_width() != width) broken = "changed the streaming width";
        else if (t.get_byte_enable_ptr() != byte_enable || t.get_byte_enable_length() != byte_enable_length)
            broken = "changed the byte enables";
        else if (!written.empty() && std::memcmp(written.data(), data, length) != 0) broken = "modified write data";
        else if (sc_core::sc_time_stamp() + delay < start) broken = "moved the transaction's end before its start";
        if (!broken) return;
        std::fprintf(stderr, "TLM protocol violation: target %s (%s of %u bytes at 0x%" PRIx64 ")\n", broken,
                     command == tlm::TLM_WRITE_COMMAND ? "write" : "read", length, address);
        std::abort();
    }
};

}  // namespace stereovp::fuzz
