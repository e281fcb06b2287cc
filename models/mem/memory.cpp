#include "models/mem/memory.h"

#include <sys/mman.h>

#include <cstring>
#include <new>

namespace stereovp {

Memory::Memory(sc_core::sc_module_name name, uint64_t size, sc_core::sc_time access_latency)
    : sc_module(name), target_socket("target_socket"), size_(size), latency_(access_latency) {
    void* p = mmap(nullptr, size_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
    // First touches of 4 KiB pages were a third of a store-bound firmware's CPU
    // time (page faults and zeroing); 2 MiB pages take 512x fewer faults. Only
    // advice: without transparent huge pages it changes nothing.
    madvise(p, size_, MADV_HUGEPAGE);
    data_ = static_cast<uint8_t*>(p);
    target_socket.register_b_transport(this, &Memory::b_transport);
    target_socket.register_get_direct_mem_ptr(this, &Memory::get_direct_mem_ptr);
    target_socket.register_transport_dbg(this, &Memory::transport_dbg);
}

Memory::~Memory() { munmap(data_, size_); }

bool Memory::in_range(const tlm::tlm_generic_payload& trans) const {
    const uint64_t a = trans.get_address();
    return a < size_ && trans.get_data_length() <= size_ - a;
}

unsigned Memory::copy(tlm::tlm_generic_payload& trans) {
    if (!in_range(trans)) {
        trans.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
        return 0;
    }
    if (trans.get_byte_enable_ptr()) {
        trans.set_response_status(tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE);
        return 0;
    }
    // A memory is not a FIFO: the base protocol has a target refuse streaming it does not do.
    if (trans.get_streaming_width() < trans.get_data_length()) {
        trans.set_response_status(tlm::TLM_BURST_ERROR_RESPONSE);
        return 0;
    }
    uint8_t* mem = data_ + trans.get_address();
    const unsigned len = trans.get_data_length();
    if (trans.is_read())
        std::memcpy(trans.get_data_ptr(), mem, len);
    else if (trans.is_write())
        std::memcpy(mem, trans.get_data_ptr(), len);
    trans.set_response_status(tlm::TLM_OK_RESPONSE);
    return len;
}

void Memory::b_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay) {
    copy(trans);
    delay += latency_;
    trans.set_dmi_allowed(true);
}

unsigned Memory::transport_dbg(tlm::tlm_generic_payload& trans) { return copy(trans); }

bool Memory::get_direct_mem_ptr(tlm::tlm_generic_payload&, tlm::tlm_dmi& dmi) {
    dmi.set_dmi_ptr(data_);
    dmi.set_start_address(0);
    dmi.set_end_address(size_ - 1);
    dmi.allow_read_write();
    dmi.set_read_latency(latency_);
    dmi.set_write_latency(latency_);
    return true;
}

}  // namespace stereovp
