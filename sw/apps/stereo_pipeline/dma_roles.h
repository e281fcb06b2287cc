/*
 * The DMA and buffer roles every two-DMA stereo pipeline config shares: DDR
 * buffers `left`, `right` and `disparity` (8-bit pixels), dma_left's MM2S
 * streams the left image in and its S2MM the disparity map out, dma_right's
 * MM2S the right image. A pipeline.h includes this after soc.h, then names
 * its own blocks and options. The input side is input_dma.c.
 */
#ifndef STEREO_PIPELINE_DMA_ROLES_H
#define STEREO_PIPELINE_DMA_ROLES_H

#if !defined(SOC_DMA_LEFT_BASE) || !defined(SOC_DMA_RIGHT_BASE)
#error "sw/apps/stereo_pipeline/dma_roles.h: the config needs DMAs dma_left and dma_right"
#endif
#if !defined(SOC_BUFFER_LEFT_BASE) || !defined(SOC_BUFFER_RIGHT_BASE) || !defined(SOC_BUFFER_DISPARITY_BASE)
#error "sw/apps/stereo_pipeline/dma_roles.h: the config needs buffers left, right and disparity"
#endif

#define PIPE_INPUT_DMA 1

/* DDR frames (config `buffers:`): 8-bit grey in, 8-bit disparity out. */
#define PIPE_LEFT_BASE SOC_BUFFER_LEFT_BASE
#define PIPE_LEFT_SIZE SOC_BUFFER_LEFT_SIZE
#define PIPE_RIGHT_BASE SOC_BUFFER_RIGHT_BASE
#define PIPE_RIGHT_SIZE SOC_BUFFER_RIGHT_SIZE
#define PIPE_OUT_BASE SOC_BUFFER_DISPARITY_BASE
#define PIPE_OUT_SIZE SOC_BUFFER_DISPARITY_SIZE

/* DMA engines: base, buffer-length register width, interrupt of the channel used. */
#define PIPE_DMA_LEFT_BASE SOC_DMA_LEFT_BASE
#define PIPE_DMA_LEFT_LENGTH_WIDTH SOC_DMA_LEFT_LENGTH_WIDTH
#define PIPE_DMA_LEFT_IRQ SOC_DMA_LEFT_IRQ_MM2S
#define PIPE_DMA_RIGHT_BASE SOC_DMA_RIGHT_BASE
#define PIPE_DMA_RIGHT_LENGTH_WIDTH SOC_DMA_RIGHT_LENGTH_WIDTH
#define PIPE_DMA_RIGHT_IRQ SOC_DMA_RIGHT_IRQ_MM2S
#define PIPE_DMA_OUT_BASE SOC_DMA_LEFT_BASE
#define PIPE_DMA_OUT_LENGTH_WIDTH SOC_DMA_LEFT_LENGTH_WIDTH
#define PIPE_DMA_OUT_IRQ SOC_DMA_LEFT_IRQ_S2MM

#endif
