/*
 * Which soc.h instances of configs/adsw_640x480.yaml play which role in the
 * mini-census + segmentation-based ADSW pipeline (seed 002), and the
 * pipeline's options. The only file to touch if the config renames them.
 *
 *   left image  -> PIPE_DMA_LEFT  MM2S -> pre_left  --\
 *                                                     match (both maps) -> refine -> PIPE_DMA_OUT S2MM
 *   right image -> PIPE_DMA_RIGHT MM2S -> pre_right --/
 */
#ifndef ADSW_STEREO_PIPELINE_H
#define ADSW_STEREO_PIPELINE_H

#include "soc.h"

#if !defined(SOC_PRE_LEFT_BASE) || !defined(SOC_PRE_RIGHT_BASE) || !defined(SOC_MATCH_BASE) || \
    !defined(SOC_REFINE_BASE)
#error "sw/apps/adsw_stereo/pipeline.h: the config's instance names differ from the roles mapped here"
#endif
#include "apps/stereo_pipeline/dma_roles.h"

/* HLS blocks, in stream order (upstream first). X(name, instance, catalog prefix) */
#define PIPE_BLOCKS(X)                          \
    X("pre_left", PRE_LEFT, ADSWPRE)            \
    X("pre_right", PRE_RIGHT, ADSWPRE)          \
    X("match", MATCH, ADSWMATCH)                \
    X("refine", REFINE, ADSWREF)

/* Image size: the first block's line buffers fix the largest frame. */
#define PIPE_MAX_WIDTH SOC_PRE_LEFT_MAX_WIDTH
#define PIPE_MAX_HEIGHT SOC_PRE_LEFT_MAX_HEIGHT
#define PIPE_MAX_DISPARITY SOC_MATCH_MAX_DISPARITY
#if SOC_MATCH_MAX_DISPARITY != SOC_REFINE_MAX_DISPARITY
#error "match and refine must be synthesised for the same max_disparity"
#endif
#define PIPE_VOTE_AREA (SOC_REFINE_VOTE_WINDOW * SOC_REFINE_VOTE_WINDOW)

/* The pipeline's own options (after --width, --height, --frames):
 * X(field, flag, default, min, max, help); defaults are the registers' resets. */
#define PIPE_NAME "adsw_stereo"
#define PIPE_OPTIONS(X)                                                                                     \
    X(mad_low, "--mad-low", 4, 0, 255, "AWDE: mean absolute deviation below this is flat (largest window)")  \
    X(mad_high, "--mad-high", 12, 0, 255, "AWDE: below this medium, else textured (smallest window)")        \
    X(max_disparity, "--max-disparity", PIPE_MAX_DISPARITY, 0, PIPE_MAX_DISPARITY,                          \
      "largest disparity searched")                                                                         \
    X(weight_limit, "--weight-limit", 3, 1, 6, "largest weight shift per image (K)")                        \
    X(spatial_shift, "--spatial-shift", 2, 0, 4, "Manhattan distance divided by 2^N in the weight")          \
    X(delta, "--delta", 2, 1, 255, "consistency: keep |D_L - D_R| < delta")                                  \
    X(seg_tolerance, "--seg-tolerance", 1, 0, 15, "consistency: segments of the matched pixels within N")     \
    X(min_votes, "--min-votes", 1, 1, PIPE_VOTE_AREA, "valid pixels a voting window needs")

/* Registers the options set once before the first frame: X(field, base, offset, mask, shift). */
#define PIPE_SETTINGS(X)                                                                                         \
    X(mad_low, SOC_PRE_LEFT_BASE, ADSWPRE_MAD_LOW_OFFSET, ADSWPRE_MAD_LOW_VALUE_MASK, ADSWPRE_MAD_LOW_VALUE_SHIFT) \
    X(mad_low, SOC_PRE_RIGHT_BASE, ADSWPRE_MAD_LOW_OFFSET, ADSWPRE_MAD_LOW_VALUE_MASK, ADSWPRE_MAD_LOW_VALUE_SHIFT) \
    X(mad_high, SOC_PRE_LEFT_BASE, ADSWPRE_MAD_HIGH_OFFSET, ADSWPRE_MAD_HIGH_VALUE_MASK,                          \
      ADSWPRE_MAD_HIGH_VALUE_SHIFT)                                                                              \
    X(mad_high, SOC_PRE_RIGHT_BASE, ADSWPRE_MAD_HIGH_OFFSET, ADSWPRE_MAD_HIGH_VALUE_MASK,                         \
      ADSWPRE_MAD_HIGH_VALUE_SHIFT)                                                                              \
    X(max_disparity, SOC_MATCH_BASE, ADSWMATCH_MAX_DISPARITY_OFFSET, ADSWMATCH_MAX_DISPARITY_VALUE_MASK,          \
      ADSWMATCH_MAX_DISPARITY_VALUE_SHIFT)                                                                       \
    X(weight_limit, SOC_MATCH_BASE, ADSWMATCH_WEIGHT_LIMIT_OFFSET, ADSWMATCH_WEIGHT_LIMIT_VALUE_MASK,             \
      ADSWMATCH_WEIGHT_LIMIT_VALUE_SHIFT)                                                                        \
    X(spatial_shift, SOC_MATCH_BASE, ADSWMATCH_SPATIAL_SHIFT_OFFSET, ADSWMATCH_SPATIAL_SHIFT_VALUE_MASK,          \
      ADSWMATCH_SPATIAL_SHIFT_VALUE_SHIFT)                                                                       \
    X(delta, SOC_REFINE_BASE, ADSWREF_DELTA_OFFSET, ADSWREF_DELTA_VALUE_MASK, ADSWREF_DELTA_VALUE_SHIFT)          \
    X(seg_tolerance, SOC_REFINE_BASE, ADSWREF_SEG_TOLERANCE_OFFSET, ADSWREF_SEG_TOLERANCE_VALUE_MASK,             \
      ADSWREF_SEG_TOLERANCE_VALUE_SHIFT)                                                                         \
    X(min_votes, SOC_REFINE_BASE, ADSWREF_MIN_VOTES_OFFSET, ADSWREF_MIN_VOTES_VALUE_MASK,                         \
      ADSWREF_MIN_VOTES_VALUE_SHIFT)

#endif
