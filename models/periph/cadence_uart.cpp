#include "models/periph/cadence_uart.h"

#include "models/common/register_access.h"
#include "stereovp/regs/cadence_uart.h"

namespace stereovp {

namespace uart = regs::cadence_uart;

CadenceUart::CadenceUart(sc_core::sc_module_name name, Console& console)
    : sc_module(name), target_socket("target_socket"), regs_(this->name(), uart::registers), console_(console) {
    target_socket.register_b_transport(this, &CadenceUart::b_transport);
    target_socket.register_transport_dbg(this, &CadenceUart::transport_dbg);

    regs_.on_write(uart::CR::offset, [this](uint32_t, uint32_t, uint32_t) {
        // The FIFO resets and the timeout restart complete at once: their self-clearing bits read 0.
        regs_.clear_bits(uart::CR::offset, uart::CR::RXRST::mask | uart::CR::TXRST::mask | uart::CR::RSTTO::mask);
    });
    regs_.on_write(uart::FIFO::offset, [this](uint32_t, uint32_t, uint32_t written) {
        if (!transmitter_enabled()) return;
        const char c = static_cast<char>(written & uart::FIFO::DATA::mask);
        console_.write(std::string_view(&c, 1));
        ++tx_bytes_;
    });
    regs_.on_write(uart::IER::offset, [this](uint32_t, uint32_t, uint32_t written) {
        regs_.set_bits(uart::IMR::offset, written);
        update_irq();
    });
    regs_.on_write(uart::IDR::offset, [this](uint32_t, uint32_t, uint32_t written) {
        regs_.clear_bits(uart::IMR::offset, written);
        update_irq();
    });
    regs_.on_write(uart::ISR::offset, [this](uint32_t, uint32_t, uint32_t) { update_irq(); });
    regs_.on_read(uart::SR::offset, [this](uint32_t) {
        regs_.set(uart::SR::offset, uart::SR::TXEMPTY::mask | uart::SR::RXEMPTY::mask);
    });
    regs_.on_read(uart::ISR::offset, [this](uint32_t) {
        // The transmit FIFO is always empty, so its raw status is always pending.
        regs_.set_bits(uart::ISR::offset, uart::ISR::TXEMPTY::mask | uart::ISR::RXEMPTY::mask);
    });
}

bool CadenceUart::transmitter_enabled() const {
    const uint32_t cr = regs_.get(uart::CR::offset);
    return (cr & uart::CR::TXEN::mask) && !(cr & uart::CR::TXDIS::mask);
}

void CadenceUart::update_irq() {
    const uint32_t raw = regs_.get(uart::ISR::offset) | uart::ISR::TXEMPTY::mask | uart::ISR::RXEMPTY::mask;
    irq.set((raw & regs_.get(uart::IMR::offset)) != 0);
}

void CadenceUart::b_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time&) {
    serve_register_access(regs_, trans);
}

unsigned CadenceUart::transport_dbg(tlm::tlm_generic_payload& trans) {
    // Debug reads must not have side effects, so they see stored values only.
    if (!trans.is_read() || trans.get_data_length() != 4) return 0;
    const uint32_t v = regs_.get(static_cast<uint32_t>(trans.get_address()));
    std::memcpy(trans.get_data_ptr(), &v, 4);
    return 4;
}

}  // namespace stereovp
