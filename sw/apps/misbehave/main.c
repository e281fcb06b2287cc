/*
 * Firmware that misbehaves on purpose, for tests/integration/test_misbehave.py:
 * `misbehave CASE [--name N ...]`. Each case prints the registers that show
 * the model's documented answer, or ends in the VP's diagnostic. A build has
 * the cases its config can run (misbehave: zu9eg, misbehave_census:
 * census_640x480); an unknown case prints the usage and exits 2.
 *
 *   dma_length_zero      MM2S started with LENGTH 0: no start, no error (PG021 direct mode)
 *   dma_length_too_big   LENGTH 2^length_width: its low bits, 0: no start, no error
 *   dma_source_mmio      MM2S source in the UART's registers: DMASlvErr
 *   dma_source_unmapped  MM2S source where nothing is mapped: DMADecErr
 *   dma_restart_busy     LENGTH written again while MM2S runs: ignored
 *   irq_storm            the DMA's IOC interrupt never cleared: taken again at
 *                        once after every ERET, --entries times, then exit
 *   every_uart_offset    a pseudo-random word to every UART offset in order:
 *                        the first one without a register stops the run
 *   pc_unmapped          a branch to an address where nothing is mapped
 *   pc_mmio              a branch into the UART's registers
 *   wfi_forever          WFI with no interrupt enabled anywhere: nothing can wake it
 *   hls_absurd_size      a block started at --width x --height (default 65535 x 65535)
 *   mmio_load_fault_then_print, mmio_store_fault_then_print, unmapped_store_then_print
 *                        a faulting access and, in the same translated block, a
 *                        '!' to the UART FIFO: the run stops at the access, so
 *                        the '!' never appears
 *   ram_store_then_print the same with a valid store: the '!' appears (the control)
 */
#include <inttypes.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bsp/bsp.h"
#include "drivers/mmio.h"
#include "lib/options.h"
#include "soc.h"

#define UNMAPPED_ADDRESS 0x90000000u

typedef struct {
    const char *name;
    void (*run)(void);
    const option_t *options;
    size_t option_count;
} misbehave_case_t;

static void jump(uintptr_t address)
{
    ((void (*)(void))address)();
}

static void every_uart_offset(void)
{
    uint32_t lfsr = 0xACE1u;
    fflush(stdout);
    for (uint32_t offset = 0; offset < SOC_UART0_SIZE; offset += 4) {
        lfsr = (lfsr >> 1) ^ (-(lfsr & 1u) & 0xB400u);
        mmio_write32(SOC_UART0_BASE, offset, lfsr);
    }
    printf("misbehave: every_uart_offset: every offset has a register\n");
}

/* The last word of the UART window: no register there (the test checks the catalog). */
#define UART_GAP_OFFSET (SOC_UART0_SIZE - 4u)
static uint32_t ram_word;

/* Both accesses in one asm statement, so in one translated block: a stop the
 * first one requests must take effect before the second. */
static void access_then_print(uintptr_t address, int load)
{
    const uintptr_t fifo = SOC_UART0_BASE + UART_FIFO_OFFSET;
    const uint32_t bang = '!';
    fflush(stdout);
    if (load) {
        uint32_t ignored;
        __asm__ volatile("ldr %w0, [%1]\n\tstr %w2, [%3]" : "=&r"(ignored) : "r"(address), "r"(bang), "r"(fifo) : "memory");
    } else {
        __asm__ volatile("str wzr, [%0]\n\tstr %w1, [%2]" : : "r"(address), "r"(bang), "r"(fifo) : "memory");
    }
    printf("\nmisbehave: the access did not stop the run\n");
}

static void mmio_load_fault_then_print(void) { access_then_print(SOC_UART0_BASE + UART_GAP_OFFSET, 1); }
static void mmio_store_fault_then_print(void) { access_then_print(SOC_UART0_BASE + UART_GAP_OFFSET, 0); }
static void unmapped_store_then_print(void) { access_then_print(UNMAPPED_ADDRESS, 0); }
static void ram_store_then_print(void) { access_then_print((uintptr_t)&ram_word, 0); }

static void pc_unmapped(void) { jump(UNMAPPED_ADDRESS); }

static void pc_mmio(void) { jump(SOC_UART0_BASE); }

static void wfi_forever(void)
{
    for (;;)
        bsp_wfi();
}

#ifdef SOC_DMA0_BASE
#include "drivers/gic/gic.h"

#define DMA SOC_DMA0_BASE
static uint8_t source[4096] __attribute__((aligned(64)));
static uint8_t destination[4096] __attribute__((aligned(64)));

static uint32_t mm2s_status(void) { return mmio_read32(DMA, AXIDMA_MM2S_DMASR_OFFSET); }

static void mm2s_start(uint64_t address, uint32_t length, uint32_t control)
{
    mmio_write32(DMA, AXIDMA_MM2S_DMACR_OFFSET, AXIDMA_MM2S_DMACR_RS_MASK | control);
    mmio_write32(DMA, AXIDMA_MM2S_SA_OFFSET, (uint32_t)address);
    mmio_write32(DMA, AXIDMA_MM2S_SA_MSB_OFFSET, (uint32_t)(address >> 32));
    mmio_write32(DMA, AXIDMA_MM2S_LENGTH_OFFSET, length);
}

static void s2mm_start(void *buffer, uint32_t length)
{
    mmio_write32(DMA, AXIDMA_S2MM_DMACR_OFFSET, AXIDMA_S2MM_DMACR_RS_MASK);
    mmio_write32(DMA, AXIDMA_S2MM_DA_OFFSET, (uint32_t)(uintptr_t)buffer);
    mmio_write32(DMA, AXIDMA_S2MM_LENGTH_OFFSET, length);
}

/* Polls until MM2S is idle or halted (bounded: the model answers in microseconds). */
static uint32_t mm2s_settle(void)
{
    uint32_t sr = mm2s_status();
    for (int i = 0; i < 100000 && !(sr & (AXIDMA_MM2S_DMASR_IDLE_MASK | AXIDMA_MM2S_DMASR_HALTED_MASK)); i++)
        sr = mm2s_status();
    return sr;
}

static void dma_length_zero(void)
{
    mm2s_start((uintptr_t)source, 0, 0);
    printf("misbehave: dma_length_zero: MM2S_DMASR 0x%08" PRIx32 "\n", mm2s_settle());
}

static void dma_length_too_big(void)
{
    mm2s_start((uintptr_t)source, 1u << SOC_DMA0_LENGTH_WIDTH, 0);
    printf("misbehave: dma_length_too_big: MM2S_DMASR 0x%08" PRIx32 "\n", mm2s_settle());
}

static void dma_source_mmio(void)
{
    s2mm_start(destination, sizeof destination);
    mm2s_start(SOC_UART0_BASE, 256, 0);
    printf("misbehave: dma_source_mmio: MM2S_DMASR 0x%08" PRIx32 "\n", mm2s_settle());
}

static void dma_source_unmapped(void)
{
    s2mm_start(destination, sizeof destination);
    mm2s_start(UNMAPPED_ADDRESS, 256, 0);
    printf("misbehave: dma_source_unmapped: MM2S_DMASR 0x%08" PRIx32 "\n", mm2s_settle());
}

static void dma_restart_busy(void)
{
    for (unsigned i = 0; i < sizeof source; i++)
        source[i] = (uint8_t)(i * 7);
    s2mm_start(destination, sizeof destination);
    mm2s_start((uintptr_t)source, sizeof source, 0);
    mmio_write32(DMA, AXIDMA_MM2S_LENGTH_OFFSET, 16); /* while busy */
    const uint32_t sr = mm2s_settle();
    uint32_t s2mm = mmio_read32(DMA, AXIDMA_S2MM_DMASR_OFFSET);
    for (int i = 0; i < 100000 && !(s2mm & AXIDMA_S2MM_DMASR_IDLE_MASK); i++)
        s2mm = mmio_read32(DMA, AXIDMA_S2MM_DMASR_OFFSET);
    printf("misbehave: dma_restart_busy: MM2S_DMASR 0x%08" PRIx32 " S2MM_LENGTH %" PRIu32 " last byte %u\n", sr,
           mmio_read32(DMA, AXIDMA_S2MM_LENGTH_OFFSET), destination[sizeof destination - 1]);
}

static uint64_t storm_entries = 10000;
static const option_t storm_options[] = {
    {"--entries", &storm_entries, 1, 1000000, "interrupt entries before the exit"},
};
static volatile uint64_t storm_count;

static void storm_handler(unsigned irq, void *context)
{
    (void)irq;
    (void)context;
    /* Deliberately no write-1-to-clear of IOC_Irq: the line stays high. */
    if (++storm_count == storm_entries) {
        printf("misbehave: irq_storm: %" PRIu64 " entries\n", storm_count);
        exit(0);
    }
}

static void irq_storm(void)
{
    gic_init(SOC_GIC_BASE, SOC_GIC_CPU_INTERFACE_BASE);
    gic_connect(SOC_DMA0_IRQ_MM2S, storm_handler, 0);
    gic_enable(SOC_DMA0_IRQ_MM2S);
    s2mm_start(destination, sizeof destination);
    mm2s_start((uintptr_t)source, 64, AXIDMA_MM2S_DMACR_IOC_IRQEN_MASK);
    bsp_irq_enable();
    wfi_forever();
}
#endif

#ifdef SOC_MEAN_LEFT_BASE
static uint64_t hls_width = 0xFFFF, hls_height = 0xFFFF;
static const option_t hls_options[] = {
    {"--width", &hls_width, 0, 0xFFFF, "WIDTH register of mean_left"},
    {"--height", &hls_height, 0, 0xFFFF, "HEIGHT register of mean_left"},
};

static void hls_absurd_size(void)
{
    mmio_write32(SOC_MEAN_LEFT_BASE, MEAN_WIDTH_OFFSET, (uint32_t)hls_width);
    mmio_write32(SOC_MEAN_LEFT_BASE, MEAN_HEIGHT_OFFSET, (uint32_t)hls_height);
    mmio_write32(SOC_MEAN_LEFT_BASE, MEAN_CTRL_OFFSET, MEAN_CTRL_AP_START_MASK);
    /* ap_done clears on read: poll until it shows (bounded). */
    uint32_t ctrl = mmio_read32(SOC_MEAN_LEFT_BASE, MEAN_CTRL_OFFSET);
    for (int i = 0; i < 1000 && !(ctrl & MEAN_CTRL_AP_DONE_MASK); i++)
        ctrl = mmio_read32(SOC_MEAN_LEFT_BASE, MEAN_CTRL_OFFSET);
    printf("misbehave: hls_absurd_size: CTRL 0x%08" PRIx32 " then 0x%08" PRIx32 "\n", ctrl,
           mmio_read32(SOC_MEAN_LEFT_BASE, MEAN_CTRL_OFFSET));
}
#endif

#define CASE(fn) {#fn, fn, NULL, 0}
#define CASE_WITH_OPTIONS(fn, opts) {#fn, fn, opts, sizeof opts / sizeof opts[0]}

static const misbehave_case_t cases[] = {
#ifdef SOC_DMA0_BASE
    CASE(dma_length_zero),
    CASE(dma_length_too_big),
    CASE(dma_source_mmio),
    CASE(dma_source_unmapped),
    CASE(dma_restart_busy),
    CASE_WITH_OPTIONS(irq_storm, storm_options),
#endif
#ifdef SOC_MEAN_LEFT_BASE
    CASE_WITH_OPTIONS(hls_absurd_size, hls_options),
#endif
    CASE(every_uart_offset),
    CASE(mmio_load_fault_then_print),
    CASE(mmio_store_fault_then_print),
    CASE(unmapped_store_then_print),
    CASE(ram_store_then_print),
    CASE(pc_unmapped),
    CASE(pc_mmio),
    CASE(wfi_forever),
};
#define NUM_CASES (sizeof cases / sizeof cases[0])

static void usage(const char *program)
{
    printf("usage: %s CASE [options of the case]\ncases:", program);
    for (size_t i = 0; i < NUM_CASES; i++)
        printf(" %s", cases[i].name);
    printf("\n");
}

int main(int argc, char **argv)
{
    const misbehave_case_t *c = NULL;
    for (size_t i = 0; argc > 1 && i < NUM_CASES && !c; i++)
        if (strcmp(argv[1], cases[i].name) == 0)
            c = &cases[i];
    if (!c) {
        if (argc > 1)
            printf("misbehave: unknown case '%s'\n", argv[1]);
        usage(argv[0]);
        return BSP_EXIT_USAGE;
    }
    /* The case's own options follow its name; the name stands in for argv[0] in their messages. */
    const int parsed = options_parse(argc - 1, argv + 1, c->options, c->option_count);
    if (parsed != 0)
        return parsed > 0 ? 0 : BSP_EXIT_USAGE;
    c->run();
    return 0;
}
