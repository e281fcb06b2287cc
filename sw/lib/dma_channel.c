#include "lib/dma_channel.h"

#include "drivers/timer/timer.h"

void dma_channel_irq(unsigned irq, void *context)
{
    (void)irq;
    struct dma_channel *ch = context;
    uint32_t pending = axidma_irq_pending(ch->dma, ch->dir);
    axidma_irq_ack(ch->dma, pending, ch->dir);
    if (pending & AXIDMA_IRQ_ERROR)
        ch->errors = axidma_errors(ch->dma, ch->dir) | AXIDMA_ERROR_INTERNAL;
    if (pending & (AXIDMA_IRQ_IOC | AXIDMA_IRQ_ERROR)) {
        ch->done_ticks = timer_ticks();
        ch->busy = false;
    }
}
