/*
 * The blocks of the cross-based support-region pipeline with tophat (seed 003)
 * and its options, whatever feeds it: included by crossb_stereo/pipeline.h
 * (DMA input, configs/crossb_640x480.yaml) and crossb_camera/pipeline.h
 * (cameras, configs/crossb_camera_640x480.yaml) after soc.h and their roles.
 *
 *   left  -> pre_left  --\
 *                        match (both maps) -> refine -> PIPE_DMA_OUT S2MM
 *   right -> pre_right --/
 */
#ifndef CROSSB_STEREO_BLOCKS_H
#define CROSSB_STEREO_BLOCKS_H

#if !defined(SOC_PRE_LEFT_BASE) || !defined(SOC_PRE_RIGHT_BASE) || !defined(SOC_MATCH_BASE) || \
    !defined(SOC_REFINE_BASE)
#error "sw/apps/crossb_stereo/blocks.h: the config's instance names differ from the roles mapped here"
#endif

/* HLS blocks, in stream order (upstream first). X(name, instance, catalog prefix) */
#define PIPE_BLOCKS(X)                          \
    X("pre_left", PRE_LEFT, CROSSBPRE)          \
    X("pre_right", PRE_RIGHT, CROSSBPRE)        \
    X("match", MATCH, CROSSBMATCH)              \
    X("refine", REFINE, CROSSBREF)

/* Image size: the first block's line buffers fix the largest frame. */
#define PIPE_MAX_WIDTH SOC_PRE_LEFT_MAX_WIDTH
#define PIPE_MAX_HEIGHT SOC_PRE_LEFT_MAX_HEIGHT
#define PIPE_MAX_DISPARITY SOC_MATCH_MAX_DISPARITY
#if SOC_MATCH_MAX_DISPARITY != SOC_REFINE_MAX_DISPARITY
#error "match and refine must be synthesised for the same max_disparity"
#endif
#if SOC_MATCH_MAX_ARM != SOC_REFINE_MAX_ARM
#error "match and refine must build the same regions: the same max_arm"
#endif

/* The pipeline's own options (after --width, --height, --frames):
 * X(field, flag, default, min, max, help); defaults are the registers' resets. */
#define PIPE_OPTIONS(X)                                                                          \
    X(max_disparity, "--max-disparity", PIPE_MAX_DISPARITY, 0, PIPE_MAX_DISPARITY,               \
      "largest disparity searched")                                                              \
    X(tau, "--tau", 20, 1, 255, "support arms grow while the luminance differs by less than N")  \
    X(tophat_weight, "--tophat-weight", 1, 0, 3, "weight of the tophat census in the cost (0: off)") \
    X(delta, "--delta", 2, 1, 255, "reliable when |D_L - D_R| < delta")

/* Registers the options set once before the first frame: X(field, base, offset, mask, shift). */
#define PIPE_SETTINGS(X)                                                                                          \
    X(max_disparity, SOC_MATCH_BASE, CROSSBMATCH_MAX_DISPARITY_OFFSET, CROSSBMATCH_MAX_DISPARITY_VALUE_MASK,       \
      CROSSBMATCH_MAX_DISPARITY_VALUE_SHIFT)                                                                      \
    X(tau, SOC_MATCH_BASE, CROSSBMATCH_TAU_OFFSET, CROSSBMATCH_TAU_VALUE_MASK, CROSSBMATCH_TAU_VALUE_SHIFT)        \
    X(tau, SOC_REFINE_BASE, CROSSBREF_TAU_OFFSET, CROSSBREF_TAU_VALUE_MASK, CROSSBREF_TAU_VALUE_SHIFT)             \
    X(tophat_weight, SOC_MATCH_BASE, CROSSBMATCH_TOPHAT_WEIGHT_OFFSET, CROSSBMATCH_TOPHAT_WEIGHT_VALUE_MASK,       \
      CROSSBMATCH_TOPHAT_WEIGHT_VALUE_SHIFT)                                                                      \
    X(delta, SOC_REFINE_BASE, CROSSBREF_DELTA_OFFSET, CROSSBREF_DELTA_VALUE_MASK, CROSSBREF_DELTA_VALUE_SHIFT)

#endif
