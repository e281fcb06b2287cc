#include "drivers/axidma/axidma.h"

#include "drivers/mmio.h"
#include "soc.h"

#define RESET_POLL_LIMIT 1000000u

/* Register offsets and bits of one channel, all from soc.h. */
struct axidma_channel_layout {
    uint32_t dmacr, dmasr, address, address_msb, length, length_mask;
    uint32_t cr_rs, cr_reset, cr_ioc_irqen, cr_dly_irqen, cr_err_irqen;
    uint32_t sr_halted, sr_idle, sr_int_err, sr_slv_err, sr_dec_err;
    uint32_t sr_ioc_irq, sr_dly_irq, sr_err_irq;
};

#define AXIDMA_CHANNEL_LAYOUT(CH, ADDR)                                                   \
    {                                                                                     \
        .dmacr = AXIDMA_##CH##_DMACR_OFFSET, .dmasr = AXIDMA_##CH##_DMASR_OFFSET,         \
        .address = AXIDMA_##CH##_##ADDR##_OFFSET,                                         \
        .address_msb = AXIDMA_##CH##_##ADDR##_MSB_OFFSET,                                 \
        .length = AXIDMA_##CH##_LENGTH_OFFSET, .length_mask = AXIDMA_##CH##_LENGTH_LENGTH_MASK, \
        .cr_rs = AXIDMA_##CH##_DMACR_RS_MASK, .cr_reset = AXIDMA_##CH##_DMACR_RESET_MASK, \
        .cr_ioc_irqen = AXIDMA_##CH##_DMACR_IOC_IRQEN_MASK,                               \
        .cr_dly_irqen = AXIDMA_##CH##_DMACR_DLY_IRQEN_MASK,                               \
        .cr_err_irqen = AXIDMA_##CH##_DMACR_ERR_IRQEN_MASK,                               \
        .sr_halted = AXIDMA_##CH##_DMASR_HALTED_MASK, .sr_idle = AXIDMA_##CH##_DMASR_IDLE_MASK, \
        .sr_int_err = AXIDMA_##CH##_DMASR_DMAINTERR_MASK,                                 \
        .sr_slv_err = AXIDMA_##CH##_DMASR_DMASLVERR_MASK,                                 \
        .sr_dec_err = AXIDMA_##CH##_DMASR_DMADECERR_MASK,                                 \
        .sr_ioc_irq = AXIDMA_##CH##_DMASR_IOC_IRQ_MASK,                                   \
        .sr_dly_irq = AXIDMA_##CH##_DMASR_DLY_IRQ_MASK,                                   \
        .sr_err_irq = AXIDMA_##CH##_DMASR_ERR_IRQ_MASK,                                   \
    }

static const struct axidma_channel_layout channels[2] = {
    [AXIDMA_MM2S] = AXIDMA_CHANNEL_LAYOUT(MM2S, SA),
    [AXIDMA_S2MM] = AXIDMA_CHANNEL_LAYOUT(S2MM, DA),
};

static uint32_t sr_read(const axidma_t *dma, const struct axidma_channel_layout *ch)
{
    return mmio_read32(dma->base, ch->dmasr);
}

static uint32_t sr_error_bits(const struct axidma_channel_layout *ch)
{
    return ch->sr_int_err | ch->sr_slv_err | ch->sr_dec_err;
}

static uint32_t irq_to_cr(const struct axidma_channel_layout *ch, uint32_t mask)
{
    return ((mask & AXIDMA_IRQ_IOC) ? ch->cr_ioc_irqen : 0) |
           ((mask & AXIDMA_IRQ_DELAY) ? ch->cr_dly_irqen : 0) |
           ((mask & AXIDMA_IRQ_ERROR) ? ch->cr_err_irqen : 0);
}

static uint32_t irq_to_sr(const struct axidma_channel_layout *ch, uint32_t mask)
{
    return ((mask & AXIDMA_IRQ_IOC) ? ch->sr_ioc_irq : 0) |
           ((mask & AXIDMA_IRQ_DELAY) ? ch->sr_dly_irq : 0) |
           ((mask & AXIDMA_IRQ_ERROR) ? ch->sr_err_irq : 0);
}

int axidma_init(axidma_t *dma, uintptr_t base, unsigned length_width)
{
    dma->base = base;
    dma->max_length = (uint32_t)((1ull << length_width) - 1) & channels[AXIDMA_MM2S].length_mask;
    return axidma_reset(dma);
}

int axidma_reset(axidma_t *dma)
{
    const struct axidma_channel_layout *mm2s = &channels[AXIDMA_MM2S];
    /* Either channel's Reset bit resets the whole engine (PG021). */
    mmio_write32(dma->base, mm2s->dmacr, mm2s->cr_reset);
    for (uint32_t i = 0; i < RESET_POLL_LIMIT; i++) {
        if ((mmio_read32(dma->base, mm2s->dmacr) & mm2s->cr_reset) == 0)
            return AXIDMA_OK;
    }
    return AXIDMA_ERR_TIMEOUT;
}

int axidma_simple_transfer(axidma_t *dma, uint64_t address, uint32_t length, axidma_dir_t dir)
{
    const struct axidma_channel_layout *ch = &channels[dir];
    if (length == 0 || length > dma->max_length)
        return AXIDMA_ERR_LENGTH;
    uint32_t sr = sr_read(dma, ch);
    if (!(sr & ch->sr_halted) && !(sr & ch->sr_idle))
        return AXIDMA_ERR_BUSY;

    mmio_barrier();  /* buffer contents before the engine reads them */
    mmio_write32(dma->base, ch->address, (uint32_t)address);
    mmio_write32(dma->base, ch->address_msb, (uint32_t)(address >> 32));
    mmio_write32(dma->base, ch->dmacr, mmio_read32(dma->base, ch->dmacr) | ch->cr_rs);
    mmio_write32(dma->base, ch->length, length & ch->length_mask);
    return AXIDMA_OK;
}

bool axidma_busy(const axidma_t *dma, axidma_dir_t dir)
{
    const struct axidma_channel_layout *ch = &channels[dir];
    uint32_t sr = sr_read(dma, ch);
    return !(sr & ch->sr_halted) && !(sr & ch->sr_idle) && !(sr & sr_error_bits(ch));
}

int axidma_wait(const axidma_t *dma, axidma_dir_t dir)
{
    const struct axidma_channel_layout *ch = &channels[dir];
    for (;;) {
        uint32_t sr = sr_read(dma, ch);
        if (sr & sr_error_bits(ch))
            return AXIDMA_ERR_DMA;
        if (sr & ch->sr_idle)
            return AXIDMA_OK;
    }
}

uint32_t axidma_errors(const axidma_t *dma, axidma_dir_t dir)
{
    const struct axidma_channel_layout *ch = &channels[dir];
    uint32_t sr = sr_read(dma, ch);
    return ((sr & ch->sr_int_err) ? AXIDMA_ERROR_INTERNAL : 0) |
           ((sr & ch->sr_slv_err) ? AXIDMA_ERROR_SLAVE : 0) |
           ((sr & ch->sr_dec_err) ? AXIDMA_ERROR_DECODE : 0);
}

uint32_t axidma_s2mm_received(const axidma_t *dma)
{
    const struct axidma_channel_layout *ch = &channels[AXIDMA_S2MM];
    return mmio_read32(dma->base, ch->length) & ch->length_mask;
}

void axidma_irq_enable(const axidma_t *dma, uint32_t irq_mask, axidma_dir_t dir)
{
    const struct axidma_channel_layout *ch = &channels[dir];
    mmio_write32(dma->base, ch->dmacr, mmio_read32(dma->base, ch->dmacr) | irq_to_cr(ch, irq_mask));
}

void axidma_irq_disable(const axidma_t *dma, uint32_t irq_mask, axidma_dir_t dir)
{
    const struct axidma_channel_layout *ch = &channels[dir];
    mmio_write32(dma->base, ch->dmacr, mmio_read32(dma->base, ch->dmacr) & ~irq_to_cr(ch, irq_mask));
}

uint32_t axidma_irq_pending(const axidma_t *dma, axidma_dir_t dir)
{
    const struct axidma_channel_layout *ch = &channels[dir];
    uint32_t sr = sr_read(dma, ch);
    return ((sr & ch->sr_ioc_irq) ? AXIDMA_IRQ_IOC : 0) |
           ((sr & ch->sr_dly_irq) ? AXIDMA_IRQ_DELAY : 0) |
           ((sr & ch->sr_err_irq) ? AXIDMA_IRQ_ERROR : 0);
}

void axidma_irq_ack(const axidma_t *dma, uint32_t irq_mask, axidma_dir_t dir)
{
    const struct axidma_channel_layout *ch = &channels[dir];
    mmio_write32(dma->base, ch->dmasr, irq_to_sr(ch, irq_mask));  /* write 1 to clear */
}
