// Speed of the DMA + interconnect models: an AXI DMA loops 64 MiB back
// (MM2S -> stream -> S2MM) in 4 KiB bursts, as sw/apps/dma_loopback_bench does
// (16 transfers of 4 MiB), driven directly through the registers. Prints the
// simulated time and the simulated bytes moved per wall-clock second.
// SystemC elaborates once per process, so this is one run, not a Google Benchmark loop.
#include <chrono>
#include <cstdio>
#include <cstring>

#include <tlm_utils/simple_initiator_socket.h>

#include "models/bus/interconnect.h"
#include "models/bus/router.h"
#include "models/dma/axi_dma.h"
#include "models/mem/memory.h"
#include "stereovp/regs/axi_dma.h"

namespace {

using namespace stereovp;
namespace r = regs::axi_dma;

constexpr uint64_t ddr_size = 256ull << 20, regs_base = 0xA0000000;
constexpr uint32_t transfer = 4u << 20, transfers = 16;
constexpr uint64_t src = 16u << 20, dst = 128u << 20;

struct Driver : sc_core::sc_module {
    SC_HAS_PROCESS(Driver);
    tlm_utils::simple_initiator_socket<Driver> socket{"socket"};
    explicit Driver(sc_core::sc_module_name n) : sc_module(n) { SC_THREAD(run); }
    void wr(uint32_t offset, uint32_t v) { access(true, offset, v); }
    uint32_t rd(uint32_t offset) {
        uint32_t v = 0;
        access(false, offset, v);
        return v;
    }
    void access(bool write, uint32_t offset, uint32_t& v) {
        tlm::tlm_generic_payload t;
        sc_core::sc_time d = sc_core::SC_ZERO_TIME;
        t.set_command(write ? tlm::TLM_WRITE_COMMAND : tlm::TLM_READ_COMMAND);
        t.set_address(regs_base + offset);
        t.set_data_ptr(reinterpret_cast<unsigned char*>(&v));
        t.set_data_length(4);
        t.set_streaming_width(4);
        socket->b_transport(t, d);
    }
    void run() {
        const uint32_t go = r::MM2S_DMACR::RS::mask | r::MM2S_DMACR::IOC_IRQEN::mask;
        for (uint32_t i = 0; i < transfers; ++i) {
            wr(r::S2MM_DMACR::offset, go);
            wr(r::S2MM_DA::offset, static_cast<uint32_t>(dst));
            wr(r::S2MM_LENGTH::offset, transfer);
            wr(r::MM2S_DMACR::offset, go);
            wr(r::MM2S_SA::offset, static_cast<uint32_t>(src));
            wr(r::MM2S_LENGTH::offset, transfer);
            while (!s2mm_done) wait(irq);  // the interrupt-driven firmware sleeps in WFI likewise
            s2mm_done = false;
            wr(r::S2MM_DMASR::offset, r::S2MM_DMASR::IOC_IRQ::mask);
            wr(r::MM2S_DMASR::offset, r::MM2S_DMASR::IOC_IRQ::mask);
        }
        sc_core::sc_stop();
    }
    bool s2mm_done = false;
    sc_core::sc_event irq;
};

}  // namespace

int sc_main(int, char**) {
    Router router("router");
    Memory ddr("ddr", ddr_size, sc_core::SC_ZERO_TIME);
    router.add_target("ddr.mem", 0, ddr_size).bind(ddr.target_socket);
    Interconnect bus(router, sc_core::sc_time(10, sc_core::SC_US));
    bus.add_port("hp0", {128, 250'000'000, 1, 0});
    bus.add_target("ddr.mem", "ddr", {2400e6 * 8 * 0.8, sc_core::sc_time(60, sc_core::SC_NS), Arbitration::round_robin});
    const MasterParams master{128, 250'000'000, 4};
    model::axi_dma::Params dma_params;
    dma_params.data_width = 128;
    dma_params.max_burst = 256;
    dma_params.length_width = 26;
    dma_params.clock = 250'000'000;
    AxiDma dma("dma0", dma_params, bus.add_master("dma0.mm2s", "hp0", master), bus.add_master("dma0.s2mm", "hp0", master));
    AxiStreamChannel loop("loop", 128, 16, dma_params.clock);
    dma.connect_mm2s(&loop);
    dma.connect_s2mm(&loop);
    router.add_target("dma0.regs", regs_base, 0x10000).bind(dma.target_socket);
    dma.initiator_socket.bind(router.add_master("dma0"));
    Driver cpu("cpu");
    cpu.socket.bind(router.add_master("cpu"));
    dma.s2mm_irq.connect([&cpu](bool level) {
        if (level) cpu.s2mm_done = true;
        cpu.irq.notify(sc_core::SC_ZERO_TIME);
    });
    for (uint64_t i = 0; i < transfer; ++i) ddr.data()[src + i] = static_cast<uint8_t>(i * 13);

    const auto t0 = std::chrono::steady_clock::now();
    sc_core::sc_start();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    const double copied = double(transfer) * transfers;
    const double simulated = sc_core::sc_time_stamp().to_seconds();
    const bool ok = std::memcmp(ddr.data() + src, ddr.data() + dst, transfer) == 0;
    std::printf("%s", bus.summary().c_str());
    std::printf("dma_loopback_bench: %.0f MiB copied in 4 KiB bursts, %s\n", copied / (1 << 20), ok ? "data OK" : "DATA MISMATCH");
    std::printf("simulated %.3f ms (%.2f GB/s copied), wall %.3f s\n", simulated * 1e3, copied / simulated / 1e9, wall);
    std::printf("simulated bytes copied per wall second: %.2f GB/s; bus traffic (read + write): %.2f GB/s\n",
                copied / wall / 1e9, 2 * copied / wall / 1e9);
    return ok ? 0 : 1;
}
