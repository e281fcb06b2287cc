#include "models/periph/cadence_uart.h"

#include "models/common/register_access.h"
#include "stereovp/regs/cadence_uart.h"

namespace stereovp {

namespace uart = regs::cadence_uart;

namespace {
constexpr std::size_t rx_fifo_depth = 64;
constexpr uint32_t chmode_local_loopback = 2;  // MR.CHMODE: TX looped into RX, nothing on the line
}  // namespace

CadenceUart::CadenceUart(sc_core::sc_module_name name, Console& console)
    : sc_module(name), target_socket("target_socket"), regs_(this->name(), uart::registers), console_(console) {
    target_socket.register_b_transport(this, &CadenceUart::b_transport);
    target_socket.register_transport_dbg(this, &CadenceUart::transport_dbg);

    regs_.on_write(uart::CR::offset, [this](uint32_t, uint32_t, uint32_t written) {
        if (written & uart::CR::RXRST::mask) rx_fifo_.clear();
        // The FIFO resets and the timeout restart complete at once: their self-clearing bits read 0.
        regs_.clear_bits(uart::CR::offset, uart::CR::RXRST::mask | uart::CR::TXRST::mask | uart::CR::RSTTO::mask);
        update_irq();
    });
    regs_.on_write(uart::FIFO::offset, [this](uint32_t, uint32_t, uint32_t written) {
        if (enabled(uart::CR::TXEN::mask, uart::CR::TXDIS::mask)) transmit(static_cast<uint8_t>(written));
    });
    regs_.on_read(uart::FIFO::offset, [this](uint32_t) {
        uint32_t c = 0;
        if (!rx_fifo_.empty()) {
            c = rx_fifo_.front();
            rx_fifo_.pop_front();
            if (rx_fifo_.empty()) regs_.set_bits(uart::ISR::offset, uart::ISR::RXEMPTY::mask);
        }
        regs_.set(uart::FIFO::offset, c);
        update_irq();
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
    regs_.on_read_view(uart::SR::offset, [this](uint32_t) { regs_.set(uart::SR::offset, status()); });
    regs_.on_read_view(uart::ISR::offset, [this](uint32_t) {
        // The transmit FIFO is always empty, so its raw status is always pending.
        regs_.set_bits(uart::ISR::offset, uart::ISR::TXEMPTY::mask);
    });
}

bool CadenceUart::enabled(uint32_t enable, uint32_t disable) const {
    const uint32_t cr = regs_.get(uart::CR::offset);
    return (cr & enable) && !(cr & disable);
}

// Transmission is instantaneous: to the console, or in local loopback into the receiver.
void CadenceUart::transmit(uint8_t c) {
    const uint32_t mode = (regs_.get(uart::MR::offset) & uart::MR::CHMODE::mask) >> uart::MR::CHMODE::shift;
    if (mode != chmode_local_loopback) {
        const char ch = static_cast<char>(c);
        console_.write(std::string_view(&ch, 1));
        ++tx_bytes_;
        return;
    }
    if (!enabled(uart::CR::RXEN::mask, uart::CR::RXDIS::mask)) return;
    if (rx_fifo_.size() == rx_fifo_depth) {
        regs_.set_bits(uart::ISR::offset, uart::ISR::RXOVR::mask);  // receiver overflow: the byte is lost
    } else {
        rx_fifo_.push_back(c);
        const uint32_t trigger = regs_.get(uart::RXWM::offset) & uart::RXWM::RTRIG::mask;
        if (trigger && rx_fifo_.size() >= trigger) regs_.set_bits(uart::ISR::offset, uart::ISR::RXTRIG::mask);
        if (rx_fifo_.size() == rx_fifo_depth) regs_.set_bits(uart::ISR::offset, uart::ISR::RXFULL::mask);
    }
    update_irq();
}

uint32_t CadenceUart::status() const {
    uint32_t sr = uart::SR::TXEMPTY::mask;
    const uint32_t trigger = regs_.get(uart::RXWM::offset) & uart::RXWM::RTRIG::mask;
    if (rx_fifo_.empty()) sr |= uart::SR::RXEMPTY::mask;
    if (rx_fifo_.size() == rx_fifo_depth) sr |= uart::SR::RXFULL::mask;
    if (trigger && rx_fifo_.size() >= trigger) sr |= uart::SR::RXTRIG::mask;
    return sr;
}

void CadenceUart::update_irq() {
    uint32_t raw = regs_.get(uart::ISR::offset) | uart::ISR::TXEMPTY::mask;
    if (rx_fifo_.empty()) raw |= uart::ISR::RXEMPTY::mask;
    irq.set((raw & regs_.get(uart::IMR::offset)) != 0);
}

void CadenceUart::b_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time&) {
    serve_register_access(regs_, trans);
}

unsigned CadenceUart::transport_dbg(tlm::tlm_generic_payload& trans) { return serve_register_debug(regs_, trans); }

}  // namespace stereovp
