/*
 * Two AXI DMA engines (dma0 on one HP port, dma1 on another, both into the
 * one DDR), each looped back MM2S -> S2MM, run at the same time. Transfers
 * are chained from the S2MM interrupt so both engines stay busy; each
 * engine's completion time is taken in its interrupt handler. Prints each
 * engine's achieved copy bandwidth (bytes copied per second; the DDR sees
 * twice that: one read and one write) measured with the generic timer.
 * Build-time: DMA_CONTENTION_BYTES per transfer, DMA_CONTENTION_REPEAT
 * transfers per engine. Exit 0 if all transfers completed and the last
 * copy of each engine matches.
 */
#include <inttypes.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include "bsp/board.h"
#include "bsp/bsp.h"
#include "drivers/axidma/axidma.h"
#include "drivers/gic/gic.h"
#include "drivers/timer/timer.h"
#include "soc.h"

#ifndef DMA_CONTENTION_BYTES
#define DMA_CONTENTION_BYTES 4194304u
#endif
#ifndef DMA_CONTENTION_REPEAT
#define DMA_CONTENTION_REPEAT 4u
#endif

#define BUFFER_ALIGN 64u
#define NUM_ENGINES 2u

_Static_assert(DMA_CONTENTION_BYTES % sizeof(uint32_t) == 0, "transfer size must be whole words");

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
     .irq_mm2s = SOC_DMA0_IRQ_MM2S, .irq_s2mm = SOC_DMA0_IRQ_S2MM},
    {.name = "dma1", .base = SOC_DMA1_BASE, .length_width = SOC_DMA1_LENGTH_WIDTH,
     .irq_mm2s = SOC_DMA1_IRQ_MM2S, .irq_s2mm = SOC_DMA1_IRQ_S2MM},
};

static uint32_t pattern(uint32_t index, uint32_t seed)
{
    return (index * 0x9E3779B1u) ^ (seed * 0x85EBCA6Bu) ^ 0x5BD1E995u;
}

static int start_transfer(struct engine *e)
{
    int rc = axidma_simple_transfer(&e->dma, (uintptr_t)e->dst, DMA_CONTENTION_BYTES, AXIDMA_S2MM);
    if (rc == AXIDMA_OK)
        rc = axidma_simple_transfer(&e->dma, (uintptr_t)e->src, DMA_CONTENTION_BYTES, AXIDMA_MM2S);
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
    if (++e->completed == DMA_CONTENTION_REPEAT) {
        finish(e);
    } else if (axidma_busy(&e->dma, AXIDMA_MM2S) || start_transfer(e) != AXIDMA_OK) {
        e->errors |= AXIDMA_ERROR_INTERNAL;  /* MM2S should be done once S2MM has it all */
        finish(e);
    }
}

static int setup(struct engine *e)
{
    if (axidma_init(&e->dma, e->base, e->length_width) != AXIDMA_OK || DMA_CONTENTION_BYTES > e->dma.max_length) {
        printf("dma_contention: %s: reset failed or transfer too long\n", e->name);
        return -1;
    }
    e->src = aligned_alloc(BUFFER_ALIGN, DMA_CONTENTION_BYTES);
    e->dst = aligned_alloc(BUFFER_ALIGN, DMA_CONTENTION_BYTES);
    if (!e->src || !e->dst) {
        printf("dma_contention: %s: out of memory\n", e->name);
        return -1;
    }
    uint32_t seed = (uint32_t)(e - engines) + 1u;
    for (uint32_t i = 0; i < DMA_CONTENTION_BYTES / sizeof(uint32_t); i++) {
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
    for (uint32_t i = 0; i < DMA_CONTENTION_BYTES / sizeof(uint32_t); i++)
        bad += e->dst[i] != pattern(i, seed);
    uint64_t bytes = (uint64_t)DMA_CONTENTION_BYTES * e->completed;
    uint64_t ns = timer_ticks_to_ns(e->end_ticks - e->start_ticks);
    uint64_t mb_x10 = ns ? bytes * 10000u / ns : 0;
    printf("dma_contention: %s: %" PRIu32 " x %u bytes in %" PRIu64 " us: %" PRIu64 ".%" PRIu64
           " MB/s%s%s\n", e->name, e->completed, DMA_CONTENTION_BYTES, ns / 1000u, mb_x10 / 10u,
           mb_x10 % 10u, e->errors ? ", DMA ERROR" : "", bad ? ", DATA MISMATCH" : "");
    return (e->errors || bad || e->completed != DMA_CONTENTION_REPEAT) ? 1 : 0;
}

int main(void)
{
    printf("dma_contention: %u engines, %u x %u bytes each\n", NUM_ENGINES, DMA_CONTENTION_REPEAT,
           DMA_CONTENTION_BYTES);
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
    uint64_t total = (uint64_t)DMA_CONTENTION_BYTES * DMA_CONTENTION_REPEAT * NUM_ENGINES;
    uint64_t ns = timer_ticks_to_ns(end - start);
    uint64_t mb_x10 = ns ? total * 10000u / ns : 0;
    printf("dma_contention: combined %" PRIu64 ".%" PRIu64 " MB/s copied (%" PRIu64 " us)\n",
           mb_x10 / 10u, mb_x10 % 10u, ns / 1000u);
    printf("dma_contention: %s\n", failures ? "FAIL" : "PASS");
    return failures ? 1 : 0;
}
