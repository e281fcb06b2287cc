#include "models/periph/plain_registers.h"

#include "models/common/register_access.h"

namespace stereovp {

void PlainRegisters::b_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time&) {
    serve_register_access(regs_, trans);
}

unsigned PlainRegisters::transport_dbg(tlm::tlm_generic_payload& trans) { return serve_register_debug(regs_, trans); }

}  // namespace stereovp
