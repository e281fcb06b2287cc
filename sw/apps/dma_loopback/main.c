/*
 * AXI DMA loopback on dma0: MM2S reads the config's buffer `src` into the
 * stream that the config loops back into S2MM, which writes it to buffer
 * `dst`; the firmware checks the copy. Build-time: DMA_LOOPBACK_IRQ 0 polls
 * the status registers (dma_loopback_poll), 1 waits in WFI for the IOC
 * interrupts (dma_loopback_irq). Arguments (sw/README.md):
 *   --bytes N       bytes per transfer (whole words, at most the buffers and the length register)
 *   --repeat N      number of transfers
 *   --verify-all B  1: new pattern and full check for every transfer,
 *                   0: fill once, check after the last (benchmarks)
 * Prints the DMA time of each transfer and the achieved bandwidth; exit 0
 * if every transfer completed without error and the data matched, 1 if not,
 * BSP_EXIT_USAGE (2) for bad arguments.
 */
#include <inttypes.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "bsp/board.h"
#include "bsp/bsp.h"
#include "drivers/axidma/axidma.h"
#include "drivers/gic/gic.h"
#include "drivers/timer/timer.h"
#include "lib/options.h"
#include "soc.h"

#ifndef DMA_LOOPBACK_IRQ
#define DMA_LOOPBACK_IRQ 0
#endif

#define MAX_PRINTED_TRANSFERS 16u
#define MAX_REPEAT 100000u

static struct {
    uint64_t bytes, repeat, verify_all;
} run = {262144u, 4u, 1u};

static const option_t options[] = {
    {"--bytes", &run.bytes, 4, SOC_BUFFER_SRC_SIZE < SOC_BUFFER_DST_SIZE ? SOC_BUFFER_SRC_SIZE : SOC_BUFFER_DST_SIZE,
     "bytes per transfer, whole 32-bit words"},
    {"--repeat", &run.repeat, 1, MAX_REPEAT, "transfers"},
    {"--verify-all", &run.verify_all, 0, 1, "1: new pattern and full check every transfer, 0: check the last"},
};

struct channel_state {
    volatile bool done;
    volatile uint32_t errors;
};

static axidma_t dma;
static struct channel_state channel[2];

static uint32_t pattern(uint32_t index, uint32_t seed)
{
    return (index * 0x9E3779B1u) ^ (seed * 0x85EBCA6Bu) ^ 0x5BD1E995u;
}

static void fill(uint32_t *buffer, uint32_t words, uint32_t seed)
{
    for (uint32_t i = 0; i < words; i++)
        buffer[i] = pattern(i, seed);
}

static uint32_t count_mismatches(const uint32_t *buffer, uint32_t words, uint32_t seed)
{
    uint32_t bad = 0;
    for (uint32_t i = 0; i < words; i++) {
        if (buffer[i] != pattern(i, seed)) {
            if (bad == 0)
                printf("dma_loopback: first mismatch at word %" PRIu32 ": 0x%08" PRIx32 " != 0x%08" PRIx32 "\n",
                       i, buffer[i], pattern(i, seed));
            bad++;
        }
    }
    return bad;
}

#if DMA_LOOPBACK_IRQ
static void dma_irq_handler(unsigned irq, void *context)
{
    (void)irq;
    axidma_dir_t dir = (axidma_dir_t)(uintptr_t)context;
    uint32_t pending = axidma_irq_pending(&dma, dir);
    axidma_irq_ack(&dma, pending, dir);
    if (pending & AXIDMA_IRQ_ERROR)
        channel[dir].errors = axidma_errors(&dma, dir) | AXIDMA_ERROR_INTERNAL;
    if (pending & (AXIDMA_IRQ_IOC | AXIDMA_IRQ_ERROR))
        channel[dir].done = true;
}

static void setup_interrupts(void)
{
    gic_init(BOARD_GIC_DIST_BASE, BOARD_GIC_CPU_BASE);
    gic_connect(SOC_DMA0_IRQ_MM2S, dma_irq_handler, (void *)(uintptr_t)AXIDMA_MM2S);
    gic_connect(SOC_DMA0_IRQ_S2MM, dma_irq_handler, (void *)(uintptr_t)AXIDMA_S2MM);
    gic_enable(SOC_DMA0_IRQ_MM2S);
    gic_enable(SOC_DMA0_IRQ_S2MM);
    axidma_irq_enable(&dma, AXIDMA_IRQ_IOC | AXIDMA_IRQ_ERROR, AXIDMA_MM2S);
    axidma_irq_enable(&dma, AXIDMA_IRQ_IOC | AXIDMA_IRQ_ERROR, AXIDMA_S2MM);
    bsp_irq_enable();
}

static bool any_error(void)
{
    return channel[AXIDMA_MM2S].errors || channel[AXIDMA_S2MM].errors;
}

static void wait_both(void)
{
    bsp_irq_disable();
    while (!(channel[AXIDMA_MM2S].done && channel[AXIDMA_S2MM].done) && !any_error()) {
        bsp_wfi();
        bsp_irq_enable();
        bsp_irq_disable();
    }
    bsp_irq_enable();
}
#else
static void wait_channel(axidma_dir_t dir)
{
    if (axidma_wait(&dma, dir) != AXIDMA_OK)
        channel[dir].errors = axidma_errors(&dma, dir) | AXIDMA_ERROR_INTERNAL;
    axidma_irq_ack(&dma, AXIDMA_IRQ_ALL, dir);
    channel[dir].done = true;
}

static void wait_both(void)
{
    wait_channel(AXIDMA_S2MM);  /* S2MM finishing implies MM2S has finished reading */
    wait_channel(AXIDMA_MM2S);
}
#endif

/* One loopback transfer; returns its DMA time in ticks, or 0 on error. */
static uint64_t transfer(const uint32_t *src, uint32_t *dst)
{
    channel[AXIDMA_MM2S] = (struct channel_state){0};
    channel[AXIDMA_S2MM] = (struct channel_state){0};
    uint64_t start = timer_ticks();
    int rc = axidma_simple_transfer(&dma, (uintptr_t)dst, (uint32_t)run.bytes, AXIDMA_S2MM);
    if (rc == AXIDMA_OK)
        rc = axidma_simple_transfer(&dma, (uintptr_t)src, (uint32_t)run.bytes, AXIDMA_MM2S);
    if (rc != AXIDMA_OK) {
        printf("dma_loopback: could not start a transfer (%d)\n", rc);
        return 0;
    }
    wait_both();
    uint64_t ticks = timer_ticks() - start;
    if (channel[AXIDMA_MM2S].errors || channel[AXIDMA_S2MM].errors) {
        printf("dma_loopback: DMA error, MM2S 0x%" PRIx32 " S2MM 0x%" PRIx32 "\n",
               channel[AXIDMA_MM2S].errors, channel[AXIDMA_S2MM].errors);
        return 0;
    }
    uint32_t received = axidma_s2mm_received(&dma);
    if (received != run.bytes) {
        printf("dma_loopback: S2MM received %" PRIu32 " bytes, expected %" PRIu64 "\n", received, run.bytes);
        return 0;
    }
    return ticks;
}

int main(int argc, char **argv)
{
    int parsed = options_parse(argc, argv, options, sizeof options / sizeof options[0]);
    if (parsed != 0)
        return parsed > 0 ? 0 : BSP_EXIT_USAGE;
    if (run.bytes % sizeof(uint32_t)) {
        printf("dma_loopback: --bytes %" PRIu64 " is not a whole number of 32-bit words\n", run.bytes);
        return BSP_EXIT_USAGE;
    }
    const uint32_t words = (uint32_t)(run.bytes / sizeof(uint32_t));
    uint32_t *src = (uint32_t *)(uintptr_t)SOC_BUFFER_SRC_BASE;
    uint32_t *dst = (uint32_t *)(uintptr_t)SOC_BUFFER_DST_BASE;
    printf("dma_loopback (%s): %" PRIu64 " x %" PRIu64 " bytes on dma0 at 0x%08" PRIx64 ", buffers 0x%08" PRIx64
           " -> 0x%08" PRIx64 "\n", DMA_LOOPBACK_IRQ ? "interrupt" : "polling", run.repeat, run.bytes,
           (uint64_t)SOC_DMA0_BASE, (uint64_t)SOC_BUFFER_SRC_BASE, (uint64_t)SOC_BUFFER_DST_BASE);

    if (axidma_init(&dma, SOC_DMA0_BASE, SOC_DMA0_LENGTH_WIDTH) != AXIDMA_OK) {
        printf("dma_loopback: reset timed out\n");
        return 1;
    }
    if (run.bytes > dma.max_length) {
        printf("dma_loopback: %" PRIu64 " bytes exceed the %" PRIu32 "-byte length register\n", run.bytes,
               dma.max_length);
        return BSP_EXIT_USAGE;
    }
#if DMA_LOOPBACK_IRQ
    setup_interrupts();
#endif

    uint64_t total_ticks = 0;
    uint32_t mismatches = 0;
    fill(src, words, 0);
    for (uint32_t rep = 0; rep < run.repeat; rep++) {
        bool check = run.verify_all || rep + 1 == run.repeat;
        if (run.verify_all) {
            fill(src, words, rep);
            memset(dst, 0, run.bytes);
        }
        uint64_t ticks = transfer(src, dst);
        if (ticks == 0)
            return 1;
        total_ticks += ticks;
        if (rep < MAX_PRINTED_TRANSFERS)
            printf("dma_loopback: transfer %" PRIu32 ": %" PRIu64 " us\n", rep, timer_ticks_to_us(ticks));
        if (check)
            mismatches += count_mismatches(dst, words, run.verify_all ? rep : 0);
    }

    uint64_t total_bytes = run.bytes * run.repeat;
    uint64_t ns = timer_ticks_to_ns(total_ticks);
    uint64_t mb_per_s_x10 = ns ? total_bytes * 10000u / ns : 0;
    printf("dma_loopback: %" PRIu64 " bytes in %" PRIu64 " us: %" PRIu64 ".%" PRIu64 " MB/s\n",
           total_bytes, ns / 1000u, mb_per_s_x10 / 10u, mb_per_s_x10 % 10u);
    printf("dma_loopback: %s\n", mismatches ? "FAIL (data mismatch)" : "PASS");
    return mismatches ? 1 : 0;
}
