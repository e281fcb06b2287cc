#include "drivers/hls/hls.h"

#include "drivers/mmio.h"

static uint32_t irq_to_bits(const hls_ctrl_layout_t *l, uint32_t mask)
{
    return ((mask & HLS_IRQ_DONE) ? l->irq_done : 0) | ((mask & HLS_IRQ_READY) ? l->irq_ready : 0);
}

void hls_init(hls_block_t *block, uintptr_t base, const hls_ctrl_layout_t *layout)
{
    block->base = base;
    block->layout = layout;
}

void hls_write(const hls_block_t *block, uint32_t offset, uint32_t value)
{
    mmio_write32(block->base, offset, value);
}

uint32_t hls_read(const hls_block_t *block, uint32_t offset)
{
    return mmio_read32(block->base, offset);
}

void hls_start(const hls_block_t *block)
{
    const hls_ctrl_layout_t *l = block->layout;
    uint32_t ctrl = mmio_read32(block->base, l->ctrl) & l->auto_restart;
    mmio_write32(block->base, l->ctrl, ctrl | l->ap_start);
}

void hls_set_auto_restart(const hls_block_t *block, bool enable)
{
    const hls_ctrl_layout_t *l = block->layout;
    mmio_write32(block->base, l->ctrl, enable ? l->auto_restart : 0);
}

bool hls_is_done(const hls_block_t *block)
{
    return (mmio_read32(block->base, block->layout->ctrl) & block->layout->ap_done) != 0;
}

bool hls_is_idle(const hls_block_t *block)
{
    return (mmio_read32(block->base, block->layout->ctrl) & block->layout->ap_idle) != 0;
}

bool hls_is_ready(const hls_block_t *block)
{
    return (mmio_read32(block->base, block->layout->ctrl) & block->layout->ap_ready) != 0;
}

uint32_t hls_wait_done(const hls_block_t *block)
{
    const hls_ctrl_layout_t *l = block->layout;
    uint32_t ctrl;
    do {
        ctrl = mmio_read32(block->base, l->ctrl);
    } while (!(ctrl & l->ap_done) && !((ctrl & l->ap_idle) && !(ctrl & l->ap_start)));
    return ctrl;
}

void hls_irq_enable(const hls_block_t *block, uint32_t irq_mask)
{
    const hls_ctrl_layout_t *l = block->layout;
    mmio_write32(block->base, l->ier, mmio_read32(block->base, l->ier) | irq_to_bits(l, irq_mask));
    mmio_write32(block->base, l->gie, l->gie_enable);
}

void hls_irq_disable(const hls_block_t *block, uint32_t irq_mask)
{
    const hls_ctrl_layout_t *l = block->layout;
    uint32_t ier = mmio_read32(block->base, l->ier) & ~irq_to_bits(l, irq_mask);
    mmio_write32(block->base, l->ier, ier);
    if (ier == 0)
        mmio_write32(block->base, l->gie, 0);
}

uint32_t hls_irq_pending(const hls_block_t *block)
{
    const hls_ctrl_layout_t *l = block->layout;
    uint32_t isr = mmio_read32(block->base, l->isr);
    return ((isr & l->irq_done) ? HLS_IRQ_DONE : 0) | ((isr & l->irq_ready) ? HLS_IRQ_READY : 0);
}

void hls_irq_ack(const hls_block_t *block, uint32_t irq_mask)
{
    const hls_ctrl_layout_t *l = block->layout;
    /* Toggle-on-write: only toggle bits that are set, so an ack never sets one. */
    uint32_t set = mmio_read32(block->base, l->isr) & irq_to_bits(l, irq_mask);
    if (set)
        mmio_write32(block->base, l->isr, set);
}
