#pragma once
// A TLM-2.0 base-protocol checker for the blocking and DMI interfaces: a
// pass-through module bound between a bench's initiator and its target.
//
//   initiator.socket.bind(checker.target_socket);
//   checker.initiator_socket.bind(target.target_socket);
//
// Initiator side (before the call): response status TLM_INCOMPLETE_RESPONSE,
// DMI hint cleared, a data pointer and a non-zero length, a streaming width
// above 0, a byte-enable length above 0 when there is a pointer, a valid
// command. Target side (after it): the response status set; command, address,
// data pointer, data length, streaming width and the byte-enable pointer and
// length as the initiator left them; the data array of a write untouched
// (IEEE 1666-2011 14.17); on a successful read with byte enables, disabled
// bytes of the data array untouched; the transaction's end (time + annotated
// delay) not moved earlier than it was when the call began. With `memory` set (a target
// without side effects that answers transport_dbg), the data itself: a
// successful write leaves the target holding exactly the enabled bytes, a
// streamed write the last beat per address; a successful read returns what
// the target holds, streamed reads repeating the streaming width.
// DMI: a granted region has a non-null pointer, contains the requested
// address, allows the requested access and has start <= end.
// Every violation is a GoogleTest failure naming the checker and the rule,
// unless `report` is off (the checker's own test counts them instead).
#include <cstdint>
#include <string>
#include <vector>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>

namespace stereovp::test {

class TlmProtocolChecker : public sc_core::sc_module {
public:
    struct Options {
        bool memory = false;  ///< the target is plain memory: check the data through transport_dbg
        bool report = true;   ///< turn violations into test failures
    };

    tlm_utils::simple_target_socket<TlmProtocolChecker> target_socket;        ///< the initiator binds here
    tlm_utils::simple_initiator_socket<TlmProtocolChecker> initiator_socket;  ///< bound to the target

    explicit TlmProtocolChecker(sc_core::sc_module_name name) : TlmProtocolChecker(name, Options{}) {}
    TlmProtocolChecker(sc_core::sc_module_name name, Options options);

    const std::vector<std::string>& violations() const { return violations_; }
    uint64_t transactions() const { return transactions_; }

private:
    struct Snapshot;
    void b_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay);
    bool get_direct_mem_ptr(tlm::tlm_generic_payload& trans, tlm::tlm_dmi& dmi);
    unsigned transport_dbg(tlm::tlm_generic_payload& trans);
    void invalidate_direct_mem_ptr(sc_dt::uint64 start, sc_dt::uint64 end);

    void check_initiator(const tlm::tlm_generic_payload& trans);
    void check_restored(const tlm::tlm_generic_payload& trans, const Snapshot& before);
    void check_disabled_bytes_kept(const tlm::tlm_generic_payload& trans, const Snapshot& before);
    void check_write_data_kept(const tlm::tlm_generic_payload& trans, const Snapshot& before);
    void check_timing(const tlm::tlm_generic_payload& trans, const Snapshot& before, const sc_core::sc_time& delay);
    void check_memory_data(const tlm::tlm_generic_payload& trans, const Snapshot& before);
    bool debug_read(uint64_t address, std::vector<uint8_t>& out);
    void violation(const tlm::tlm_generic_payload& trans, const std::string& rule);

    Options options_;
    std::vector<std::string> violations_;
    uint64_t transactions_ = 0;
};

}  // namespace stereovp::test
