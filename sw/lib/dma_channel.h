/*
 * A DMA channel an application waits on in WFI: the driver handle and
 * direction, its GIC interrupt, and what its interrupt handler found. The
 * census/ADSW pipeline driver and xf_stereo share it.
 */
#ifndef STEREOVP_LIB_DMA_CHANNEL_H
#define STEREOVP_LIB_DMA_CHANNEL_H

#include <stdbool.h>
#include <stdint.h>

#include "drivers/axidma/axidma.h"

struct dma_channel {
    const char *name;
    axidma_t *dma;
    axidma_dir_t dir;
    unsigned irq;
    volatile bool busy;             /* set by the application at start, cleared at IOC or error */
    volatile uint32_t errors;       /* axidma_errors() | AXIDMA_ERROR_INTERNAL after an error interrupt */
    volatile uint64_t done_ticks;   /* timer_ticks() when the channel finished */
};

/* The channel's interrupt handler, for gic_connect(ch->irq, dma_channel_irq, ch). */
void dma_channel_irq(unsigned irq, void *context);

#endif
