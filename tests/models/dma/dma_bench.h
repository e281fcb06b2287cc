#pragma once
// A DMA test bench: router, 16 MiB DDR at 0, an error slave, the DMA's registers
// at regs_base, the interconnect with one HP port, and the DMA looped back
// MM2S -> stream -> S2MM. The test body runs in a thread as the CPU would; both
// initiators (the CPU's register accesses, the DMA's data) pass a TLM protocol
// checker, the DMA's checking the data against the memory too.
#include <cstring>
#include <functional>

#include <gtest/gtest.h>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>

#include "models/bus/interconnect.h"
#include "models/bus/router.h"
#include "models/dma/axi_dma.h"
#include "models/mem/memory.h"
#include "models/stream/axi_stream.h"
#include "tests/support/register_io.h"
#include "tests/support/sc_bench.h"
#include "tests/support/tlm_protocol_checker.h"

namespace stereovp::test {

inline constexpr uint64_t regs_base = 0xA0000000;
inline constexpr uint64_t error_slave_base = 0x80000000;
inline constexpr uint64_t ddr_size = 16 << 20;

// Answers every access with an AXI SLVERR.
struct ErrorSlave : sc_core::sc_module {
    tlm_utils::simple_target_socket<ErrorSlave> socket{"socket"};
    explicit ErrorSlave(sc_core::sc_module_name n) : sc_module(n) {
        socket.register_b_transport(this, &ErrorSlave::b_transport);
    }
    void b_transport(tlm::tlm_generic_payload& t, sc_core::sc_time&) { t.set_response_status(tlm::TLM_GENERIC_ERROR_RESPONSE); }
};

inline model::axi_dma::Params bench_dma_params() {
    model::axi_dma::Params p;
    p.data_width = 64;
    p.max_burst = 256;
    p.length_width = 26;
    p.clock = 250'000'000;  // as the bench's AXI master: the stream side is never the bottleneck here
    return p;
}

struct BenchParams {
    model::axi_dma::Params dma = bench_dma_params();
    MasterParams master{64, 250'000'000, 4};
    PortParams port{128, 250'000'000, 1, 0};
    TargetParams ddr{2400e6 * 8 * 0.8, sc_core::sc_time(60, sc_core::SC_NS), Arbitration::round_robin};
    unsigned stream_depth = 16;
};

struct DmaBench : sc_core::sc_module {
    SC_HAS_PROCESS(DmaBench);
    DmaBench(sc_core::sc_module_name n, const BenchParams& p, std::function<void(DmaBench&)> body)
        : sc_module(n),
          router("router"),
          ddr("ddr", ddr_size, sc_core::SC_ZERO_TIME),
          error_slave("error_slave"),
          bus(router, sc_core::sc_time(10, sc_core::SC_US)),
          stream("loop", p.dma.data_width, p.stream_depth, p.dma.clock),
          params(p),
          body_(std::move(body)) {
        router.add_target("ddr.mem", 0, ddr_size).bind(ddr.target_socket);
        router.add_target("err.regs", error_slave_base, 0x10000).bind(error_slave.socket);
        bus.add_port("hp0", p.port);
        bus.add_target("ddr.mem", "ddr", p.ddr);
        dma = std::make_unique<AxiDma>("dma", p.dma, bus.add_master("dma.mm2s", "hp0", p.master),
                                       bus.add_master("dma.s2mm", "hp0", p.master));
        router.add_target("dma.regs", regs_base, 0x10000).bind(dma->target_socket);
        dma->initiator_socket.bind(dma_checker.target_socket);
        dma_checker.initiator_socket.bind(router.add_master("dma"));
        cpu.bind(cpu_checker.target_socket);
        cpu_checker.initiator_socket.bind(router.add_master("cpu"));
        dma->connect_mm2s(&stream);
        dma->connect_s2mm(&stream);
        dma->mm2s_irq.connect([this](bool l) { mm2s_irq = l; irq_changed.notify(sc_core::SC_ZERO_TIME); });
        dma->s2mm_irq.connect([this](bool l) { s2mm_irq = l; irq_changed.notify(sc_core::SC_ZERO_TIME); });
        SC_THREAD(run);
    }
    void run() {
        completion.run([this] { body_(*this); });
    }

    uint32_t rd(uint32_t offset) {
        uint32_t v = 0;
        EXPECT_EQ(access(false, regs_base + offset, v), tlm::TLM_OK_RESPONSE);
        return v;
    }
    void wr(uint32_t offset, uint32_t v) { EXPECT_EQ(access(true, regs_base + offset, v), tlm::TLM_OK_RESPONSE); }
    tlm::tlm_response_status access(bool write, uint64_t a, uint32_t& v) {
        return test::register_access(cpu, write, a, v);
    }
    /// Waits (simulated time) until `done` holds, checking after every IRQ change or 1 us.
    void wait_until(const std::function<bool()>& done) {
        for (int i = 0; i < 1'000'000 && !done(); ++i) wait(sc_core::sc_time(1, sc_core::SC_US), irq_changed);
    }
    uint8_t* mem(uint64_t a) { return ddr.data() + a; }

    Router router;
    Memory ddr;
    ErrorSlave error_slave;
    Interconnect bus;
    AxiStreamChannel stream;
    std::unique_ptr<AxiDma> dma;
    tlm_utils::simple_initiator_socket<DmaBench> cpu{"cpu"};
    TlmProtocolChecker cpu_checker{"cpu_checker"};
    TlmProtocolChecker dma_checker{"dma_checker", {true, true}};
    BenchBody completion{"dma test body"};
    BenchParams params;
    bool mm2s_irq = false;
    bool s2mm_irq = false;
    sc_core::sc_event irq_changed;

private:
    std::function<void(DmaBench&)> body_;
};

}  // namespace stereovp::test
