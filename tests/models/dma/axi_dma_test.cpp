// AXI DMA (PG021 direct register mode): register semantics, every error path,
// and copy times against the interconnect's closed form. One simulation per TEST.
#include "models/dma/axi_dma.h"

#include <gtest/gtest.h>

#include <vector>

#include "stereovp/regs/axi_dma.h"
#include "tests/models/dma/dma_bench.h"

namespace stereovp {
namespace {

using test::BenchParams;
using test::DmaBench;
namespace r = regs::axi_dma;
namespace cr = r::MM2S_DMACR;
namespace sr = r::MM2S_DMASR;
using sc_core::sc_time;

constexpr uint64_t src = 0x100000, dst = 0x400000;
constexpr uint32_t run_with_irqs = cr::RS::mask | cr::IOC_IRQEN::mask | cr::ERR_IRQEN::mask;

void fill(DmaBench& b, uint64_t a, uint32_t n, uint8_t seed) {
    for (uint32_t i = 0; i < n; ++i) *b.mem(a + i) = static_cast<uint8_t>(i * 7 + seed);
}
void start_s2mm(DmaBench& b, uint64_t da, uint32_t length) {
    b.wr(r::S2MM_DMACR::offset, run_with_irqs);
    b.wr(r::S2MM_DA::offset, static_cast<uint32_t>(da));
    b.wr(r::S2MM_DA_MSB::offset, static_cast<uint32_t>(da >> 32));
    b.wr(r::S2MM_LENGTH::offset, length);
}
void start_mm2s(DmaBench& b, uint64_t sa, uint32_t length) {
    b.wr(r::MM2S_DMACR::offset, run_with_irqs);
    b.wr(r::MM2S_SA::offset, static_cast<uint32_t>(sa));
    b.wr(r::MM2S_SA_MSB::offset, static_cast<uint32_t>(sa >> 32));
    b.wr(r::MM2S_LENGTH::offset, length);
}
void run(const BenchParams& p, std::function<void(DmaBench&)> body) {
    DmaBench bench("bench", p, std::move(body));
    test::run_bench();
}
// Halted with exactly `error` (and Err_Irq), RS cleared, the channel's line up.
void expect_halted_with(DmaBench& b, uint32_t cr_offset, uint32_t sr_offset, uint32_t error) {
    const uint32_t status = b.rd(sr_offset);
    EXPECT_EQ(status & (sr::DMAINTERR::mask | sr::DMASLVERR::mask | sr::DMADECERR::mask), error);
    EXPECT_TRUE(status & sr::HALTED::mask);
    EXPECT_TRUE(status & sr::ERR_IRQ::mask);
    EXPECT_FALSE(status & sr::IOC_IRQ::mask);
    EXPECT_FALSE(b.rd(cr_offset) & cr::RS::mask);
}

TEST(AxiDma, ResetValuesRunStopResetAndInterruptAcknowledge) {
    run({}, [](DmaBench& b) {
        // PG021 Register Space, MM2S_DMACR (00h): IRQThreshold = 1, bit 1 reserved and read as 1.
        EXPECT_EQ(b.rd(r::MM2S_DMACR::offset), 0x00010002u) << "PG021 reset value";
        EXPECT_EQ(b.rd(r::S2MM_DMACR::offset), 0x00010002u);
        EXPECT_EQ(b.rd(r::S2MM_DMASR::offset), sr::HALTED::mask);
        b.wr(r::S2MM_DMACR::offset, cr::RS::mask);
        EXPECT_FALSE(b.rd(r::S2MM_DMASR::offset) & sr::HALTED::mask) << "RS=1 leaves Halted";
        b.wr(r::S2MM_DMACR::offset, 0);
        EXPECT_TRUE(b.rd(r::S2MM_DMASR::offset) & sr::HALTED::mask);

        fill(b, src, 256, 1);
        b.wr(r::S2MM_DMACR::offset, cr::RS::mask);  // IOC not enabled on S2MM
        b.wr(r::S2MM_DA::offset, dst);
        b.wr(r::S2MM_LENGTH::offset, 256);
        start_mm2s(b, src, 256);
        b.wait_until([&] { return b.rd(r::S2MM_DMASR::offset) & sr::IDLE::mask; });
        EXPECT_TRUE(b.rd(r::S2MM_DMASR::offset) & sr::IOC_IRQ::mask);
        EXPECT_FALSE(b.s2mm_irq) << "IOC_Irq without IOC_IrqEn stays off the line";
        EXPECT_TRUE(b.mm2s_irq);
        b.wr(r::MM2S_DMASR::offset, sr::IOC_IRQ::mask);  // write 1 to clear
        EXPECT_FALSE(b.rd(r::MM2S_DMASR::offset) & sr::IOC_IRQ::mask);
        EXPECT_FALSE(b.mm2s_irq);
        b.wr(r::S2MM_DMACR::offset, cr::RS::mask | cr::IOC_IRQEN::mask);
        EXPECT_TRUE(b.s2mm_irq) << "enabling with IOC_Irq pending raises the line";

        b.wr(r::MM2S_DMACR::offset, cr::RESET::mask);
        EXPECT_EQ(b.rd(r::MM2S_DMACR::offset), 0x00010002u) << "Reset self-clears";
        EXPECT_EQ(b.rd(r::S2MM_DMACR::offset), 0x00010002u) << "and resets both channels";
        EXPECT_EQ(b.rd(r::S2MM_DMASR::offset), sr::HALTED::mask);
        EXPECT_EQ(b.rd(r::MM2S_SA::offset), 0u);
        EXPECT_FALSE(b.s2mm_irq);
        // 256 bytes: one burst each way through the data checker.
        EXPECT_EQ(b.dma_checker.transactions(), 2u);
        EXPECT_GT(b.cpu_checker.transactions(), 20u);
    });
}

TEST(AxiDma, LoopbackCopiesAndTlastEndsS2mmWithTheReceivedLength) {
    run({}, [](DmaBench& b) {
        fill(b, src, 5000, 3);
        std::memset(b.mem(dst), 0xEE, 8192);
        start_s2mm(b, dst, 8192);
        start_mm2s(b, src, 5000);
        b.wait_until([&] { return b.s2mm_irq && b.mm2s_irq; });
        EXPECT_EQ(b.rd(r::S2MM_LENGTH::offset), 5000u) << "bytes received, as PG021 writes back";
        EXPECT_EQ(std::memcmp(b.mem(src), b.mem(dst), 5000), 0);
        EXPECT_EQ(*b.mem(dst + 5000), 0xEE) << "nothing written past the packet";
        EXPECT_TRUE(b.rd(r::S2MM_DMASR::offset) & sr::IDLE::mask);
        EXPECT_TRUE(b.rd(r::MM2S_DMASR::offset) & sr::IDLE::mask);
        EXPECT_EQ(b.stream.packets(), 3u) << "2 KiB bursts: 64-bit x 256 beats";
    });
}

// Time from the MM2S start to the S2MM interrupt for a 1 MiB copy.
sc_time copy_time(const BenchParams& p, uint32_t bytes) {
    sc_time elapsed;
    run(p, [&](DmaBench& b) {
        start_s2mm(b, dst, bytes);
        const sc_time start = sc_core::sc_time_stamp();
        start_mm2s(b, src, bytes);
        b.wait_until([&] { return b.s2mm_irq; });
        elapsed = sc_core::sc_time_stamp() - start;
        EXPECT_TRUE(b.rd(r::S2MM_DMASR::offset) & sr::IOC_IRQ::mask);
    });
    return elapsed;
}

TEST(AxiDma, LinkBoundCopyTakesBytesOverLinkBandwidthPlusLatencies) {
    BenchParams p;
    p.dma.data_width = 128;
    p.master = {128, 250'000'000, 8};
    p.port = {64, 250'000'000, 1, 0};  // 2 GB/s less one address cycle per 512 beats
    const uint32_t bytes = 1 << 20, n = bytes / 4096;
    const double t_link = 513 / 250e6, t_master = 256 / 250e6, t_ddr = 4096 / p.ddr.bytes_per_second;
    const double fill = t_master + t_link + t_ddr + 60e-9;  // one burst through every stage
    // The read pipeline runs at the link; each packet's write trails it by one fill.
    const double expected = fill + (n - 1) * t_link + fill;
    EXPECT_NEAR(copy_time(p, bytes).to_seconds(), expected, 0.02 * expected);
}

TEST(AxiDma, DdrBoundCopyTakesReadPlusWriteBytesOverDdrBandwidth) {
    BenchParams p;
    p.dma.data_width = 128;
    p.master = {128, 250'000'000, 8};
    p.ddr.bytes_per_second = 800e6 * 8 * 0.25;  // 1.6 GB/s shared by the reads and the writes
    const uint32_t bytes = 1 << 20;
    const double expected = 2.0 * bytes / p.ddr.bytes_per_second;
    EXPECT_NEAR(copy_time(p, bytes).to_seconds(), expected, 0.02 * expected);
}

// PG021 Register Space, MM2S_DMASR (04h): DMAIntErr "is always 0" in direct
// register mode (no zero-length descriptor exists there); writing LENGTH = 0
// with RS = 1 starts nothing and the channel still takes the next LENGTH.
TEST(AxiDma, ZeroLengthStartsNothingAndRaisesNoError) {
    run({}, [](DmaBench& b) {
        fill(b, src, 64, 5);
        start_s2mm(b, dst, 64);
        start_mm2s(b, src, 0);
        sc_core::wait(sc_time(5, sc_core::SC_US));
        const uint32_t status = b.rd(r::MM2S_DMASR::offset);
        EXPECT_EQ(status & (sr::DMAINTERR::mask | sr::ERR_IRQ::mask | sr::HALTED::mask | sr::IOC_IRQ::mask), 0u);
        EXPECT_TRUE(b.rd(r::MM2S_DMACR::offset) & cr::RS::mask);
        EXPECT_FALSE(b.mm2s_irq);
        EXPECT_EQ(b.stream.packets(), 0u);
        b.wr(r::MM2S_LENGTH::offset, 64);
        b.wait_until([&] { return b.s2mm_irq; });
        EXPECT_EQ(std::memcmp(b.mem(src), b.mem(dst), 64), 0);
    });
}

// PG021 Register Space, MM2S_LENGTH (28h) / S2MM_LENGTH (58h): the register is
// c_sg_length_width bits wide, so a wider value keeps its low bits and raises no error.
TEST(AxiDma, LengthWiderThanTheRegisterKeepsItsLowBits) {
    BenchParams p;
    p.dma.length_width = 14;
    run(p, [](DmaBench& b) {
        fill(b, src, 1024, 2);
        std::memset(b.mem(dst), 0xEE, 1024);
        const uint32_t wide = (1u << 14) | 100;  // 16484 bytes asked, 14 bits kept: 100
        start_s2mm(b, dst, wide);
        EXPECT_EQ(b.rd(r::S2MM_LENGTH::offset), 100u);
        start_mm2s(b, src, wide);
        EXPECT_EQ(b.rd(r::MM2S_LENGTH::offset), 100u);
        b.wait_until([&] { return b.s2mm_irq && b.mm2s_irq; });
        EXPECT_EQ(b.rd(r::S2MM_DMASR::offset) & (sr::DMAINTERR::mask | sr::ERR_IRQ::mask), 0u);
        EXPECT_TRUE(b.rd(r::S2MM_DMASR::offset) & sr::IOC_IRQ::mask);
        EXPECT_EQ(b.rd(r::S2MM_LENGTH::offset), 100u);
        EXPECT_EQ(std::memcmp(b.mem(src), b.mem(dst), 100), 0);
        EXPECT_EQ(*b.mem(dst + 100), 0xEE) << "not one byte more";
    });
}

// PG021 Register Space, reserved offsets of the AXI4-Lite window: OKAY, read 0, writes ignored.
TEST(AxiDma, ReservedOffsetsReadZeroWithOkay) {
    run({}, [](DmaBench& b) {
        for (uint32_t offset : {0x08u, 0x10u, 0x2Cu, 0x5Cu, 0x60u, 0xFFFCu}) {
            uint32_t v = 0xFFFFFFFF;
            EXPECT_EQ(b.access(true, test::regs_base + offset, v), tlm::TLM_OK_RESPONSE) << std::hex << offset;
            v = 0xFFFFFFFF;
            EXPECT_EQ(b.access(false, test::regs_base + offset, v), tlm::TLM_OK_RESPONSE) << std::hex << offset;
            EXPECT_EQ(v, 0u) << std::hex << offset;
        }
        EXPECT_EQ(b.rd(r::MM2S_DMACR::offset), 0x00010002u) << "no register changed";
    });
}

// PG021 Register Space, DMASR error bits: an error halts the engine, so RS of
// both channels clears; only the failing channel reports the error.
TEST(AxiDma, UndecodedSourceIsADecodeErrorAndHaltsBothChannels) {
    run({}, [](DmaBench& b) {
        start_s2mm(b, dst, 4096);  // armed, waiting for a packet that never comes
        start_mm2s(b, 0x90000000, 4096);
        b.wait_until([&] { return b.mm2s_irq; });
        expect_halted_with(b, r::MM2S_DMACR::offset, r::MM2S_DMASR::offset, sr::DMADECERR::mask);
        EXPECT_EQ(b.stream.packets(), 0u);
        b.wait_until([&] { return b.rd(r::S2MM_DMASR::offset) & sr::HALTED::mask; });
        const uint32_t s2mm = b.rd(r::S2MM_DMASR::offset);
        EXPECT_TRUE(s2mm & sr::HALTED::mask) << "S2MM halted too";
        EXPECT_EQ(s2mm & (sr::DMAINTERR::mask | sr::DMASLVERR::mask | sr::DMADECERR::mask | sr::ERR_IRQ::mask), 0u);
        EXPECT_FALSE(b.rd(r::S2MM_DMACR::offset) & cr::RS::mask);
        EXPECT_FALSE(b.s2mm_irq);
    });
}

TEST(AxiDma, DestinationRunningPastTheRegionIsADecodeErrorAfterTheBytesThatFit) {
    run({}, [](DmaBench& b) {
        fill(b, src, 8192, 9);
        const uint64_t da = test::ddr_size - 4096;
        start_s2mm(b, da, 8192);
        start_mm2s(b, src, 8192);
        b.wait_until([&] { return b.s2mm_irq; });
        expect_halted_with(b, r::S2MM_DMACR::offset, r::S2MM_DMASR::offset, sr::DMADECERR::mask);
        EXPECT_EQ(std::memcmp(b.mem(src), b.mem(da), 4096), 0) << "the bursts inside DDR were written";
    });
}

TEST(AxiDma, SlaveErrorResponseIsASlaveError) {
    run({}, [](DmaBench& b) {
        start_s2mm(b, test::error_slave_base, 4096);
        start_mm2s(b, src, 4096);
        b.wait_until([&] { return b.s2mm_irq; });
        expect_halted_with(b, r::S2MM_DMACR::offset, r::S2MM_DMASR::offset, sr::DMASLVERR::mask);
        EXPECT_FALSE(b.rd(r::MM2S_DMACR::offset) & cr::RS::mask) << "the S2MM error stopped MM2S too";
        b.wait_until([&] { return b.rd(r::MM2S_DMASR::offset) & sr::HALTED::mask; });
        EXPECT_EQ(b.rd(r::MM2S_DMASR::offset) & sr::ERR_IRQ::mask, 0u);
    });
}

TEST(AxiDma, PacketLongerThanTheS2mmBufferIsAnInternalErrorAndNotWritten) {
    run({}, [](DmaBench& b) {
        fill(b, src, 8192, 11);
        std::memset(b.mem(dst), 0xEE, 8192);
        start_s2mm(b, dst, 4096 + 1024);  // room for two 2 KiB packets and half of the third
        start_mm2s(b, src, 8192);
        b.wait_until([&] { return b.s2mm_irq; });
        expect_halted_with(b, r::S2MM_DMACR::offset, r::S2MM_DMASR::offset, sr::DMAINTERR::mask);
        EXPECT_EQ(std::memcmp(b.mem(src), b.mem(dst), 4096), 0);
        EXPECT_EQ(*b.mem(dst + 4096), 0xEE) << "the packet that does not fit is not written";
        EXPECT_EQ(*b.mem(dst + 8191), 0xEE);
    });
}

TEST(AxiDma, ResetAbandonsAWaitingS2mmAndTheEngineWorksAfterwards) {
    run({}, [](DmaBench& b) {
        start_s2mm(b, dst, 4096);  // nothing arrives
        sc_core::wait(sc_time(10, sc_core::SC_US));
        b.wr(r::S2MM_DMACR::offset, cr::RESET::mask);
        EXPECT_EQ(b.rd(r::S2MM_DMASR::offset), sr::HALTED::mask);
        fill(b, src, 4096, 13);
        start_s2mm(b, dst, 4096);
        start_mm2s(b, src, 4096);
        b.wait_until([&] { return b.s2mm_irq; });
        EXPECT_TRUE(b.rd(r::S2MM_DMASR::offset) & sr::IOC_IRQ::mask);
        EXPECT_EQ(std::memcmp(b.mem(src), b.mem(dst), 4096), 0);
    });
}

}  // namespace
}  // namespace stereovp
