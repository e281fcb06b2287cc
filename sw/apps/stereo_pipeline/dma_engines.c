#include "apps/stereo_pipeline/dma_engines.h"

#include <stddef.h>

#include "drivers/gic/gic.h"

/* Two inputs and an output: at most three engines. */
#define MAX_ENGINES 3u

static axidma_t engines[MAX_ENGINES];
static unsigned num_engines;

axidma_t *pipe_dma_engine(uintptr_t base, unsigned length_width)
{
    for (unsigned i = 0; i < num_engines; i++)
        if (engines[i].base == base)
            return &engines[i];
    if (num_engines == MAX_ENGINES || axidma_init(&engines[num_engines], base, length_width) != AXIDMA_OK)
        return NULL;
    return &engines[num_engines++];
}

int pipe_dma_channel_setup(struct dma_channel *ch, uintptr_t base, unsigned length_width, uint32_t frame_bytes)
{
    ch->dma = pipe_dma_engine(base, length_width);
    if (ch->dma == NULL || frame_bytes > ch->dma->max_length)
        return -1;
    gic_connect(ch->irq, dma_channel_irq, ch);
    gic_enable(ch->irq);
    axidma_irq_enable(ch->dma, AXIDMA_IRQ_IOC | AXIDMA_IRQ_ERROR, ch->dir);
    return 0;
}
