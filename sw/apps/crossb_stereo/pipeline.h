/*
 * Which soc.h instances of configs/crossb_640x480.yaml play which role in the
 * cross-based support-region pipeline with tophat (seed 003): the DMA roles
 * (dma_roles.h) and the blocks and options (blocks.h). The only files to
 * touch if the config renames them.
 *
 *   left image  -> PIPE_DMA_LEFT  MM2S -> pre_left  --\
 *                                                     match (both maps) -> refine -> PIPE_DMA_OUT S2MM
 *   right image -> PIPE_DMA_RIGHT MM2S -> pre_right --/
 */
#ifndef CROSSB_STEREO_PIPELINE_H
#define CROSSB_STEREO_PIPELINE_H

#include "soc.h"

#include "apps/stereo_pipeline/dma_roles.h"
#include "apps/crossb_stereo/blocks.h"

#define PIPE_NAME "crossb_stereo"

#endif
