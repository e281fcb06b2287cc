/*
 * The AXI DMA engines of a stereo pipeline, shared between its input side and
 * its output: in the two-DMA configs dma_left's MM2S feeds the left image and
 * its S2MM takes the disparity map, so both sides must use one handle, and
 * the engine must be reset once (a reset halts both channels).
 */
#ifndef STEREO_PIPELINE_DMA_ENGINES_H
#define STEREO_PIPELINE_DMA_ENGINES_H

#include <stdint.h>

#include "drivers/axidma/axidma.h"
#include "lib/dma_channel.h"

/* The one handle of the engine at base, reset on the first call; NULL if the
 * reset timed out or more engines are asked for than the pipeline has. */
axidma_t *pipe_dma_engine(uintptr_t base, unsigned length_width);

/* Points ch at its engine, connects and enables its interrupt (IOC and error).
 * -1 if the engine is missing or frame_bytes exceeds its length register. */
int pipe_dma_channel_setup(struct dma_channel *ch, uintptr_t base, unsigned length_width, uint32_t frame_bytes);

#endif
