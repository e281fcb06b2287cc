// GIC-400: enable, pending, priority, targets, PMR masking and preemption by
// running priority, driven through its registers as the sw/drivers/gic does.
#include "models/periph/gic400.h"

#include <gtest/gtest.h>

#include "tests/models/periph/gic_bench.h"

namespace stereovp {
namespace {

using test::GicBench;
using test::run_gic;
namespace gicd = regs::gic400_distributor;
namespace gicc = regs::gic400_cpu_interface;

constexpr unsigned dma_irq = 121, uart_irq = 53, timer_ppi = 30;

TEST(Gic400, EnablePendingTargetAcknowledgeAndEnd) {
    run_gic([](GicBench& b) {
        b.drv.priority(dma_irq, 0xA0);
        b.gic.set_input(dma_irq, true);
        EXPECT_FALSE(b.irq) << "disabled";
        EXPECT_TRUE(b.drv.rd_d(gicd::ISPENDR::offset + 4 * (dma_irq / 32)) & (1u << (dma_irq % 32))) << "but pending";
        b.drv.enable(dma_irq);
        EXPECT_FALSE(b.irq) << "an SPI targeting no CPU is not signalled";
        b.drv.target_cpu0(dma_irq);
        EXPECT_TRUE(b.irq);
        EXPECT_EQ(b.drv.rd_d(gicd::ICENABLER::offset + 12) & (1u << (dma_irq % 32)), 1u << (dma_irq % 32))
            << "set- and clear-enable read the same state";
        EXPECT_EQ(b.drv.rd_c(gicc::HPPIR::offset), dma_irq);
        EXPECT_EQ(b.drv.iar(), dma_irq);
        EXPECT_FALSE(b.irq) << "active: not signalled again";
        EXPECT_EQ(b.drv.rd_c(gicc::RPR::offset), 0xA0u);
        EXPECT_EQ(b.drv.iar(), Gic400::spurious);
        b.gic.set_input(dma_irq, false);  // the device's handler cleared its status
        b.drv.eoi(dma_irq);
        EXPECT_FALSE(b.irq);
        EXPECT_EQ(b.drv.rd_c(gicc::RPR::offset), 0xFFu) << "idle priority";
        b.gic.set_input(dma_irq, true);
        EXPECT_TRUE(b.irq) << "level input asserted again";
        b.drv.wr_d(gicd::ICENABLER::offset + 12, 1u << (dma_irq % 32));
        EXPECT_FALSE(b.irq) << "clear-enable masks it";
        b.drv.wr_d(gicd::CTLR::offset, 0);
        b.drv.enable(dma_irq);
        EXPECT_FALSE(b.irq) << "distributor disabled";
    });
}

TEST(Gic400, HigherPriorityFirstAndPriorityMask) {
    run_gic([](GicBench& b) {
        for (unsigned id : {dma_irq, uart_irq}) {
            b.drv.enable(id);
            b.drv.target_cpu0(id);
        }
        b.drv.priority(dma_irq, 0x80);
        b.drv.priority(uart_irq, 0x40);  // lower value, higher priority
        b.drv.enable(timer_ppi);
        b.drv.priority(timer_ppi, 0xC0);
        b.gic.set_input(dma_irq, true);
        b.gic.set_input(uart_irq, true);
        b.gic.set_input(timer_ppi, true);
        EXPECT_EQ((b.drv.rd_d(gicd::IPRIORITYR::offset + 52) >> 8) & 0xFF, 0x40u) << "ID 53: byte 1 of word 13";
        b.drv.priority(timer_ppi, 0xC7);
        EXPECT_EQ((b.drv.rd_d(gicd::IPRIORITYR::offset + 28) >> 16) & 0xFF, 0xC0u) << "5 implemented priority bits";

        b.drv.wr_c(gicc::PMR::offset, 0x40);
        EXPECT_FALSE(b.irq) << "priority 0x40 is not below a PMR of 0x40";
        EXPECT_EQ(b.drv.iar(), Gic400::spurious);
        b.drv.wr_c(gicc::PMR::offset, 0x90);
        EXPECT_EQ(b.drv.iar(), uart_irq) << "highest priority first";
        EXPECT_EQ(b.drv.iar(), Gic400::spurious) << "0x80 cannot preempt the running 0x40";
        b.drv.eoi(uart_irq);
        b.gic.set_input(uart_irq, false);
        EXPECT_EQ(b.drv.iar(), dma_irq);
        b.drv.eoi(dma_irq);
        b.gic.set_input(dma_irq, false);
        EXPECT_EQ(b.drv.iar(), Gic400::spurious) << "the timer's 0xC0 is masked by PMR 0x90";
        b.drv.wr_c(gicc::PMR::offset, 0xF0);
        EXPECT_EQ(b.drv.iar(), timer_ppi);
    });
}

TEST(Gic400, HigherPriorityPreemptsRunningAndEndsInOrder) {
    run_gic([](GicBench& b) {
        for (unsigned id : {dma_irq, uart_irq}) {
            b.drv.enable(id);
            b.drv.target_cpu0(id);
        }
        b.drv.priority(dma_irq, 0xA0);
        b.drv.priority(uart_irq, 0x20);
        b.gic.set_input(dma_irq, true);
        EXPECT_EQ(b.drv.iar(), dma_irq);
        b.gic.set_input(uart_irq, true);
        EXPECT_TRUE(b.irq) << "0x20 preempts the running 0xA0";
        EXPECT_EQ(b.drv.iar(), uart_irq);
        EXPECT_EQ(b.drv.rd_c(gicc::RPR::offset), 0x20u);
        b.gic.set_input(uart_irq, false);
        b.drv.eoi(uart_irq);
        EXPECT_EQ(b.drv.rd_c(gicc::RPR::offset), 0xA0u) << "back to the preempted one";
        b.gic.set_input(dma_irq, false);
        b.drv.eoi(dma_irq);
        EXPECT_EQ(b.drv.rd_c(gicc::RPR::offset), 0xFFu);
    });
}

TEST(Gic400, EdgeTriggeredLatchesAndSoftwarePendingAndSgi) {
    run_gic([](GicBench& b) {
        b.drv.enable(dma_irq);
        b.drv.target_cpu0(dma_irq);
        b.drv.wr_d(gicd::ICFGR::offset + 4 * (dma_irq / 16), 2u << ((dma_irq % 16) * 2));  // edge
        b.gic.set_input(dma_irq, true);
        b.gic.set_input(dma_irq, false);
        EXPECT_TRUE(b.irq) << "the edge stays latched";
        EXPECT_EQ(b.drv.iar(), dma_irq);
        b.drv.eoi(dma_irq);
        EXPECT_FALSE(b.irq);

        b.drv.wr_d(gicd::ISPENDR::offset + 4 * (dma_irq / 32), 1u << (dma_irq % 32));
        EXPECT_TRUE(b.irq) << "set-pending by software";
        b.drv.wr_d(gicd::ICPENDR::offset + 4 * (dma_irq / 32), 1u << (dma_irq % 32));
        EXPECT_FALSE(b.irq);

        b.drv.wr_d(gicd::SGIR::offset, (2u << 24) | 5);  // SGI 5 to this CPU
        EXPECT_EQ(b.drv.iar(), 5u) << "SGIs are always enabled";
        b.drv.eoi(5);
        EXPECT_EQ(b.drv.rd_d(gicd::ITARGETSR::offset), 0x01010101u) << "SGI targets read as this CPU";
    });
}

}  // namespace
}  // namespace stereovp
