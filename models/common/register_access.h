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

}  // namespace stereovp
