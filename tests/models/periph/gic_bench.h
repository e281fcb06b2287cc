#pragma once
// A GIC-400 driven through its registers from a test initiator, as the
// firmware's driver would, with the nIRQ and nFIQ outputs observed. The
// driver's traffic passes a TLM protocol checker per socket; the test body
// runs in the bench's thread, after the driver's usual set-up, and the test
// fails if it did not run to its end.
#include <gtest/gtest.h>
#include <tlm_utils/simple_initiator_socket.h>

#include <functional>

#include "models/periph/gic400.h"
#include "stereovp/regs/gic400_cpu_interface.h"
#include "stereovp/regs/gic400_distributor.h"
#include "tests/support/register_io.h"
#include "tests/support/sc_bench.h"
#include "tests/support/tlm_protocol_checker.h"

namespace stereovp::test {

namespace gicd = regs::gic400_distributor;
namespace gicc = regs::gic400_cpu_interface;

// Every access must complete with OKAY: the GIC answers reserved offsets RAZ/WI.
struct Driver : sc_core::sc_module {
    tlm_utils::simple_initiator_socket<Driver> dist{"dist"};
    tlm_utils::simple_initiator_socket<Driver> cpu{"cpu"};
    explicit Driver(sc_core::sc_module_name n) : sc_module(n) {}
    uint32_t access(tlm_utils::simple_initiator_socket<Driver>& s, bool write, uint32_t a, uint32_t v, unsigned len) {
        EXPECT_EQ(test::register_access(s, write, a, v, len), tlm::TLM_OK_RESPONSE) << std::hex << a;
        return v;
    }
    uint32_t rd_d(uint32_t a) { return access(dist, false, a, 0, 4); }
    void wr_d(uint32_t a, uint32_t v, unsigned len = 4) { access(dist, true, a, v, len); }
    uint32_t rd_c(uint32_t a) { return access(cpu, false, a, 0, 4); }
    void wr_c(uint32_t a, uint32_t v) { access(cpu, true, a, v, 4); }
    uint32_t iar() { return rd_c(gicc::IAR::offset) & gicc::IAR::INTID::mask; }
    void eoi(uint32_t id) { wr_c(gicc::EOIR::offset, id); }
    void priority(unsigned id, uint8_t p) { wr_d(gicd::IPRIORITYR::offset + id, p, 1); }  // byte access
    void enable(unsigned id) { wr_d(gicd::ISENABLER::offset + 4 * (id / 32), 1u << (id % 32)); }
    void target_cpu0(unsigned id) { wr_d(gicd::ITARGETSR::offset + id, 1, 1); }
};

struct GicBench : sc_core::sc_module {
    SC_HAS_PROCESS(GicBench);
    GicBench(sc_core::sc_module_name n, std::function<void(GicBench&)> body)
        : sc_module(n), gic("gic"), drv("drv"), body_(std::move(body)) {
        drv.dist.bind(dist_checker.target_socket);
        dist_checker.initiator_socket.bind(gic.distributor_socket);
        drv.cpu.bind(cpu_checker.target_socket);
        cpu_checker.initiator_socket.bind(gic.cpu_interface_socket);
        gic.irq_out.connect([this](bool l) { irq = l; });
        gic.fiq_out.connect([this](bool l) { fiq = l; });
        SC_THREAD(run);
    }
    void run() {
        completion.run([this] {
            drv.wr_d(gicd::CTLR::offset, 3);
            drv.wr_c(gicc::CTLR::offset, 3);
            drv.wr_c(gicc::PMR::offset, 0xFF);
            drv.wr_c(gicc::BPR::offset, 0);
            body_(*this);
        });
    }
    Gic400 gic;
    Driver drv;
    TlmProtocolChecker dist_checker{"dist_checker"}, cpu_checker{"cpu_checker"};
    BenchBody completion{"gic driver"};
    bool irq = false;
    bool fiq = false;

private:
    std::function<void(GicBench&)> body_;
};

inline void run_gic(std::function<void(GicBench&)> body) {
    GicBench bench("bench", std::move(body));
    run_bench();
}

}  // namespace stereovp::test
