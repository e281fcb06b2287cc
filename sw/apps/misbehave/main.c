/*
 * Firmware that misbehaves on purpose, one way per build (MISBEHAVE_CASE),
 * for tests/integration/test_misbehave.py: each case prints the registers
 * that show the model's documented answer, or ends in the VP's diagnostic.
 *
 *   1 dma_length_zero      MM2S started with LENGTH 0: DMAIntErr, halted
 *   2 dma_length_too_big   LENGTH beyond the length register (2^length_width): DMAIntErr
 *   3 dma_source_mmio      MM2S source in the UART's registers: DMASlvErr
 *   4 dma_source_unmapped  MM2S source where nothing is mapped: DMADecErr
 *   5 dma_restart_busy     LENGTH written again while MM2S runs: ignored
 *   6 every_uart_offset    a pseudo-random word to every UART offset in order:
 *                          the first one without a register stops the run
 *   7 irq_storm            the DMA's IOC interrupt never cleared: taken again
 *                          at once after every ERET, 10000 times, then exit
 *   8 pc_unmapped          a branch to an address where nothing is mapped
 *   9 pc_mmio              a branch into the UART's registers
 *  10 hls_absurd_size      (census config) a block started at 65535 x 65535
 *  11 wfi_forever          WFI with no interrupt enabled anywhere: nothing can wake it
 */
#include <inttypes.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include "bsp/bsp.h"
#include "drivers/mmio.h"
#include "soc.h"

#ifndef MISBEHAVE_CASE
#error "MISBEHAVE_CASE selects the misbehaviour"
#endif

#define UNMAPPED_ADDRESS 0x90000000u

/* Helpers not every case uses. */
#define MAYBE_UNUSED __attribute__((unused))

MAYBE_UNUSED static void jump(uintptr_t address)
{
    ((void (*)(void))address)();
}

#ifdef SOC_DMA0_BASE
#include "drivers/gic/gic.h"

#define DMA SOC_DMA0_BASE
MAYBE_UNUSED static uint8_t source[4096] __attribute__((aligned(64)));
MAYBE_UNUSED static uint8_t destination[4096] __attribute__((aligned(64)));

MAYBE_UNUSED static uint32_t mm2s_status(void) { return mmio_read32(DMA, AXIDMA_MM2S_DMASR_OFFSET); }

MAYBE_UNUSED static void mm2s_start(uint64_t address, uint32_t length, uint32_t control)
{
    mmio_write32(DMA, AXIDMA_MM2S_DMACR_OFFSET, AXIDMA_MM2S_DMACR_RS_MASK | control);
    mmio_write32(DMA, AXIDMA_MM2S_SA_OFFSET, (uint32_t)address);
    mmio_write32(DMA, AXIDMA_MM2S_SA_MSB_OFFSET, (uint32_t)(address >> 32));
    mmio_write32(DMA, AXIDMA_MM2S_LENGTH_OFFSET, length);
}

MAYBE_UNUSED static void s2mm_start(void *buffer, uint32_t length)
{
    mmio_write32(DMA, AXIDMA_S2MM_DMACR_OFFSET, AXIDMA_S2MM_DMACR_RS_MASK);
    mmio_write32(DMA, AXIDMA_S2MM_DA_OFFSET, (uint32_t)(uintptr_t)buffer);
    mmio_write32(DMA, AXIDMA_S2MM_LENGTH_OFFSET, length);
}

/* Polls until MM2S is idle or halted (bounded: the model answers in microseconds). */
MAYBE_UNUSED static uint32_t mm2s_settle(void)
{
    uint32_t sr = mm2s_status();
    for (int i = 0; i < 100000 && !(sr & (AXIDMA_MM2S_DMASR_IDLE_MASK | AXIDMA_MM2S_DMASR_HALTED_MASK)); i++)
        sr = mm2s_status();
    return sr;
}

static volatile unsigned storm_entries;

MAYBE_UNUSED static void storm_handler(unsigned irq, void *context)
{
    (void)irq;
    (void)context;
    /* Deliberately no write-1-to-clear of IOC_Irq: the line stays high. */
    if (++storm_entries == 10000) {
        bsp_console_puts("misbehave: irq_storm: 10000 entries\n");
        exit(0);
    }
}
#endif

int main(void)
{
#if MISBEHAVE_CASE == 1
    mm2s_start((uintptr_t)source, 0, 0);
    printf("misbehave: dma_length_zero: MM2S_DMASR 0x%08" PRIx32 "\n", mm2s_settle());
#elif MISBEHAVE_CASE == 2
    mm2s_start((uintptr_t)source, 1u << SOC_DMA0_LENGTH_WIDTH, 0);
    printf("misbehave: dma_length_too_big: MM2S_DMASR 0x%08" PRIx32 "\n", mm2s_settle());
#elif MISBEHAVE_CASE == 3
    s2mm_start(destination, sizeof destination);
    mm2s_start(SOC_UART0_BASE, 256, 0);
    printf("misbehave: dma_source_mmio: MM2S_DMASR 0x%08" PRIx32 "\n", mm2s_settle());
#elif MISBEHAVE_CASE == 4
    s2mm_start(destination, sizeof destination);
    mm2s_start(UNMAPPED_ADDRESS, 256, 0);
    printf("misbehave: dma_source_unmapped: MM2S_DMASR 0x%08" PRIx32 "\n", mm2s_settle());
#elif MISBEHAVE_CASE == 5
    for (unsigned i = 0; i < sizeof source; i++)
        source[i] = (uint8_t)(i * 7);
    s2mm_start(destination, sizeof destination);
    mm2s_start((uintptr_t)source, sizeof source, 0);
    mmio_write32(DMA, AXIDMA_MM2S_LENGTH_OFFSET, 16);  /* while busy */
    const uint32_t sr = mm2s_settle();
    uint32_t s2mm = mmio_read32(DMA, AXIDMA_S2MM_DMASR_OFFSET);
    for (int i = 0; i < 100000 && !(s2mm & AXIDMA_S2MM_DMASR_IDLE_MASK); i++)
        s2mm = mmio_read32(DMA, AXIDMA_S2MM_DMASR_OFFSET);
    printf("misbehave: dma_restart_busy: MM2S_DMASR 0x%08" PRIx32 " S2MM_LENGTH %" PRIu32 " last byte %u\n", sr,
           mmio_read32(DMA, AXIDMA_S2MM_LENGTH_OFFSET), destination[sizeof destination - 1]);
#elif MISBEHAVE_CASE == 6
    uint32_t lfsr = 0xACE1u;
    fflush(stdout);
    for (uint32_t offset = 0; offset < SOC_UART0_SIZE; offset += 4) {
        lfsr = (lfsr >> 1) ^ (-(lfsr & 1u) & 0xB400u);
        mmio_write32(SOC_UART0_BASE, offset, lfsr);
    }
    printf("misbehave: every_uart_offset: every offset has a register\n");
#elif MISBEHAVE_CASE == 7
    gic_init(SOC_GIC_BASE, SOC_GIC_CPU_INTERFACE_BASE);
    gic_connect(SOC_DMA0_IRQ_MM2S, storm_handler, 0);
    gic_enable(SOC_DMA0_IRQ_MM2S);
    s2mm_start(destination, sizeof destination);
    mm2s_start((uintptr_t)source, 64, AXIDMA_MM2S_DMACR_IOC_IRQEN_MASK);
    bsp_irq_enable();
    for (;;)
        bsp_wfi();
#elif MISBEHAVE_CASE == 8
    jump(UNMAPPED_ADDRESS);
#elif MISBEHAVE_CASE == 9
    jump(SOC_UART0_BASE);
#elif MISBEHAVE_CASE == 11
    for (;;)
        bsp_wfi();
#elif MISBEHAVE_CASE == 10
    mmio_write32(SOC_MEAN_LEFT_BASE, MEAN_WIDTH_OFFSET, 0xFFFF);
    mmio_write32(SOC_MEAN_LEFT_BASE, MEAN_HEIGHT_OFFSET, 0xFFFF);
    mmio_write32(SOC_MEAN_LEFT_BASE, MEAN_CTRL_OFFSET, MEAN_CTRL_AP_START_MASK);
    /* ap_done clears on read: poll until it shows (bounded). */
    uint32_t ctrl = mmio_read32(SOC_MEAN_LEFT_BASE, MEAN_CTRL_OFFSET);
    for (int i = 0; i < 1000 && !(ctrl & MEAN_CTRL_AP_DONE_MASK); i++)
        ctrl = mmio_read32(SOC_MEAN_LEFT_BASE, MEAN_CTRL_OFFSET);
    printf("misbehave: hls_absurd_size: CTRL 0x%08" PRIx32 " then 0x%08" PRIx32 "\n", ctrl,
           mmio_read32(SOC_MEAN_LEFT_BASE, MEAN_CTRL_OFFSET));
#endif
    return 0;
}
