#include "tests/support/tlm_protocol_checker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <sstream>

namespace stereovp::test {

namespace {

bool enabled(const tlm::tlm_generic_payload& t, unsigned i) {
    const uint8_t* be = t.get_byte_enable_ptr();
    return !be || be[i % t.get_byte_enable_length()] != TLM_BYTE_DISABLED;
}

}  // namespace

// What the initiator handed over, to compare with what comes back.
struct TlmProtocolChecker::Snapshot {
    tlm::tlm_command command;
    uint64_t address;
    unsigned char* data;
    unsigned length, streaming_width, be_length;
    unsigned char* be;
    std::vector<uint8_t> bytes;   // the data array before the call
    std::vector<uint8_t> target;  // memory: the streaming window's contents before the call
    bool target_known = false;
    sc_core::sc_time end;  // time + annotated delay when the call began
};

TlmProtocolChecker::TlmProtocolChecker(sc_core::sc_module_name name, Options options)
    : sc_module(name), target_socket("target_socket"), initiator_socket("initiator_socket"), options_(options) {
    target_socket.register_b_transport(this, &TlmProtocolChecker::b_transport);
    target_socket.register_get_direct_mem_ptr(this, &TlmProtocolChecker::get_direct_mem_ptr);
    target_socket.register_transport_dbg(this, &TlmProtocolChecker::transport_dbg);
    initiator_socket.register_invalidate_direct_mem_ptr(this, &TlmProtocolChecker::invalidate_direct_mem_ptr);
}

void TlmProtocolChecker::violation(const tlm::tlm_generic_payload& t, const std::string& rule) {
    std::ostringstream s;
    s << name() << ": " << rule << " (" << (t.is_read() ? "read" : t.is_write() ? "write" : "ignore") << " of "
      << t.get_data_length() << " bytes at 0x" << std::hex << t.get_address() << ")";
    violations_.push_back(s.str());
    if (options_.report) ADD_FAILURE() << s.str();
}

void TlmProtocolChecker::check_initiator(const tlm::tlm_generic_payload& t) {
    if (t.get_response_status() != tlm::TLM_INCOMPLETE_RESPONSE)
        violation(t, "initiator: response status not TLM_INCOMPLETE_RESPONSE before the call");
    if (t.is_dmi_allowed()) violation(t, "initiator: DMI hint set before the call");
    if (!t.get_data_ptr()) violation(t, "initiator: no data pointer");
    if (t.get_data_length() == 0) violation(t, "initiator: data length 0");
    if (t.get_streaming_width() == 0) violation(t, "initiator: streaming width 0");
    if (t.get_byte_enable_ptr() && t.get_byte_enable_length() == 0)
        violation(t, "initiator: byte-enable pointer with byte-enable length 0");
    if (t.get_command() != tlm::TLM_READ_COMMAND && t.get_command() != tlm::TLM_WRITE_COMMAND &&
        t.get_command() != tlm::TLM_IGNORE_COMMAND)
        violation(t, "initiator: invalid command");
}

void TlmProtocolChecker::check_restored(const tlm::tlm_generic_payload& t, const Snapshot& b) {
    if (t.get_response_status() == tlm::TLM_INCOMPLETE_RESPONSE) violation(t, "target: response status not set");
    if (t.get_command() != b.command) violation(t, "target: command changed");
    if (t.get_address() != b.address) violation(t, "target: address not restored");
    if (t.get_data_ptr() != b.data) violation(t, "target: data pointer changed");
    if (t.get_data_length() != b.length) violation(t, "target: data length changed");
    if (t.get_streaming_width() != b.streaming_width) violation(t, "target: streaming width changed");
    if (t.get_byte_enable_ptr() != b.be || t.get_byte_enable_length() != b.be_length)
        violation(t, "target: byte enables changed");
}

void TlmProtocolChecker::check_disabled_bytes_kept(const tlm::tlm_generic_payload& t, const Snapshot& b) {
    if (!t.is_read() || !t.is_response_ok() || !b.be || b.bytes.size() != b.length) return;
    for (unsigned i = 0; i < b.length; ++i)
        if (!enabled(t, i) && t.get_data_ptr()[i] != b.bytes[i]) {
            violation(t, "target: read wrote data byte " + std::to_string(i) + " whose byte enable is off");
            return;
        }
}

void TlmProtocolChecker::check_write_data_kept(const tlm::tlm_generic_payload& t, const Snapshot& b) {
    if (!t.is_write() || t.get_data_ptr() != b.data || b.bytes.size() != b.length) return;
    if (!std::equal(b.bytes.begin(), b.bytes.end(), t.get_data_ptr())) violation(t, "target: write modified the data array");
}

void TlmProtocolChecker::check_timing(const tlm::tlm_generic_payload& t, const Snapshot& b, const sc_core::sc_time& delay) {
    // A target may wait and take the waited time off the delay, never more.
    if (sc_core::sc_time_stamp() + delay < b.end) violation(t, "target: annotated delay moved the end earlier");
}

bool TlmProtocolChecker::debug_read(uint64_t address, std::vector<uint8_t>& out) {
    tlm::tlm_generic_payload d;
    d.set_command(tlm::TLM_READ_COMMAND);
    d.set_address(address);
    d.set_data_ptr(out.data());
    d.set_data_length(static_cast<unsigned>(out.size()));
    d.set_streaming_width(static_cast<unsigned>(out.size()));
    return initiator_socket->transport_dbg(d) == out.size();
}

void TlmProtocolChecker::check_memory_data(const tlm::tlm_generic_payload& t, const Snapshot& b) {
    if (!options_.memory || !b.target_known || !t.is_response_ok() || t.get_command() == tlm::TLM_IGNORE_COMMAND) return;
    const unsigned width = std::min(b.streaming_width, b.length);
    std::vector<uint8_t> now(width);
    if (!debug_read(b.address, now)) return;
    if (t.is_write()) {
        // Each address holds the last enabled beat written to it, else what it held.
        std::vector<uint8_t> want = b.target;
        for (unsigned i = 0; i < b.length; ++i)
            if (enabled(t, i)) want[i % width] = b.bytes[i];
        if (now != want) violation(t, "target: memory after the write is not the enabled bytes (byte enables or "
                                      "streaming width not honoured)");
        return;
    }
    for (unsigned i = 0; i < b.length; ++i)
        if (enabled(t, i) && t.get_data_ptr()[i] != b.target[i % width]) {
            violation(t, "target: read byte " + std::to_string(i) + " is not what the memory holds at offset " +
                             std::to_string(i % width) + " (streaming width not honoured?)");
            return;
        }
}

void TlmProtocolChecker::b_transport(tlm::tlm_generic_payload& t, sc_core::sc_time& delay) {
    ++transactions_;
    check_initiator(t);
    Snapshot b{t.get_command(), t.get_address(), t.get_data_ptr(), t.get_data_length(), t.get_streaming_width(),
               t.get_byte_enable_length(), t.get_byte_enable_ptr(), {}, {}, false, {}};
    if (b.data && b.length) b.bytes.assign(b.data, b.data + b.length);
    b.end = sc_core::sc_time_stamp() + delay;
    if (options_.memory && b.streaming_width) {
        b.target.resize(std::min(b.streaming_width, b.length));
        b.target_known = debug_read(b.address, b.target);
    }
    initiator_socket->b_transport(t, delay);
    check_restored(t, b);
    check_disabled_bytes_kept(t, b);
    check_write_data_kept(t, b);
    check_timing(t, b, delay);
    check_memory_data(t, b);
}

bool TlmProtocolChecker::get_direct_mem_ptr(tlm::tlm_generic_payload& t, tlm::tlm_dmi& dmi) {
    const uint64_t address = t.get_address();
    const bool granted = initiator_socket->get_direct_mem_ptr(t, dmi);
    if (t.get_address() != address) violation(t, "DMI: address not restored");
    if (!granted) return false;
    if (!dmi.get_dmi_ptr()) violation(t, "DMI: granted with a null pointer");
    if (dmi.get_start_address() > dmi.get_end_address()) violation(t, "DMI: start address above end address");
    if (address < dmi.get_start_address() || address > dmi.get_end_address())
        violation(t, "DMI: granted range does not contain the requested address");
    if ((t.is_read() && !dmi.is_read_allowed()) || (t.is_write() && !dmi.is_write_allowed()))
        violation(t, "DMI: granted without the requested access");
    return true;
}

unsigned TlmProtocolChecker::transport_dbg(tlm::tlm_generic_payload& t) {
    const unsigned n = initiator_socket->transport_dbg(t);
    if (n > t.get_data_length()) violation(t, "debug transport returned more bytes than the data length");
    return n;
}

void TlmProtocolChecker::invalidate_direct_mem_ptr(sc_dt::uint64 start, sc_dt::uint64 end) {
    target_socket->invalidate_direct_mem_ptr(start, end);
}

}  // namespace stereovp::test
