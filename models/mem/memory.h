#pragma once
#include <cstdint>
#include <string>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>

namespace stereovp {

/// @brief Byte-addressable memory target (DDR, OCM, BRAM) with b_transport,
/// DMI and debug transport. Addresses arriving here are offsets into the region.
///
/// Storage is an anonymous mapping, so a 2 GiB DDR costs only the pages the
/// firmware and the DMA actually touch.
class Memory : public sc_core::sc_module {
public:
    tlm_utils::simple_target_socket<Memory> target_socket;

    Memory(sc_core::sc_module_name name, uint64_t size, sc_core::sc_time access_latency);
    ~Memory() override;
    Memory(const Memory&) = delete;
    Memory& operator=(const Memory&) = delete;

    uint8_t* data() { return data_; }
    uint64_t size() const { return size_; }

private:
    void b_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay);
    bool get_direct_mem_ptr(tlm::tlm_generic_payload& trans, tlm::tlm_dmi& dmi);
    unsigned transport_dbg(tlm::tlm_generic_payload& trans);
    bool in_range(const tlm::tlm_generic_payload& trans) const;
    unsigned copy(tlm::tlm_generic_payload& trans);

    uint64_t size_;
    uint8_t* data_;
    sc_core::sc_time latency_;
};

}  // namespace stereovp
