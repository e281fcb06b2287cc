/*
 * The thesis system's firmware (the thesis, chapter 6, "Pipelining"): the
 * calibration block (buffer `calib`, from `stereovp calibrate --params`) gives
 * each camera's K, distortion and rectification; the CPU computes
 * iR = inv(P R) and the rectify_map block writes both cameras' maps to DDR
 * once. Then per frame the two remap blocks rectify the pair in parallel into
 * one half of a double buffer while the matcher (StereoBM or SemiGlobalBM)
 * matches the pair rectified the frame before: remap of frame n+1 overlaps
 * matching of frame n. Every transfer ends in a DMA interrupt; the CPU sleeps
 * in WFI. Prints the map time, the first remap pair alone, then per frame the
 * matcher, the overlapped remap pair and the frame period.
 *
 * Arguments (sw/README.md): --algo bm|sgbm (the matcher the SoC has),
 * --width W --height H (default: the calibration's size), --frames N,
 * StereoBM's --pre-filter-cap --min-disparity --uniqueness --texture,
 * SGBM's --p1 --p2. Images: 8-bit grey in buffers `left` and `right`;
 * disparities to buffer `disparity` (StereoBM: 16-bit Q12.4, 0 invalid;
 * SGBM: 8-bit). Exit 0, 1 on a DMA or block failure, 2 for bad arguments or
 * calibration.
 */
#include <inttypes.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "apps/xf_stereo/system.h"
#include "bsp/board.h"
#include "bsp/bsp.h"
#include "drivers/axidma/axidma.h"
#include "drivers/gic/gic.h"
#include "drivers/hls/hls.h"
#include "drivers/mmio.h"
#include "drivers/timer/timer.h"
#include "lib/dma_channel.h"
#include "lib/options.h"
#include "lib/stereo_calibration.h"

enum { ALGO_BM, ALGO_SGBM };

static struct {
    int algo;
    uint64_t width, height, frames;
    uint64_t pre_filter_cap, min_disparity, uniqueness, texture, p1, p2;
} run = {
#ifdef SOC_BM_BASE
    .algo = ALGO_BM,
#else
    .algo = ALGO_SGBM,
#endif
    .width = 0, .height = 0, .frames = 3, .pre_filter_cap = 31, .min_disparity = 0, .uniqueness = 15,
    .texture = 10, .p1 = 20, .p2 = 40,
};

static const option_t options[] = {
    {"--width", &run.width, 0, XF_MAX_WIDTH, "frame width in pixels (0: the calibration's)"},
    {"--height", &run.height, 0, XF_MAX_HEIGHT, "frame height in lines (0: the calibration's)"},
    {"--frames", &run.frames, 1, 100000, "frames to run"},
    {"--pre-filter-cap", &run.pre_filter_cap, 1, 63, "StereoBM preFilterCap"},
    {"--min-disparity", &run.min_disparity, 0, 4095, "StereoBM minDisparity"},
    {"--uniqueness", &run.uniqueness, 0, 65535, "StereoBM uniquenessRatio, percent"},
    {"--texture", &run.texture, 0, 16777215, "StereoBM textureThreshold"},
    {"--p1", &run.p1, 0, 99, "SGBM small penalty (below --p2)"},
    {"--p2", &run.p2, 1, 100, "SGBM large penalty"},
};
#define NUM_OPTIONS (sizeof options / sizeof options[0])

/* --algo bm|sgbm is a word, not a number: taken out of argv before options_parse. */
static int take_algo(int *argc, char **argv)
{
    for (int i = 1; i < *argc; i++) {
        const char *value = NULL;
        int used = 0;
        if (strcmp(argv[i], "--algo") == 0 && i + 1 < *argc)
            value = argv[i + 1], used = 2;
        else if (strncmp(argv[i], "--algo=", 7) == 0)
            value = argv[i] + 7, used = 1;
        if (!value)
            continue;
        if (strcmp(value, "bm") == 0)
            run.algo = ALGO_BM;
        else if (strcmp(value, "sgbm") == 0)
            run.algo = ALGO_SGBM;
        else {
            printf("xf_stereo: --algo %s: expected bm or sgbm\n", value);
            return -1;
        }
        memmove(&argv[i], &argv[i + used], (size_t)(*argc - i - used + 1) * sizeof argv[0]);
        *argc -= used;
        i--;
    }
    return 0;
}

/* ---- DMA channels ---------------------------------------------------------- */


static axidma_t dma_left, dma_right, dma_mapx_l, dma_mapy_l, dma_mapx_r, dma_mapy_r, dma_match_l, dma_match_r,
    dma_disp;

enum {
    CH_LEFT_IN, CH_LEFT_OUT, CH_RIGHT_IN, CH_RIGHT_OUT, CH_MAPX_L, CH_MAPY_L, CH_MAPX_R, CH_MAPY_R,
    CH_MAPX_OUT, CH_MAPY_OUT, CH_MATCH_L, CH_MATCH_R, CH_DISP, NUM_CHANNELS
};
#define CH(id, label, engine, direction, INST, LINE) \
    [id] = {.name = label, .dma = &engine, .dir = direction, .irq = SOC_##INST##_IRQ_##LINE}
static struct dma_channel channels[NUM_CHANNELS] = {
    CH(CH_LEFT_IN, "left MM2S", dma_left, AXIDMA_MM2S, DMA_LEFT, MM2S),
    CH(CH_LEFT_OUT, "rectified left S2MM", dma_left, AXIDMA_S2MM, DMA_LEFT, S2MM),
    CH(CH_RIGHT_IN, "right MM2S", dma_right, AXIDMA_MM2S, DMA_RIGHT, MM2S),
    CH(CH_RIGHT_OUT, "rectified right S2MM", dma_right, AXIDMA_S2MM, DMA_RIGHT, S2MM),
    CH(CH_MAPX_L, "mapx left MM2S", dma_mapx_l, AXIDMA_MM2S, DMA_MAPX_L, MM2S),
    CH(CH_MAPY_L, "mapy left MM2S", dma_mapy_l, AXIDMA_MM2S, DMA_MAPY_L, MM2S),
    CH(CH_MAPX_R, "mapx right MM2S", dma_mapx_r, AXIDMA_MM2S, DMA_MAPX_R, MM2S),
    CH(CH_MAPY_R, "mapy right MM2S", dma_mapy_r, AXIDMA_MM2S, DMA_MAPY_R, MM2S),
    CH(CH_MAPX_OUT, "mapx S2MM", dma_mapx_l, AXIDMA_S2MM, DMA_MAPX_L, S2MM),
    CH(CH_MAPY_OUT, "mapy S2MM", dma_mapy_l, AXIDMA_S2MM, DMA_MAPY_L, S2MM),
    CH(CH_MATCH_L, "matcher left MM2S", dma_match_l, AXIDMA_MM2S, DMA_MATCH_L, MM2S),
    CH(CH_MATCH_R, "matcher right MM2S", dma_match_r, AXIDMA_MM2S, DMA_MATCH_R, MM2S),
    CH(CH_DISP, "disparity S2MM", dma_disp, AXIDMA_S2MM, DMA_DISP, S2MM),
};

static int setup_dma(void)
{
    struct {
        axidma_t *dma;
        uintptr_t base;
        unsigned length_width;
    } engines[] = {
        {&dma_left, SOC_DMA_LEFT_BASE, SOC_DMA_LEFT_LENGTH_WIDTH},
        {&dma_right, SOC_DMA_RIGHT_BASE, SOC_DMA_RIGHT_LENGTH_WIDTH},
        {&dma_mapx_l, SOC_DMA_MAPX_L_BASE, SOC_DMA_MAPX_L_LENGTH_WIDTH},
        {&dma_mapy_l, SOC_DMA_MAPY_L_BASE, SOC_DMA_MAPY_L_LENGTH_WIDTH},
        {&dma_mapx_r, SOC_DMA_MAPX_R_BASE, SOC_DMA_MAPX_R_LENGTH_WIDTH},
        {&dma_mapy_r, SOC_DMA_MAPY_R_BASE, SOC_DMA_MAPY_R_LENGTH_WIDTH},
        {&dma_match_l, SOC_DMA_MATCH_L_BASE, SOC_DMA_MATCH_L_LENGTH_WIDTH},
        {&dma_match_r, SOC_DMA_MATCH_R_BASE, SOC_DMA_MATCH_R_LENGTH_WIDTH},
        {&dma_disp, SOC_DMA_DISP_BASE, SOC_DMA_DISP_LENGTH_WIDTH},
    };
    for (unsigned i = 0; i < sizeof engines / sizeof engines[0]; i++)
        if (axidma_init(engines[i].dma, engines[i].base, engines[i].length_width) != AXIDMA_OK)
            return -1;
    for (unsigned i = 0; i < NUM_CHANNELS; i++) {
        struct dma_channel *ch = &channels[i];
        gic_connect(ch->irq, dma_channel_irq, ch);
        gic_enable(ch->irq);
        axidma_irq_enable(ch->dma, AXIDMA_IRQ_IOC | AXIDMA_IRQ_ERROR, ch->dir);
    }
    return 0;
}

static int start(unsigned id, uint64_t address, uint64_t bytes)
{
    struct dma_channel *ch = &channels[id];
    ch->errors = 0;
    ch->busy = true;
    if (bytes > ch->dma->max_length || axidma_simple_transfer(ch->dma, address, (uint32_t)bytes, ch->dir) != AXIDMA_OK) {
        ch->busy = false;
        printf("xf_stereo: cannot start %s (%" PRIu64 " bytes)\n", ch->name, bytes);
        return -1;
    }
    return 0;
}

/* Sleeps until no channel is busy; returns -1 if one reported an error. */
static int wait_all(void)
{
    bsp_irq_disable();
    for (;;) {
        bool busy = false;
        for (unsigned i = 0; i < NUM_CHANNELS; i++)
            busy = busy || channels[i].busy;
        if (!busy)
            break;
        bsp_wfi();
        bsp_irq_enable();
        bsp_irq_disable();
    }
    bsp_irq_enable();
    int rc = 0;
    for (unsigned i = 0; i < NUM_CHANNELS; i++)
        if (channels[i].errors) {
            printf("xf_stereo: %s error 0x%" PRIx32 "\n", channels[i].name, channels[i].errors);
            rc = -1;
        }
    return rc;
}

/* ---- HLS blocks ------------------------------------------------------------ */

static const hls_ctrl_layout_t rectmap_layout = HLS_CTRL_LAYOUT(RECTMAP);
static const hls_ctrl_layout_t remap_layout = HLS_CTRL_LAYOUT(REMAP);
#ifdef SOC_BM_BASE
static const hls_ctrl_layout_t bm_layout = HLS_CTRL_LAYOUT(SBM);
#endif
#ifdef SOC_SGBM_BASE
static const hls_ctrl_layout_t sgbm_layout = HLS_CTRL_LAYOUT(SGBM);
#endif
static hls_block_t rectmap, remap_l, remap_r, matcher;

#define SET_SIZE(block, P)                                                                                  \
    do {                                                                                                    \
        hls_write(&(block), P##_WIDTH_OFFSET, MMIO_FIELD_PREP(run.width, P##_WIDTH_VALUE_MASK, P##_WIDTH_VALUE_SHIFT)); \
        hls_write(&(block), P##_HEIGHT_OFFSET,                                                              \
                  MMIO_FIELD_PREP(run.height, P##_HEIGHT_VALUE_MASK, P##_HEIGHT_VALUE_SHIFT));               \
    } while (0)

/* Bytes per disparity pixel of the matcher in use. */
static uint64_t disparity_bytes(void)
{
    return run.algo == ALGO_BM ? 2u : 1u;
}

static int setup_blocks(void)
{
    hls_init(&rectmap, SOC_RECTMAP_BASE, &rectmap_layout);
    hls_init(&remap_l, SOC_REMAP_L_BASE, &remap_layout);
    hls_init(&remap_r, SOC_REMAP_R_BASE, &remap_layout);
    SET_SIZE(rectmap, RECTMAP);
    SET_SIZE(remap_l, REMAP);
    SET_SIZE(remap_r, REMAP);
    if (run.algo == ALGO_BM) {
#ifdef SOC_BM_BASE
        hls_init(&matcher, SOC_BM_BASE, &bm_layout);
        SET_SIZE(matcher, SBM);
        hls_write(&matcher, SBM_PRE_FILTER_CAP_OFFSET, (uint32_t)run.pre_filter_cap);
        hls_write(&matcher, SBM_MIN_DISPARITY_OFFSET, (uint32_t)run.min_disparity);
        hls_write(&matcher, SBM_UNIQUENESS_RATIO_OFFSET, (uint32_t)run.uniqueness);
        hls_write(&matcher, SBM_TEXTURE_THRESHOLD_OFFSET, (uint32_t)run.texture);
        return 0;
#endif
    } else {
#ifdef SOC_SGBM_BASE
        hls_init(&matcher, SOC_SGBM_BASE, &sgbm_layout);
        SET_SIZE(matcher, SGBM);
        hls_write(&matcher, SGBM_P1_OFFSET, (uint32_t)run.p1);
        hls_write(&matcher, SGBM_P2_OFFSET, (uint32_t)run.p2);
        return 0;
#endif
    }
    printf("xf_stereo: --algo %s: this SoC has no %s block\n", run.algo == ALGO_BM ? "bm" : "sgbm",
           run.algo == ALGO_BM ? "stereo_bm" : "sgbm");
    return -1;
}

/* ---- rectification maps (once) --------------------------------------------- */

static const uint64_t map_x[2] = {SOC_BUFFER_MAPX_L_BASE, SOC_BUFFER_MAPX_R_BASE};
static const uint64_t map_y[2] = {SOC_BUFFER_MAPY_L_BASE, SOC_BUFFER_MAPY_R_BASE};

#if defined(SOC_RECTMAP_WIDE) && SOC_RECTMAP_WIDE
#define XF_IR_FRAC 30 /* the wide variant's Q2.30 */
#else
#define XF_IR_FRAC 20 /* xf's Q12.20 */
#endif

/* The CPU's part (xf's InitUndistortRectifyMapInverse takes iR, not R):
 * iR = inv(P R) in Q12.20; the block then writes one camera's two maps. */
static int build_maps(const stereo_calib_t *calib, unsigned side)
{
    int32_t k[9], dist[8], ir[9];
    if (!stereo_rectify_words(&calib->camera[side], calib->dist_coeffs, XF_IR_FRAC, k, dist, ir)) {
        printf("xf_stereo: camera %u: P R is singular\n", side);
        return -1;
    }
    for (unsigned i = 0; i < 9; i++) {
        hls_write(&rectmap, RECTMAP_CAMERA_MATRIX_OFFSET + i * RECTMAP_CAMERA_MATRIX_STRIDE, (uint32_t)k[i]);
        hls_write(&rectmap, RECTMAP_INV_ROTATION_OFFSET + i * RECTMAP_INV_ROTATION_STRIDE, (uint32_t)ir[i]);
    }
    for (unsigned i = 0; i < 8; i++)
        hls_write(&rectmap, RECTMAP_DIST_COEFFS_OFFSET + i * RECTMAP_DIST_COEFFS_STRIDE, (uint32_t)dist[i]);
    const uint64_t bytes = run.width * run.height * 4u;
    if (start(CH_MAPX_OUT, map_x[side], bytes) || start(CH_MAPY_OUT, map_y[side], bytes))
        return -1;
    hls_start(&rectmap);
    if (wait_all() != 0)
        return -1;
    hls_wait_done(&rectmap);
    return 0;
}

/* ---- one frame: remap pair and matcher ----------------------------------- */

static const uint64_t rect_l[2] = {SOC_BUFFER_RECT_L0_BASE, SOC_BUFFER_RECT_L1_BASE};
static const uint64_t rect_r[2] = {SOC_BUFFER_RECT_R0_BASE, SOC_BUFFER_RECT_R1_BASE};

static int start_remap_pair(unsigned half)
{
    const uint64_t pixels = run.width * run.height;
    if (start(CH_LEFT_OUT, rect_l[half], pixels) || start(CH_RIGHT_OUT, rect_r[half], pixels))
        return -1;
    hls_start(&remap_l);
    hls_start(&remap_r);
    return start(CH_LEFT_IN, SOC_BUFFER_LEFT_BASE, pixels) || start(CH_RIGHT_IN, SOC_BUFFER_RIGHT_BASE, pixels) ||
                   start(CH_MAPX_L, map_x[0], pixels * 4u) || start(CH_MAPY_L, map_y[0], pixels * 4u) ||
                   start(CH_MAPX_R, map_x[1], pixels * 4u) || start(CH_MAPY_R, map_y[1], pixels * 4u)
               ? -1
               : 0;
}

static int start_matcher(unsigned half)
{
    const uint64_t pixels = run.width * run.height;
    if (start(CH_DISP, SOC_BUFFER_DISPARITY_BASE, pixels * disparity_bytes()))
        return -1;
    hls_start(&matcher);
    return start(CH_MATCH_L, rect_l[half], pixels) || start(CH_MATCH_R, rect_r[half], pixels) ? -1 : 0;
}

static uint64_t us_since(uint64_t from, uint64_t to)
{
    return timer_ticks_to_us(to - from);
}

static uint64_t later(unsigned a, unsigned b)
{
    return channels[a].done_ticks > channels[b].done_ticks ? channels[a].done_ticks : channels[b].done_ticks;
}

/* Frame n: the matcher on half n % 2 and, but for the last frame, the next
 * frame's remap pair into the other half. Returns the period in us, 0 on error. */
static uint64_t run_frame(unsigned n)
{
    const bool remap_next = n + 1 < run.frames;
    const uint64_t t0 = timer_ticks();
    if (start_matcher(n % 2u) || (remap_next && start_remap_pair((n + 1u) % 2u)) || wait_all())
        return 0;
    const uint64_t t1 = timer_ticks();
    hls_wait_done(&matcher);
    if (remap_next) {
        hls_wait_done(&remap_l);
        hls_wait_done(&remap_r);
    }
    const uint64_t period = us_since(t0, t1), fps_x10 = period ? 10000000u / period : 0;
    printf("xf_stereo: frame %u: matcher %" PRIu64 " us", n, us_since(t0, channels[CH_DISP].done_ticks));
    if (remap_next)
        printf(", remap pair (frame %u) %" PRIu64 " us", n + 1, us_since(t0, later(CH_LEFT_OUT, CH_RIGHT_OUT)));
    printf(", period %" PRIu64 " us (%" PRIu64 ".%" PRIu64 " fps)\n", period, fps_x10 / 10u, fps_x10 % 10u);
    return period;
}

/* ---- main ------------------------------------------------------------------ */

static int check_sizes(const stereo_calib_t *calib)
{
    if (!stereo_calib_valid(calib, XF_MAX_WIDTH, XF_MAX_HEIGHT)) {
        printf("xf_stereo: buffer calib holds no calibration block for up to %ux%u (stereovp calibrate --params; "
               "magic 0x%08" PRIx32 ", version %" PRIu32 ", %" PRIu32 "x%" PRIu32 ", %" PRIu32 " coefficients)\n",
               (unsigned)XF_MAX_WIDTH, (unsigned)XF_MAX_HEIGHT, calib->magic, calib->version, calib->width,
               calib->height, calib->dist_coeffs);
        return -1;
    }
    if (!run.width)
        run.width = calib->width;
    if (!run.height)
        run.height = calib->height;
    const uint64_t pixels = run.width * run.height;
    if (pixels > SOC_BUFFER_LEFT_SIZE || pixels > SOC_BUFFER_RIGHT_SIZE || pixels > SOC_BUFFER_RECT_L0_SIZE ||
        pixels * 4u > SOC_BUFFER_MAPX_L_SIZE || pixels * disparity_bytes() > SOC_BUFFER_DISPARITY_SIZE) {
        printf("xf_stereo: a %" PRIu64 "x%" PRIu64 " frame does not fit the config's buffers\n", run.width,
               run.height);
        return -1;
    }
    if (run.algo == ALGO_SGBM && run.p1 >= run.p2) {
        printf("xf_stereo: --p1 %" PRIu64 " must be below --p2 %" PRIu64 "\n", run.p1, run.p2);
        return -1;
    }
    return 0;
}

int main(int argc, char **argv)
{
    if (take_algo(&argc, argv) != 0)
        return BSP_EXIT_USAGE;
    int parsed = options_parse(argc, argv, options, NUM_OPTIONS);
    if (parsed != 0)
        return parsed > 0 ? 0 : BSP_EXIT_USAGE;
    const stereo_calib_t *calib = (const stereo_calib_t *)(uintptr_t)SOC_BUFFER_CALIB_BASE;
    if (check_sizes(calib) != 0)
        return BSP_EXIT_USAGE;
    gic_init(BOARD_GIC_DIST_BASE, BOARD_GIC_CPU_BASE);
    if (setup_dma() != 0) {
        printf("xf_stereo: DMA set-up failed\n");
        return 1;
    }
    if (setup_blocks() != 0)
        return BSP_EXIT_USAGE;
    bsp_irq_enable();
    printf("xf_stereo: %s, %" PRIu64 "x%" PRIu64 ", %" PRIu64 " frames, calibration %" PRIu32 "x%" PRIu32
           " with %" PRIu32 " coefficients\n",
           run.algo == ALGO_BM ? "StereoBM" : "SemiGlobalBM", run.width, run.height, run.frames, calib->width,
           calib->height, calib->dist_coeffs);

    uint64_t t0 = timer_ticks();
    for (unsigned side = 0; side < 2; side++)
        if (build_maps(calib, side) != 0)
            return 1;
    printf("xf_stereo: rectification maps of both cameras: %" PRIu64 " us\n", us_since(t0, timer_ticks()));

    t0 = timer_ticks();
    if (start_remap_pair(0) || wait_all())
        return 1;
    hls_wait_done(&remap_l);
    hls_wait_done(&remap_r);
    printf("xf_stereo: remap pair (frame 0, alone): %" PRIu64 " us\n", us_since(t0, later(CH_LEFT_OUT, CH_RIGHT_OUT)));

    uint64_t total = 0;
    for (unsigned n = 0; n < run.frames; n++) {
        const uint64_t period = run_frame(n);
        if (!period)
            return 1;
        total += period;
    }
    printf("xf_stereo: mean frame period %" PRIu64 " us\n", total / run.frames);
    printf("xf_stereo: PASS\n");
    return 0;
}
