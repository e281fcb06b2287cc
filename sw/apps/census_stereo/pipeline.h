/*
 * Which soc.h instances of configs/census_640x480.yaml play which role in
 * the census pipeline. The only file to touch if the config renames them.
 *
 *   left image  -> PIPE_DMA_LEFT  MM2S -> mean -> census --\
 *                                                          hamming -> lr_check -> median -> PIPE_DMA_OUT S2MM
 *   right image -> PIPE_DMA_RIGHT MM2S -> mean -> census --/
 */
#ifndef CENSUS_STEREO_PIPELINE_H
#define CENSUS_STEREO_PIPELINE_H

#include "soc.h"

#if !defined(SOC_MEAN_LEFT_BASE) || !defined(SOC_MEAN_RIGHT_BASE) || !defined(SOC_CENSUS_LEFT_BASE) || \
    !defined(SOC_CENSUS_RIGHT_BASE) || !defined(SOC_HAMMING_BASE) || !defined(SOC_LR_CHECK_BASE) || !defined(SOC_MEDIAN_BASE)
#error "sw/apps/census_stereo/pipeline.h: the config's instance names differ from the roles mapped here"
#endif
#include "apps/stereo_pipeline/dma_roles.h"

/* HLS blocks, in stream order (upstream first). X(name, instance, catalog prefix) */
#define PIPE_BLOCKS(X)                        \
    X("mean_left", MEAN_LEFT, MEAN)           \
    X("mean_right", MEAN_RIGHT, MEAN)         \
    X("census_left", CENSUS_LEFT, CENSUS)     \
    X("census_right", CENSUS_RIGHT, CENSUS)   \
    X("hamming", HAMMING, HAMMING)            \
    X("lr_check", LR_CHECK, LRCHECK)          \
    X("median", MEDIAN, MEDIAN)

/* Image size: the first block's line buffers fix the largest frame. */
#define PIPE_MAX_WIDTH SOC_MEAN_LEFT_MAX_WIDTH
#define PIPE_MAX_HEIGHT SOC_MEAN_LEFT_MAX_HEIGHT
#define PIPE_MAX_DISPARITY SOC_HAMMING_MAX_DISPARITY
#if SOC_HAMMING_MAX_DISPARITY != SOC_LR_CHECK_MAX_DISPARITY
#error "hamming and lr_check must be synthesised for the same max_disparity"
#endif

/* The pipeline's own options (after --width, --height, --frames):
 * X(field, flag, default, min, max, help). */
#define PIPE_NAME "census_stereo"
#define PIPE_OPTIONS(X)                                                                        \
    X(delta, "--delta", 2, 1, 255, "left-right check: keep |D_LR - D_RL| < delta")           \
    X(max_disparity, "--max-disparity", PIPE_MAX_DISPARITY, 0, PIPE_MAX_DISPARITY,             \
      "largest disparity searched (invalid = D+1)")

/* Registers the options set once before the first frame: X(field, base, offset, mask, shift).
 * The run-time range d (candidates 0..d, invalid d+1) goes to the correlation and the check. */
#define PIPE_SETTINGS(X)                                                                                       \
    X(delta, SOC_LR_CHECK_BASE, LRCHECK_DELTA_OFFSET, LRCHECK_DELTA_VALUE_MASK, LRCHECK_DELTA_VALUE_SHIFT)     \
    X(max_disparity, SOC_HAMMING_BASE, HAMMING_MAX_DISPARITY_OFFSET, HAMMING_MAX_DISPARITY_VALUE_MASK,          \
      HAMMING_MAX_DISPARITY_VALUE_SHIFT)                                                                       \
    X(max_disparity, SOC_LR_CHECK_BASE, LRCHECK_MAX_DISPARITY_OFFSET, LRCHECK_MAX_DISPARITY_VALUE_MASK,         \
      LRCHECK_MAX_DISPARITY_VALUE_SHIFT)

#endif
