// GIC-400 register conformance, Secure view, one CPU interface. Each test
// names the section of the GICv2 architecture specification (Arm IHI 0048B)
// or the GIC-400 TRM (Arm DDI 0471B) whose rule it checks; the expected
// values are the documented ones, not read back from the model.
#include <gtest/gtest.h>

#include "tests/models/periph/gic_bench.h"

namespace stereovp {
namespace {

using test::GicBench;
using test::run_gic;
namespace gicd = regs::gic400_distributor;
namespace gicc = regs::gic400_cpu_interface;

constexpr unsigned spi = 121, timer_ppi = 30;
uint32_t bit_of(unsigned id) { return 1u << (id % 32); }
uint32_t word_of(uint32_t array, unsigned id) { return array + 4 * (id / 32); }

// IHI 0048B 4.3.2 GICD_TYPER: ITLinesNumber N gives 32 x (N + 1) IDs, CPUNumber
// is the count of CPU interfaces minus one; DDI 0471B ch. 3: LSPI = 31 and the
// Security Extensions are present. 4.3.3 / 4.4.14: GIC-400 r0p1 by Arm (0x43B).
TEST(Gic400Registers, TypeAndIdentification) {
    run_gic([](GicBench& b) {
        const uint32_t typer = b.drv.rd_d(gicd::TYPER::offset);
        EXPECT_EQ(32u * ((typer & 0x1F) + 1), 192u);
        EXPECT_EQ((typer >> 5) & 7, 0u) << "one CPU interface";
        EXPECT_EQ((typer >> 10) & 1, 1u) << "SecurityExtn";
        EXPECT_EQ((typer >> 11) & 0x1F, 31u) << "LSPI";
        EXPECT_EQ(b.drv.rd_d(gicd::IIDR::offset), 0x0200143Bu);
        EXPECT_EQ(b.drv.rd_c(gicc::IIDR::offset), 0x0202143Bu) << "ProductID 0x020, GICv2, r0p1, Arm";
        // CoreSight component identification: preamble 0x0D 0xF0 0x05 0xB1, part number 0x490.
        EXPECT_EQ(b.drv.rd_d(gicd::CIDR0::offset), 0x0Du);
        EXPECT_EQ(b.drv.rd_d(gicd::CIDR1::offset), 0xF0u);
        EXPECT_EQ(b.drv.rd_d(gicd::CIDR2::offset), 0x05u);
        EXPECT_EQ(b.drv.rd_d(gicd::CIDR3::offset), 0xB1u);
        EXPECT_EQ(b.drv.rd_d(gicd::PIDR0::offset) | (b.drv.rd_d(gicd::PIDR1::offset) & 0xF) << 8, 0x490u);
        b.drv.wr_d(gicd::TYPER::offset, 0);
        b.drv.wr_d(gicd::IIDR::offset, 0);
        EXPECT_EQ(b.drv.rd_d(gicd::TYPER::offset), typer) << "read-only: the write is ignored";
        EXPECT_EQ(b.drv.rd_d(gicd::IIDR::offset), 0x0200143Bu);
    });
}

// IHI 0048B 4.1.2 and each register's "unsupported interrupts" rule: reserved
// offsets and the bits of IDs the GIC does not implement are RAZ/WI. The
// vendor's ZynqMP driver programs 195 IDs, so IDs 192..194 are written.
TEST(Gic400Registers, ReservedOffsetsAndUnimplementedIdsAreRazWi) {
    run_gic([](GicBench& b) {
        for (uint32_t offset : {0xC30u, 0x4C0u, 0x8C0u, 0x118u, 0x198u, 0x218u, 0x098u}) {
            b.drv.wr_d(offset, 0xFFFFFFFF);
            EXPECT_EQ(b.drv.rd_d(offset), 0u) << std::hex << offset << ": registers of IDs 192 and up";
        }
        for (uint32_t offset : {0x00Cu, 0x07Cu, 0xD40u, 0xE00u, 0xF04u, 0xF30u, 0xFCCu}) {
            b.drv.wr_d(offset, 0xFFFFFFFF);
            EXPECT_EQ(b.drv.rd_d(offset), 0u) << std::hex << offset << ": reserved distributor offset";
        }
        for (uint32_t offset : {0x2Cu, 0x40u, 0xD4u, 0xF8u, 0x1004u, 0x1FFCu}) {
            b.drv.wr_c(offset, 0xFFFFFFFF);
            EXPECT_EQ(b.drv.rd_c(offset), 0u) << std::hex << offset << ": reserved CPU interface offset";
        }
        // DDI 0471B (interrupt inputs): the GIC-400 has PPIs 25..31 only; IDs 16..24 are RAZ/WI.
        b.drv.enable(20);
        b.drv.priority(20, 0x80);
        EXPECT_EQ(b.drv.rd_d(gicd::ISENABLER::offset) & bit_of(20), 0u);
        EXPECT_EQ(b.drv.rd_d(gicd::IPRIORITYR::offset + 20), 0u);
        b.gic.set_input(20, true);
        EXPECT_EQ(b.drv.rd_d(gicd::ISPENDR::offset) & bit_of(20), 0u) << "no input wire";
    });
}

// IHI 0048B 4.3.12: ITARGETSR0..7 (SGIs, PPIs) are read-only and each byte
// returns the reading CPU's bit; bits of absent CPU interfaces are RAZ/WI.
// 4.3.13: SGIs are edge-triggered, read-only; DDI 0471B ch. 3: ICFGR1 is
// read-only (PPIs 25..31 level-sensitive), SPIs reset to 0x55555555 with
// the low bit of each field read-only.
TEST(Gic400Registers, BankedSgiPpiTargetsAndConfiguration) {
    run_gic([](GicBench& b) {
        EXPECT_EQ(b.drv.rd_d(gicd::ITARGETSR::offset + 0), 0x01010101u) << "SGIs 0..3";
        EXPECT_EQ(b.drv.rd_d(gicd::ITARGETSR::offset + 16), 0u) << "IDs 16..19 not implemented";
        EXPECT_EQ(b.drv.rd_d(gicd::ITARGETSR::offset + 24), 0x01010100u) << "ID 24 absent, 25..27 present";
        b.drv.wr_d(gicd::ITARGETSR::offset + 28, 0xFFFFFFFF);
        EXPECT_EQ(b.drv.rd_d(gicd::ITARGETSR::offset + 28), 0x01010101u) << "read-only";
        b.drv.wr_d(gicd::ITARGETSR::offset + spi, 0xFF, 1);
        EXPECT_EQ(b.drv.rd_d(gicd::ITARGETSR::offset + spi - 1) >> 8 & 0xFF, 0x01u) << "one CPU interface";

        EXPECT_EQ(b.drv.rd_d(gicd::ICFGR::offset), 0xAAAAAAAAu);
        EXPECT_EQ(b.drv.rd_d(gicd::ICFGR::offset + 4), 0x55540000u);
        b.drv.wr_d(gicd::ICFGR::offset, 0);
        b.drv.wr_d(gicd::ICFGR::offset + 4, 0xFFFFFFFF);
        EXPECT_EQ(b.drv.rd_d(gicd::ICFGR::offset), 0xAAAAAAAAu);
        EXPECT_EQ(b.drv.rd_d(gicd::ICFGR::offset + 4), 0x55540000u);
        const uint32_t spi_cfg = gicd::ICFGR::offset + 4 * (spi / 16);
        EXPECT_EQ(b.drv.rd_d(spi_cfg), 0x55555555u);
        b.drv.wr_d(spi_cfg, 0);
        EXPECT_EQ(b.drv.rd_d(spi_cfg), 0x55555555u);
        b.drv.wr_d(spi_cfg, 0xFFFFFFFF);
        EXPECT_EQ(b.drv.rd_d(spi_cfg), 0xFFFFFFFFu) << "Int_config[1] programmable";

        // 4.3.5 / 4.3.6: SGI enables are RAO/WI on the GIC-400.
        b.drv.wr_d(gicd::ICENABLER::offset, 0xFFFFFFFF);
        EXPECT_EQ(b.drv.rd_d(gicd::ISENABLER::offset), 0x0000FFFFu);
    });
}

// IHI 0048B 4.3.11 / 4.3.12: IPRIORITYR and ITARGETSR are byte-accessible;
// DDI 0471B: 5 priority bits, the low three RAZ/WI.
TEST(Gic400Registers, PriorityAndTargetByteAccess) {
    run_gic([](GicBench& b) {
        b.drv.wr_d(gicd::IPRIORITYR::offset + 120, 0x40302010);
        b.drv.wr_d(gicd::IPRIORITYR::offset + spi, 0xFF, 1);
        EXPECT_EQ(b.drv.rd_d(gicd::IPRIORITYR::offset + 120), 0x4030F810u) << "one byte lane, bits [2:0] RAZ";
        uint32_t half = 0;
        EXPECT_EQ(test::register_access(b.drv.dist, false, gicd::IPRIORITYR::offset + 122, half, 2), tlm::TLM_OK_RESPONSE);
        EXPECT_EQ(half, 0x4030u);
        b.drv.wr_d(gicd::ITARGETSR::offset + 40, 0x01, 1);
        EXPECT_EQ(b.drv.rd_d(gicd::ITARGETSR::offset + 40), 0x00000001u);
    });
}

// IHI 0048B 4.4.2: GICC_PMR implements the same bits as the priority fields;
// 4.4.3 / 4.4.8: a binary point below the minimum reads as the minimum
// (2 for Group 0 with 5 priority bits, 3 for Group 1's ABPR).
TEST(Gic400Registers, PriorityMaskAndBinaryPointMinimums) {
    run_gic([](GicBench& b) {
        b.drv.wr_c(gicc::PMR::offset, 0xFF);
        EXPECT_EQ(b.drv.rd_c(gicc::PMR::offset), 0xF8u);
        b.drv.wr_c(gicc::BPR::offset, 0);
        EXPECT_EQ(b.drv.rd_c(gicc::BPR::offset), 2u);
        b.drv.wr_c(gicc::ABPR::offset, 0);
        EXPECT_EQ(b.drv.rd_c(gicc::ABPR::offset), 3u);
        b.drv.wr_c(gicc::BPR::offset, 7);
        EXPECT_EQ(b.drv.rd_c(gicc::BPR::offset), 7u);
    });
}

// IHI 0048B 4.4.3 (priority grouping table): BPR = 2 compares group priority
// bits [7:3], BPR = 4 bits [7:5]; preemption needs a higher group priority
// than the running one (3.3).
TEST(Gic400Registers, BinaryPointDecidesPreemption) {
    run_gic([](GicBench& b) {
        for (unsigned id : {spi, spi + 1}) {
            b.drv.enable(id);
            b.drv.target_cpu0(id);
        }
        b.drv.priority(spi, 0x50);
        b.drv.priority(spi + 1, 0x48);
        b.gic.set_input(spi, true);
        EXPECT_EQ(b.drv.iar(), spi);
        b.drv.wr_c(gicc::BPR::offset, 4);
        b.gic.set_input(spi + 1, true);
        EXPECT_FALSE(b.irq) << "0x48 and 0x50 share group priority 0x40 at BPR 4";
        EXPECT_EQ(b.drv.iar(), Gic400::spurious);
        b.drv.wr_c(gicc::BPR::offset, 2);
        EXPECT_TRUE(b.irq) << "at BPR 2 group priorities 0x48 < 0x50";
        EXPECT_EQ(b.drv.iar(), spi + 1);
        EXPECT_EQ(b.drv.rd_c(gicc::RPR::offset), 0x48u);
        EXPECT_EQ(b.drv.rd_c(gicc::APR0::offset), (1u << (0x48 >> 3)) | (1u << (0x50 >> 3))) << "4.4.12";
    });
}

// IHI 0048B 3.4 and 4.4.1 / 4.4.4 / 4.4.9 (Secure view): Group 1 is forwarded
// and signalled only with EnableGrp1 set; with AckCtl = 0 a Secure IAR read
// returns 1022 for it and AIAR acknowledges it; FIQEn sends Group 0 to nFIQ.
TEST(Gic400Registers, InterruptGroupsAckCtlAndFiq) {
    run_gic([](GicBench& b) {
        b.drv.enable(spi);
        b.drv.target_cpu0(spi);
        b.drv.priority(spi, 0x80);
        b.drv.wr_d(word_of(gicd::IGROUPR::offset, spi), bit_of(spi));  // Group 1
        b.drv.wr_c(gicc::CTLR::offset, gicc::CTLR::ENABLEGRP0::mask);
        b.gic.set_input(spi, true);
        EXPECT_FALSE(b.irq) << "Group 1 disabled at the CPU interface";
        b.drv.wr_c(gicc::CTLR::offset, gicc::CTLR::ENABLEGRP0::mask | gicc::CTLR::ENABLEGRP1::mask);
        EXPECT_TRUE(b.irq);
        EXPECT_FALSE(b.fiq) << "Group 1 is always IRQ";
        EXPECT_EQ(b.drv.rd_c(gicc::HPPIR::offset), Gic400::group1_only);
        EXPECT_EQ(b.drv.rd_c(gicc::AHPPIR::offset), spi);
        EXPECT_EQ(b.drv.iar(), Gic400::group1_only) << "AckCtl = 0: not acknowledged";
        EXPECT_TRUE(b.irq);
        EXPECT_EQ(b.drv.rd_c(gicc::AIAR::offset) & 0x3FF, spi);
        EXPECT_FALSE(b.irq);
        b.gic.set_input(spi, false);
        b.drv.wr_c(gicc::AEOIR::offset, spi);
        EXPECT_EQ(b.drv.rd_d(word_of(gicd::ISACTIVER::offset, spi)) & bit_of(spi), 0u);

        b.drv.wr_d(gicd::CTLR::offset, gicd::CTLR::ENABLEGRP0::mask);
        b.gic.set_input(spi, true);
        EXPECT_FALSE(b.irq) << "the distributor does not forward Group 1";
        b.drv.wr_d(gicd::CTLR::offset, 3);
        b.drv.wr_c(gicc::CTLR::offset, 3 | gicc::CTLR::ACKCTL::mask);
        EXPECT_EQ(b.drv.iar(), spi) << "AckCtl = 1: IAR acknowledges Group 1 too";
        b.gic.set_input(spi, false);
        b.drv.eoi(spi);

        b.drv.wr_d(word_of(gicd::IGROUPR::offset, spi), 0);  // back to Group 0
        b.drv.wr_c(gicc::CTLR::offset, 3 | gicc::CTLR::FIQEN::mask);
        b.gic.set_input(spi, true);
        EXPECT_TRUE(b.fiq);
        EXPECT_FALSE(b.irq);
        EXPECT_EQ(b.drv.rd_c(gicc::AIAR::offset) & 0x3FF, Gic400::spurious) << "AIAR does not take Group 0";
    });
}

// IHI 0048B 4.3.7 / 4.3.16 / 4.3.17 / 4.3.15: SGI pending state is set and
// cleared through SPENDSGIR / CPENDSGIR (byte per SGI, bit per source CPU),
// not ISPENDR; a Secure SGIR write forwards only if NSATT matches the SGI's group.
TEST(Gic400Registers, SgiPendingRegistersAndNsatt) {
    run_gic([](GicBench& b) {
        b.drv.wr_d(gicd::ISPENDR::offset, 1u << 3);
        EXPECT_EQ(b.drv.rd_d(gicd::ISPENDR::offset) & 0xFFFF, 0u) << "SGI bits of ISPENDR0 are read-only";
        b.drv.wr_d(gicd::SPENDSGIR::offset + 3, 0x01, 1);  // SGI 3 from CPU 0
        EXPECT_EQ(b.drv.rd_d(gicd::SPENDSGIR::offset), 0x01000000u);
        EXPECT_EQ(b.drv.rd_d(gicd::ISPENDR::offset) & 0xFFFF, 1u << 3);
        b.drv.wr_d(gicd::CPENDSGIR::offset, 0x01000000);
        EXPECT_EQ(b.drv.rd_d(gicd::ISPENDR::offset) & 0xFFFF, 0u);
        b.drv.wr_d(gicd::SGIR::offset, (2u << 24) | gicd::SGIR::NSATT::mask | 5);
        EXPECT_EQ(b.drv.rd_d(gicd::ISPENDR::offset) & 0xFFFF, 0u) << "SGI 5 is Group 0, NSATT = 1 names Group 1";
        b.drv.wr_d(gicd::SGIR::offset, (0u << 24) | (1u << 16) | 5);
        EXPECT_EQ(b.drv.rd_d(gicd::SPENDSGIR::offset + 4), 0x00000100u) << "filter 0, target list CPU 0";
        EXPECT_EQ(b.drv.iar(), 5u);
    });
}

// IHI 0048B 4.4.1 EOImodeS and 4.4.15 GICC_DIR: with EOImodeS = 1 an EOIR write
// only drops the running priority, the ID stays active until DIR deactivates it.
TEST(Gic400Registers, SplitPriorityDropAndDeactivation) {
    run_gic([](GicBench& b) {
        b.drv.enable(timer_ppi);
        b.drv.priority(timer_ppi, 0xA0);
        b.drv.wr_c(gicc::CTLR::offset, 3 | gicc::CTLR::EOIMODES::mask);
        b.gic.set_input(timer_ppi, true);
        EXPECT_EQ(b.drv.iar(), timer_ppi);
        b.gic.set_input(timer_ppi, false);
        b.drv.eoi(timer_ppi);
        EXPECT_EQ(b.drv.rd_c(gicc::RPR::offset), 0xFFu) << "priority dropped";
        EXPECT_EQ(b.drv.rd_d(gicd::ISACTIVER::offset) & bit_of(timer_ppi), bit_of(timer_ppi)) << "still active";
        b.gic.set_input(timer_ppi, true);
        EXPECT_FALSE(b.irq) << "active: not signalled again";
        b.drv.wr_c(gicc::DIR::offset, timer_ppi);
        EXPECT_EQ(b.drv.rd_d(gicd::ISACTIVER::offset) & bit_of(timer_ppi), 0u);
        EXPECT_TRUE(b.irq) << "the level input is still asserted";
    });
}

// DDI 0471B ch. 3: GICD_PPISR bits [15:9] show the PPI 25..31 inputs, GICD_SPISRn the SPIs.
TEST(Gic400Registers, PpiAndSpiStatus) {
    run_gic([](GicBench& b) {
        b.gic.set_input(timer_ppi, true);
        b.gic.set_input(spi, true);
        EXPECT_EQ(b.drv.rd_d(gicd::PPISR::offset), 1u << (9 + timer_ppi - 25));
        EXPECT_EQ(b.drv.rd_d(gicd::SPISR::offset + 4 * (spi / 32 - 1)), bit_of(spi));
    });
}

}  // namespace
}  // namespace stereovp
