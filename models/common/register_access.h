#pragma once
#include <tlm>

#include "models/common/register_bank.h"

namespace stereovp {

/// @brief Serves a TLM transaction from a register bank and sets the response:
/// an offset with no register is TLM_ADDRESS_ERROR_RESPONSE (AXI DECERR), an
/// access size the bank does not support is TLM_BURST_ERROR_RESPONSE.
inline void serve_register_access(RegisterBank& bank, tlm::tlm_generic_payload& trans) {
    if (trans.get_byte_enable_ptr() || trans.get_streaming_width() < trans.get_data_length()) {
        trans.set_response_status(tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE);
        return;
    }
    const auto status = trans.is_write()
                            ? bank.write(trans.get_address(), trans.get_data_ptr(), trans.get_data_length())
                            : bank.read(trans.get_address(), trans.get_data_ptr(), trans.get_data_length());
    switch (status) {
    case RegisterBank::Status::ok: trans.set_response_status(tlm::TLM_OK_RESPONSE); break;
    case RegisterBank::Status::unmapped: trans.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE); break;
    case RegisterBank::Status::bad_size: trans.set_response_status(tlm::TLM_BURST_ERROR_RESPONSE); break;
    }
}

/// @brief Serves a debug transport (TLM-2.0 transport_dbg) from a register
/// bank: reads see RegisterBank::peek, with no side effects; debug writes are
/// refused (0 bytes), since a register write is a side effect by nature.
/// Returns the bytes served.
inline unsigned serve_register_debug(RegisterBank& bank, tlm::tlm_generic_payload& trans) {
    if (!trans.is_read() || trans.get_byte_enable_ptr()) return 0;
    const unsigned n = trans.get_data_length();
    return bank.peek(trans.get_address(), trans.get_data_ptr(), n) == RegisterBank::Status::ok ? n : 0;
}

}  // namespace stereovp
