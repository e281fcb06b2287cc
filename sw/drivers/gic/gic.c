#include "drivers/gic/gic.h"

#include <stddef.h>

#include "bsp/bsp.h"
#include "drivers/mmio.h"

/* GICv2 architecture: one bit per ID in the set/clear-enable and pending
 * arrays, one byte per ID in IPRIORITYR and ITARGETSR (accessed here as
 * words so a model only needs 32-bit accesses). */
#define IRQS_PER_BIT_WORD 32u
#define IRQS_PER_BYTE_WORD 4u
#define BYTE_LANE_BITS 8u
#define TARGET_CPU0 0x01u

struct gic_vector {
    gic_handler_t handler;
    void *context;
};

static uintptr_t gicd;
static uintptr_t gicc;
static struct gic_vector vectors[GIC_NUM_IRQS];
static unsigned unhandled;

static void bit_word_write(uint32_t array_offset, uint32_t stride, unsigned irq)
{
    mmio_write32(gicd, array_offset + (irq / IRQS_PER_BIT_WORD) * stride, 1u << (irq % IRQS_PER_BIT_WORD));
}

static void byte_field_write(uint32_t array_offset, uint32_t stride, unsigned irq, uint8_t value)
{
    uint32_t offset = array_offset + (irq / IRQS_PER_BYTE_WORD) * stride;
    unsigned shift = (irq % IRQS_PER_BYTE_WORD) * BYTE_LANE_BITS;
    uint32_t word = mmio_read32(gicd, offset);
    word = (word & ~(0xFFu << shift)) | ((uint32_t)value << shift);
    mmio_write32(gicd, offset, word);
}

void gic_init(uintptr_t distributor_base, uintptr_t cpu_interface_base)
{
    gicd = distributor_base;
    gicc = cpu_interface_base;
    unhandled = 0;

    mmio_write32(gicd, GICD_CTLR_OFFSET, 0);
    for (unsigned w = 0; w < GICD_ICENABLER_COUNT; w++) {
        mmio_write32(gicd, GICD_ICENABLER_OFFSET + w * GICD_ICENABLER_STRIDE, UINT32_MAX);
        mmio_write32(gicd, GICD_ICPENDR_OFFSET + w * GICD_ICPENDR_STRIDE, UINT32_MAX);
    }
    for (unsigned irq = 0; irq < GIC_NUM_IRQS; irq++) {
        byte_field_write(GICD_IPRIORITYR_OFFSET, GICD_IPRIORITYR_STRIDE, irq, GIC_PRIORITY_DEFAULT);
        if (irq >= GIC_FIRST_SPI)  /* SGI/PPI targets are read-only */
            byte_field_write(GICD_ITARGETSR_OFFSET, GICD_ITARGETSR_STRIDE, irq, TARGET_CPU0);
        vectors[irq].handler = NULL;
        vectors[irq].context = NULL;
    }
    mmio_write32(gicd, GICD_CTLR_OFFSET, GICD_CTLR_ENABLEGRP0_MASK | GICD_CTLR_ENABLEGRP1_MASK);

    gic_set_priority_mask(GIC_PMR_ALLOW_ALL);
    mmio_write32(gicc, GICC_BPR_OFFSET, 0);
    mmio_write32(gicc, GICC_CTLR_OFFSET, GICC_CTLR_ENABLEGRP0_MASK | GICC_CTLR_ENABLEGRP1_MASK);
}

int gic_connect(unsigned irq, gic_handler_t handler, void *context)
{
    if (irq >= GIC_NUM_IRQS)
        return -1;
    vectors[irq].context = context;
    vectors[irq].handler = handler;
    return 0;
}

void gic_disconnect(unsigned irq)
{
    if (irq < GIC_NUM_IRQS)
        vectors[irq].handler = NULL;
}

void gic_enable(unsigned irq)
{
    if (irq < GIC_NUM_IRQS)
        bit_word_write(GICD_ISENABLER_OFFSET, GICD_ISENABLER_STRIDE, irq);
}

void gic_disable(unsigned irq)
{
    if (irq < GIC_NUM_IRQS)
        bit_word_write(GICD_ICENABLER_OFFSET, GICD_ICENABLER_STRIDE, irq);
}

void gic_set_pending(unsigned irq)
{
    if (irq < GIC_NUM_IRQS)
        bit_word_write(GICD_ISPENDR_OFFSET, GICD_ISPENDR_STRIDE, irq);
}

void gic_clear_pending(unsigned irq)
{
    if (irq < GIC_NUM_IRQS)
        bit_word_write(GICD_ICPENDR_OFFSET, GICD_ICPENDR_STRIDE, irq);
}

void gic_set_priority(unsigned irq, uint8_t priority)
{
    if (irq < GIC_NUM_IRQS)
        byte_field_write(GICD_IPRIORITYR_OFFSET, GICD_IPRIORITYR_STRIDE, irq, priority);
}

void gic_set_priority_mask(uint8_t pmr)
{
    mmio_write32(gicc, GICC_PMR_OFFSET, MMIO_FIELD_PREP(pmr, GICC_PMR_PRIORITY_MASK, GICC_PMR_PRIORITY_SHIFT));
}

unsigned gic_unhandled_count(void)
{
    return unhandled;
}

/* Acknowledge, handle and end every pending interrupt, then return to the
 * interrupted code (called from the IRQ vector with IRQs masked). */
void bsp_irq_dispatch(void)
{
    for (;;) {
        uint32_t iar = mmio_read32(gicc, GICC_IAR_OFFSET);
        unsigned irq = MMIO_FIELD_GET(iar, GICC_IAR_INTID_MASK, GICC_IAR_INTID_SHIFT);
        if (irq >= GIC_FIRST_SPECIAL_ID)
            return;
        if (irq < GIC_NUM_IRQS && vectors[irq].handler != NULL)
            vectors[irq].handler(irq, vectors[irq].context);
        else
            unhandled++;
        mmio_write32(gicc, GICC_EOIR_OFFSET, iar);
    }
}
