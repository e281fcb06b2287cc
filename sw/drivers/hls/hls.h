/*
 * Generic driver for Vitis HLS blocks with an ap_ctrl_hs s_axi_control
 * interface (CTRL, GIE, IER, ISR at the start of the window, parameters
 * after). Every block type gets its own register prefix in soc.h; the
 * HLS_CTRL_LAYOUT(P) macro collects the handshake offsets and bits of
 * prefix P so one driver serves them all:
 *
 *     static const hls_ctrl_layout_t census_layout = HLS_CTRL_LAYOUT(CENSUS);
 *     hls_block_t census;
 *     hls_init(&census, SOC_CENSUS_L_BASE, &census_layout);
 *     hls_write(&census, CENSUS_WIDTH_OFFSET, 640);
 *     hls_irq_enable(&census, HLS_IRQ_DONE);
 *     hls_start(&census);
 */
#ifndef STEREOVP_DRIVERS_HLS_H
#define STEREOVP_DRIVERS_HLS_H

#include <stdbool.h>
#include <stdint.h>

typedef struct {
    uint32_t ctrl, gie, ier, isr;                           /* offsets */
    uint32_t ap_start, ap_done, ap_idle, ap_ready, auto_restart;  /* CTRL bits */
    uint32_t gie_enable;                                    /* GIE bit */
    uint32_t irq_done, irq_ready;                           /* IER/ISR bits */
} hls_ctrl_layout_t;

#define HLS_CTRL_LAYOUT(P)                                                             \
    {                                                                                  \
        .ctrl = P##_CTRL_OFFSET, .gie = P##_GIE_OFFSET, .ier = P##_IER_OFFSET,         \
        .isr = P##_ISR_OFFSET, .ap_start = P##_CTRL_AP_START_MASK,                     \
        .ap_done = P##_CTRL_AP_DONE_MASK, .ap_idle = P##_CTRL_AP_IDLE_MASK,            \
        .ap_ready = P##_CTRL_AP_READY_MASK, .auto_restart = P##_CTRL_AUTO_RESTART_MASK, \
        .gie_enable = P##_GIE_ENABLE_MASK, .irq_done = P##_IER_AP_DONE_MASK,           \
        .irq_ready = P##_IER_AP_READY_MASK,                                            \
    }

/* Interrupt sources (driver-level mask, mapped onto IER/ISR). */
#define HLS_IRQ_DONE (1u << 0)
#define HLS_IRQ_READY (1u << 1)

typedef struct {
    uintptr_t base;
    const hls_ctrl_layout_t *layout;
} hls_block_t;

void hls_init(hls_block_t *block, uintptr_t base, const hls_ctrl_layout_t *layout);

/* Parameter registers (offsets from soc.h, e.g. CENSUS_WIDTH_OFFSET). */
void hls_write(const hls_block_t *block, uint32_t offset, uint32_t value);
uint32_t hls_read(const hls_block_t *block, uint32_t offset);

/* ap_start (one frame); with auto restart the block keeps starting itself. */
void hls_start(const hls_block_t *block);
void hls_set_auto_restart(const hls_block_t *block, bool enable);

/* CTRL status. Note: ap_done is clear-on-read, so hls_is_done consumes it. */
bool hls_is_done(const hls_block_t *block);
bool hls_is_idle(const hls_block_t *block);
bool hls_is_ready(const hls_block_t *block);

/* Poll CTRL until ap_done (or ap_idle after a start); returns CTRL's last value. */
uint32_t hls_wait_done(const hls_block_t *block);

/* Interrupts: IER bits plus the global enable; ISR bits toggle on write 1. */
void hls_irq_enable(const hls_block_t *block, uint32_t irq_mask);
void hls_irq_disable(const hls_block_t *block, uint32_t irq_mask);
uint32_t hls_irq_pending(const hls_block_t *block);
void hls_irq_ack(const hls_block_t *block, uint32_t irq_mask);

#endif
