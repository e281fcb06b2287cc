#pragma once
#include <cstdint>
#include <deque>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>

#include "models/common/console.h"
#include "models/common/interrupt_line.h"
#include "models/common/register_bank.h"

namespace stereovp {

/// @brief Cadence UART (ZynqMP UART0/1) as a bare-metal driver uses it.
///
/// Transmission is instantaneous: a byte written to FIFO while the
/// transmitter is enabled goes to the console at once, so TXFULL never sets
/// and TXEMPTY is always set. There is no receive input; in local loopback
/// (MR.CHMODE = 2) transmitted bytes go into the 64-byte receive FIFO instead
/// of the console, with RXTRIG (RXWM), RXFULL, RXEMPTY and overflow status.
class CadenceUart : public sc_core::sc_module {
public:
    tlm_utils::simple_target_socket<CadenceUart> target_socket;
    InterruptLine irq;

    CadenceUart(sc_core::sc_module_name name, Console& console);

    uint64_t bytes_transmitted() const { return tx_bytes_; }

private:
    void b_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay);
    unsigned transport_dbg(tlm::tlm_generic_payload& trans);
    bool enabled(uint32_t enable, uint32_t disable) const;
    void transmit(uint8_t c);
    uint32_t status() const;
    void update_irq();

    RegisterBank regs_;
    Console& console_;
    uint64_t tx_bytes_ = 0;
    std::deque<uint8_t> rx_fifo_;
};

}  // namespace stereovp
