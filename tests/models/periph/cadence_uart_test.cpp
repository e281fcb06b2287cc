#include "models/periph/cadence_uart.h"

#include <gtest/gtest.h>
#include <tlm_utils/simple_initiator_socket.h>

#include <cstdio>
#include <functional>
#include <fstream>
#include <sstream>

#include "stereovp/regs/cadence_uart.h"
#include "tests/support/register_io.h"
#include "tests/support/sc_bench.h"
#include "tests/support/tlm_protocol_checker.h"

namespace stereovp {
namespace {

namespace uart = regs::cadence_uart;

// Drives the UART's registers the way a bare-metal driver does, from a thread,
// through the TLM protocol checker.
struct Driver : sc_core::sc_module {
    SC_HAS_PROCESS(Driver);
    tlm_utils::simple_initiator_socket<Driver> socket{"socket"};
    test::TlmProtocolChecker checker{"checker"};
    test::BenchBody body{"driver"};
    std::function<void(Driver&)> checks;
    Driver(sc_core::sc_module_name n, CadenceUart& uart, std::function<void(Driver&)> c)
        : sc_module(n), checks(std::move(c)) {
        socket.bind(checker.target_socket);
        checker.initiator_socket.bind(uart.target_socket);
        SC_THREAD(run);
    }
    void run() {
        body.run([this] { checks(*this); });
    }
    tlm::tlm_response_status access(bool write, uint64_t a, uint32_t& v) {
        return test::register_access(socket, write, a, v);
    }
    uint32_t rd(uint64_t a) {
        uint32_t v = 0;
        EXPECT_EQ(access(false, a, v), tlm::TLM_OK_RESPONSE);
        return v;
    }
    void wr(uint64_t a, uint32_t v) { EXPECT_EQ(access(true, a, v), tlm::TLM_OK_RESPONSE); }
};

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

}  // namespace
}  // namespace stereovp
