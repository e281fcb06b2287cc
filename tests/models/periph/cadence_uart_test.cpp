#include "models/periph/cadence_uart.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <functional>
#include <fstream>
#include <sstream>

#include "stereovp/regs/cadence_uart.h"
#include "tests/support/register_driver.h"
#include "tests/support/sc_bench.h"

namespace stereovp {
namespace {

namespace uart = regs::cadence_uart;

using Driver = test::RegisterDriver;

TEST(CadenceUart, TransmitsWhenEnabledAndReportsStatus) {
    const std::string path = ::testing::TempDir() + "uart_out.txt";
    {
        Console console(path);
        CadenceUart u("uart", console);
        Driver drv("drv", u, [&u](Driver& drv) {
            EXPECT_EQ(drv.rd(uart::CR::offset), 0x128u) << "reset value from UG1087";
            EXPECT_EQ(drv.rd(uart::BAUDGEN::offset), 0x28Bu);
            drv.wr(uart::FIFO::offset, 'x');  // TX disabled at reset (TXDIS set): dropped
            drv.wr(uart::CR::offset, uart::CR::TXEN::mask | uart::CR::RXEN::mask | uart::CR::TXRST::mask);
            EXPECT_EQ(drv.rd(uart::CR::offset) & uart::CR::TXRST::mask, 0u) << "reset bits self-clear";
            for (char c : std::string("ok\n")) drv.wr(uart::FIFO::offset, static_cast<uint8_t>(c));
            const uint32_t sr = drv.rd(uart::SR::offset);
            EXPECT_TRUE(sr & uart::SR::TXEMPTY::mask);
            EXPECT_FALSE(sr & uart::SR::TXFULL::mask);
            EXPECT_TRUE(sr & uart::SR::RXEMPTY::mask);
            EXPECT_EQ(u.bytes_transmitted(), 3u);
            uint32_t v = 0;
            EXPECT_EQ(drv.access(false, 0x3C, v), tlm::TLM_ADDRESS_ERROR_RESPONSE) << "0x3C has no register";
            EXPECT_FALSE(u.irq.level());
            drv.wr(uart::IER::offset, uart::IER::TXEMPTY::mask);
            EXPECT_TRUE(u.irq.level()) << "TX FIFO empty is pending once enabled";
            drv.wr(uart::IDR::offset, uart::IDR::TXEMPTY::mask);
            EXPECT_FALSE(u.irq.level());
        });
        test::run_bench();
        EXPECT_EQ(drv.checker.transactions(), 12u) << "every access of the body passed the checker";
    }
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    EXPECT_EQ(s.str(), "ok\n");
}

// Every register the XUartPs driver programs, with the reset values of UG1087
// (UART module) and its access modes: 14 interrupt sources in IER/IDR/IMR,
// self-clearing CR bits, the mode register's fields.
TEST(CadenceUart, RegisterMapResetValuesAndInterruptMask) {
    Console console(::testing::TempDir() + "uart_regs.txt");
    CadenceUart u("uart", console);
    Driver drv("drv", u, [](Driver& drv) {
        const std::pair<uint32_t, uint32_t> resets[] = {
            {uart::CR::offset, 0x128}, {uart::MR::offset, 0},       {uart::IMR::offset, 0},
            {uart::BAUDGEN::offset, 0x28B}, {uart::RXTOUT::offset, 0}, {uart::RXWM::offset, 0x20},
            {uart::MODEMCR::offset, 0}, {uart::MODEMSR::offset, 0}, {uart::BAUDDIV::offset, 0xF},
            {uart::FLOWDEL::offset, 0}, {uart::TXWM::offset, 0x20},  {uart::RXBS::offset, 0}};
        for (const auto& [offset, value] : resets) EXPECT_EQ(drv.rd(offset), value) << std::hex << offset;

        constexpr uint32_t all_sources = 0x3FFF;  // RXTRIG .. RBRK
        drv.wr(uart::IER::offset, all_sources);
        EXPECT_EQ(drv.rd(uart::IMR::offset), all_sources);
        EXPECT_EQ(drv.rd(uart::IER::offset), 0u) << "write-only";
        drv.wr(uart::IDR::offset, all_sources);
        EXPECT_EQ(drv.rd(uart::IMR::offset), 0u);
        drv.wr(uart::IMR::offset, all_sources);
        EXPECT_EQ(drv.rd(uart::IMR::offset), 0u) << "read-only: only IER/IDR change the mask";

        drv.wr(uart::CR::offset, uart::CR::RSTTO::mask | uart::CR::RXRST::mask | uart::CR::TXRST::mask |
                                     uart::CR::TXEN::mask | uart::CR::RXEN::mask);
        EXPECT_EQ(drv.rd(uart::CR::offset), uart::CR::TXEN::mask | uart::CR::RXEN::mask) << "RSTTO/RXRST/TXRST self-clear";
        drv.wr(uart::MR::offset, 0x3FFF);
        EXPECT_EQ(drv.rd(uart::MR::offset), 0x37FFu) << "MR bits 13:12 and 10:0, bit 11 reserved";
        drv.wr(uart::MODEMSR::offset, 0x1FF);
        EXPECT_EQ(drv.rd(uart::MODEMSR::offset), 0u) << "read-only, no modem lines";
    });
    test::run_bench();
}

// UG1085 UART "local loopback" mode (MR.CHMODE = 2), which XUartPs_SelfTest
// and the polled example use: transmitted bytes reach the receive FIFO, not
// the line; RXEMPTY/RXTRIG follow the FIFO level and the RXWM trigger.
TEST(CadenceUart, LocalLoopbackFillsTheReceiveFifo) {
    const std::string path = ::testing::TempDir() + "uart_loop.txt";
    Console console(path);
    CadenceUart u("uart", console);
    Driver drv("drv", u, [&u](Driver& drv) {
        drv.wr(uart::CR::offset, uart::CR::TXEN::mask | uart::CR::RXEN::mask);
        drv.wr(uart::MR::offset, 2u << uart::MR::CHMODE::shift);
        drv.wr(uart::RXWM::offset, 3);
        drv.wr(uart::IER::offset, uart::IER::RXTRIG::mask);
        EXPECT_TRUE(drv.rd(uart::SR::offset) & uart::SR::RXEMPTY::mask);
        for (char c : std::string("abc")) drv.wr(uart::FIFO::offset, static_cast<uint8_t>(c));
        EXPECT_EQ(u.bytes_transmitted(), 0u) << "nothing on the line";
        const uint32_t sr = drv.rd(uart::SR::offset);
        EXPECT_FALSE(sr & uart::SR::RXEMPTY::mask);
        EXPECT_TRUE(sr & uart::SR::RXTRIG::mask) << "3 bytes reach the trigger level 3";
        EXPECT_TRUE(u.irq.level());
        EXPECT_EQ(drv.rd(uart::FIFO::offset), uint32_t{'a'});
        EXPECT_EQ(drv.rd(uart::FIFO::offset), uint32_t{'b'});
        EXPECT_EQ(drv.rd(uart::FIFO::offset), uint32_t{'c'});
        EXPECT_TRUE(drv.rd(uart::SR::offset) & uart::SR::RXEMPTY::mask);
        drv.wr(uart::ISR::offset, uart::ISR::RXTRIG::mask);
        EXPECT_FALSE(u.irq.level()) << "the latched trigger is cleared, the level is below it";
        drv.wr(uart::MR::offset, 0);
        drv.wr(uart::FIFO::offset, 'z');
        EXPECT_EQ(u.bytes_transmitted(), 1u) << "normal mode: back on the line";
    });
    test::run_bench();
}

}  // namespace
}  // namespace stereovp
