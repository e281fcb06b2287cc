/*
 * Two AXI DMA engines (dma0 on one HP port, dma1 on another, both into the
 * one DDR), each looped back MM2S -> S2MM, run at the same time. Transfers
 * are chained from the S2MM interrupt so both engines stay busy; each
 * engine's completion time is taken in its interrupt handler. Prints each
 * engine's achieved copy bandwidth (bytes copied per second; the DDR sees
 * twice that: one read and one write) measured with the generic timer.
 * Each engine copies the config's buffer <engine>_src to <engine>_dst.
 * Arguments (sw/README.md): --bytes N per transfer (whole words, at most the
 * buffers), --repeat N transfers per engine. Exit 0 if all transfers
 * completed and the last copy of each engine matches, 1 if not,
 * BSP_EXIT_USAGE (2) for bad arguments.
 */
#include <inttypes.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>

#include "bsp/board.h"
#include "bsp/bsp.h"
#include "drivers/axidma/axidma.h"
#include "drivers/gic/gic.h"
#include "drivers/timer/timer.h"
#include "lib/options.h"
#include "soc.h"

#define NUM_ENGINES 2u
#define MAX_REPEAT 100000u
#define MIN2(a, b) ((a) < (b) ? (a) : (b))
#define SMALLEST_BUFFER                                                           \
    MIN2(MIN2(SOC_BUFFER_DMA0_SRC_SIZE, SOC_BUFFER_DMA0_DST_SIZE),              \
         MIN2(SOC_BUFFER_DMA1_SRC_SIZE, SOC_BUFFER_DMA1_DST_SIZE))

static struct {
    uint64_t bytes, repeat;
} run = {4194304u, 4u};

static const option_t options[] = {
    {"--bytes", &run.bytes, 4, SMALLEST_BUFFER, "bytes per transfer and engine, whole 32-bit words"},
    {"--repeat", &run.repeat, 1, MAX_REPEAT, "transfers per engine"},
};

struct engine {
    const char *name;
    uintptr_t base;
    unsigned length_width;
    unsigned irq_mm2s, irq_s2mm;
    axidma_t dma;
    uint32_t *src, *dst;
    volatile uint32_t completed;  /* transfers whose S2MM finished */
    volatile uint32_t errors;
    volatile bool finished;
    uint64_t start_ticks;
    volatile uint64_t end_ticks;
};

static struct engine engines[NUM_ENGINES] = {
    {.name = "dma0", .base = SOC_DMA0_BASE, .length_width = SOC_DMA0_LENGTH_WIDTH,
     .irq_mm2s = SOC_DMA0_IRQ_MM2S, .irq_s2mm = SOC_DMA0_IRQ_S2MM,
     .src = (uint32_t *)(uintptr_t)SOC_BUFFER_DMA0_SRC_BASE, .dst = (uint32_t *)(uintptr_t)SOC_BUFFER_DMA0_DST_BASE},
    {.name = "dma1", .base = SOC_DMA1_BASE, .length_width = SOC_DMA1_LENGTH_WIDTH,
     .irq_mm2s = SOC_DMA1_IRQ_MM2S, .irq_s2mm = SOC_DMA1_IRQ_S2MM,
     .src = (uint32_t *)(uintptr_t)SOC_BUFFER_DMA1_SRC_BASE, .dst = (uint32_t *)(uintptr_t)SOC_BUFFER_DMA1_DST_BASE},
};

static uint32_t pattern(uint32_t index, uint32_t seed)
{
    return (index * 0x9E3779B1u) ^ (seed * 0x85EBCA6Bu) ^ 0x5BD1E995u;
}

static int start_transfer(struct engine *e)
{
    int rc = axidma_simple_transfer(&e->dma, (uintptr_t)e->dst, (uint32_t)run.bytes, AXIDMA_S2MM);
    if (rc == AXIDMA_OK)
        rc = axidma_simple_transfer(&e->dma, (uintptr_t)e->src, (uint32_t)run.bytes, AXIDMA_MM2S);
    return rc;
}

static void finish(struct engine *e)
{
    e->end_ticks = timer_ticks();
    e->finished = true;
}

static void mm2s_handler(unsigned irq, void *context)
{
    (void)irq;
    struct engine *e = context;
    uint32_t pending = axidma_irq_pending(&e->dma, AXIDMA_MM2S);
    axidma_irq_ack(&e->dma, pending, AXIDMA_MM2S);
    if (pending & AXIDMA_IRQ_ERROR) {
        e->errors |= axidma_errors(&e->dma, AXIDMA_MM2S) | AXIDMA_ERROR_INTERNAL;
        finish(e);
    }
}

static void s2mm_handler(unsigned irq, void *context)
{
    (void)irq;
    struct engine *e = context;
    uint32_t pending = axidma_irq_pending(&e->dma, AXIDMA_S2MM);
    axidma_irq_ack(&e->dma, pending, AXIDMA_S2MM);
    if (pending & AXIDMA_IRQ_ERROR) {
        e->errors |= axidma_errors(&e->dma, AXIDMA_S2MM) | AXIDMA_ERROR_INTERNAL;
        finish(e);
        return;
    }
    if (!(pending & AXIDMA_IRQ_IOC) || e->finished)
        return;
    if (++e->completed == run.repeat) {
        finish(e);
    } else if (axidma_busy(&e->dma, AXIDMA_MM2S) || start_transfer(e) != AXIDMA_OK) {
        e->errors |= AXIDMA_ERROR_INTERNAL;  /* MM2S should be done once S2MM has it all */
        finish(e);
    }
}

static int setup(struct engine *e)
{
    if (axidma_init(&e->dma, e->base, e->length_width) != AXIDMA_OK || run.bytes > e->dma.max_length) {
        printf("dma_contention: %s: reset failed or transfer too long\n", e->name);
        return -1;
    }
    uint32_t seed = (uint32_t)(e - engines) + 1u;
    for (uint32_t i = 0; i < run.bytes / sizeof(uint32_t); i++) {
        e->src[i] = pattern(i, seed);
        e->dst[i] = 0;
    }
    gic_connect(e->irq_mm2s, mm2s_handler, e);
    gic_connect(e->irq_s2mm, s2mm_handler, e);
    gic_enable(e->irq_mm2s);
    gic_enable(e->irq_s2mm);
    axidma_irq_enable(&e->dma, AXIDMA_IRQ_ERROR, AXIDMA_MM2S);
    axidma_irq_enable(&e->dma, AXIDMA_IRQ_IOC | AXIDMA_IRQ_ERROR, AXIDMA_S2MM);
    return 0;
}

static bool all_finished(void)
{
    for (unsigned i = 0; i < NUM_ENGINES; i++)
        if (!engines[i].finished)
            return false;
    return true;
}

static int report(const struct engine *e)
{
    uint32_t seed = (uint32_t)(e - engines) + 1u;
    uint32_t bad = 0;
    for (uint32_t i = 0; i < run.bytes / sizeof(uint32_t); i++)
        bad += e->dst[i] != pattern(i, seed);
    uint64_t bytes = run.bytes * e->completed;
    uint64_t ns = timer_ticks_to_ns(e->end_ticks - e->start_ticks);
    uint64_t mb_x10 = ns ? bytes * 10000u / ns : 0;
    printf("dma_contention: %s: %" PRIu32 " x %" PRIu64 " bytes in %" PRIu64 " us: %" PRIu64 ".%" PRIu64
           " MB/s%s%s\n", e->name, e->completed, run.bytes, ns / 1000u, mb_x10 / 10u,
           mb_x10 % 10u, e->errors ? ", DMA ERROR" : "", bad ? ", DATA MISMATCH" : "");
    return (e->errors || bad || e->completed != run.repeat) ? 1 : 0;
}

int main(int argc, char **argv)
{
    int parsed = options_parse(argc, argv, options, sizeof options / sizeof options[0]);
    if (parsed != 0)
        return parsed > 0 ? 0 : BSP_EXIT_USAGE;
    if (run.bytes % sizeof(uint32_t)) {
        printf("dma_contention: --bytes %" PRIu64 " is not a whole number of 32-bit words\n", run.bytes);
        return BSP_EXIT_USAGE;
    }
    printf("dma_contention: %u engines, %" PRIu64 " x %" PRIu64 " bytes each\n", NUM_ENGINES, run.repeat,
           run.bytes);
    gic_init(BOARD_GIC_DIST_BASE, BOARD_GIC_CPU_BASE);
    for (unsigned i = 0; i < NUM_ENGINES; i++)
        if (setup(&engines[i]) != 0)
            return 1;

    bsp_irq_disable();
    uint64_t start = timer_ticks();
    for (unsigned i = 0; i < NUM_ENGINES; i++) {
        engines[i].start_ticks = start;
        if (start_transfer(&engines[i]) != AXIDMA_OK) {
            printf("dma_contention: %s: could not start\n", engines[i].name);
            return 1;
        }
    }
    while (!all_finished()) {
        bsp_wfi();
        bsp_irq_enable();
        bsp_irq_disable();
    }
    bsp_irq_enable();
    uint64_t end = timer_ticks();

    int failures = 0;
    for (unsigned i = 0; i < NUM_ENGINES; i++)
        failures += report(&engines[i]);
    uint64_t total = run.bytes * run.repeat * NUM_ENGINES;
    uint64_t ns = timer_ticks_to_ns(end - start);
    uint64_t mb_x10 = ns ? total * 10000u / ns : 0;
    printf("dma_contention: combined %" PRIu64 ".%" PRIu64 " MB/s copied (%" PRIu64 " us)\n",
           mb_x10 / 10u, mb_x10 % 10u, ns / 1000u);
    printf("dma_contention: %s\n", failures ? "FAIL" : "PASS");
    return failures ? 1 : 0;
}
