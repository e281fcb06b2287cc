/*
 * Xilinx AXI DMA (PG021) in direct register ("simple") mode, in the spirit
 * of XAxiDma's simple-transfer API: reset, one transfer per direction,
 * busy, interrupt enable / pending / acknowledge, error bits.
 */
#ifndef STEREOVP_DRIVERS_AXIDMA_H
#define STEREOVP_DRIVERS_AXIDMA_H

#include <stdbool.h>
#include <stdint.h>

typedef enum {
    AXIDMA_MM2S = 0,  /* memory -> stream (XAXIDMA_DMA_TO_DEVICE) */
    AXIDMA_S2MM = 1,  /* stream -> memory (XAXIDMA_DEVICE_TO_DMA) */
} axidma_dir_t;

/* Return codes. */
#define AXIDMA_OK 0
#define AXIDMA_ERR_TIMEOUT -1  /* reset did not complete */
#define AXIDMA_ERR_BUSY -2     /* channel still has a transfer running */
#define AXIDMA_ERR_LENGTH -3   /* zero or wider than the length register */
#define AXIDMA_ERR_DMA -4      /* the channel reported an error and halted */

/* Interrupt sources, combined as a mask (driver-level; mapped onto DMACR/DMASR). */
#define AXIDMA_IRQ_IOC (1u << 0)
#define AXIDMA_IRQ_DELAY (1u << 1)
#define AXIDMA_IRQ_ERROR (1u << 2)
#define AXIDMA_IRQ_ALL (AXIDMA_IRQ_IOC | AXIDMA_IRQ_DELAY | AXIDMA_IRQ_ERROR)

/* Error sources in axidma_errors(). */
#define AXIDMA_ERROR_INTERNAL (1u << 0)  /* DMAIntErr: e.g. zero length */
#define AXIDMA_ERROR_SLAVE (1u << 1)     /* DMASlvErr */
#define AXIDMA_ERROR_DECODE (1u << 2)    /* DMADecErr: address not decoded */

typedef struct {
    uintptr_t base;
    uint32_t max_length;  /* largest byte count the LENGTH register holds */
} axidma_t;

/* Record the engine and reset it. length_width is the config's buffer
 * length register width (SOC_<DMA>_LENGTH_WIDTH). */
int axidma_init(axidma_t *dma, uintptr_t base, unsigned length_width);

/* Soft reset of both channels (MM2S DMACR.Reset); channels end up halted. */
int axidma_reset(axidma_t *dma);

/* Start one transfer: RS=1, address, then LENGTH (which starts it). For
 * S2MM, length is the buffer size; the stream's TLAST may end it earlier. */
int axidma_simple_transfer(axidma_t *dma, uint64_t address, uint32_t length, axidma_dir_t dir);

/* True while the channel is running a transfer (not halted and not idle). */
bool axidma_busy(const axidma_t *dma, axidma_dir_t dir);

/* Poll until the channel is idle or reports an error: AXIDMA_OK or AXIDMA_ERR_DMA. */
int axidma_wait(const axidma_t *dma, axidma_dir_t dir);

/* AXIDMA_ERROR_* bits currently set in the channel's status register. */
uint32_t axidma_errors(const axidma_t *dma, axidma_dir_t dir);

/* Bytes the last S2MM transfer wrote (LENGTH read back after completion). */
uint32_t axidma_s2mm_received(const axidma_t *dma);

void axidma_irq_enable(const axidma_t *dma, uint32_t irq_mask, axidma_dir_t dir);
void axidma_irq_disable(const axidma_t *dma, uint32_t irq_mask, axidma_dir_t dir);
uint32_t axidma_irq_pending(const axidma_t *dma, axidma_dir_t dir);
void axidma_irq_ack(const axidma_t *dma, uint32_t irq_mask, axidma_dir_t dir);

#endif
