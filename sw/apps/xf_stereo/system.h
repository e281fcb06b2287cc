/*
 * Which soc.h instances of configs/zu9eg_xf_*_1080p.yaml play which role in
 * the thesis system. The only file to touch if a config renames them.
 *
 *   left  -> DMA_LEFT  MM2S -> remap_l <- DMA_MAPX_L, DMA_MAPY_L MM2S (maps)
 *            remap_l -> DMA_LEFT S2MM -> rect_l0 | rect_l1 (double buffer)
 *   right -> the same through remap_r, DMA_RIGHT, DMA_MAPX_R, DMA_MAPY_R
 *   rect_lN -> DMA_MATCH_L MM2S, rect_rN -> DMA_MATCH_R MM2S -> matcher
 *            matcher -> DMA_DISP S2MM -> disparity
 *   at start: rectmap -> DMA_MAPX_L, DMA_MAPY_L S2MM -> mapx_*, mapy_* (each camera)
 */
#ifndef XF_STEREO_SYSTEM_H
#define XF_STEREO_SYSTEM_H

#include "soc.h"

#if !defined(SOC_RECTMAP_BASE) || !defined(SOC_REMAP_L_BASE) || !defined(SOC_REMAP_R_BASE) || \
    !defined(SOC_DMA_LEFT_BASE) || !defined(SOC_DMA_RIGHT_BASE) || !defined(SOC_DMA_MAPX_L_BASE) || \
    !defined(SOC_DMA_MAPY_L_BASE) || !defined(SOC_DMA_MAPX_R_BASE) || !defined(SOC_DMA_MAPY_R_BASE) || \
    !defined(SOC_DMA_MATCH_L_BASE) || !defined(SOC_DMA_MATCH_R_BASE) || !defined(SOC_DMA_DISP_BASE)
#error "sw/apps/xf_stereo/system.h: the config's instance names differ from the roles mapped here"
#endif
#if !defined(SOC_BM_BASE) && !defined(SOC_SGBM_BASE)
#error "sw/apps/xf_stereo/system.h: the config has neither a stereo_bm `bm` nor an sgbm `sgbm` instance"
#endif

#if !defined(SOC_BUFFER_CALIB_BASE) || !defined(SOC_BUFFER_LEFT_BASE) || !defined(SOC_BUFFER_RIGHT_BASE) ||       \
    !defined(SOC_BUFFER_MAPX_L_BASE) || !defined(SOC_BUFFER_MAPY_L_BASE) || !defined(SOC_BUFFER_MAPX_R_BASE) ||  \
    !defined(SOC_BUFFER_MAPY_R_BASE) || !defined(SOC_BUFFER_RECT_L0_BASE) || !defined(SOC_BUFFER_RECT_L1_BASE) || \
    !defined(SOC_BUFFER_RECT_R0_BASE) || !defined(SOC_BUFFER_RECT_R1_BASE) || !defined(SOC_BUFFER_DISPARITY_BASE)
#error "sw/apps/xf_stereo/system.h: the config needs buffers calib, left, right, mapx_l, mapy_l, mapx_r, mapy_r, rect_l0, rect_l1, rect_r0, rect_r1, disparity"
#endif

/* The blocks' line buffers fix the largest frame. */
#define XF_MAX_WIDTH SOC_REMAP_L_MAX_WIDTH
#define XF_MAX_HEIGHT SOC_REMAP_L_MAX_HEIGHT

#endif
