/*
 * Stereo pipeline driver, one source for every pipeline of two images in and
 * one disparity map out (census_stereo on configs/census_640x480.yaml,
 * adsw_stereo, crossb_stereo, and crossb_camera on the camera-fed
 * configs/crossb_camera_640x480.yaml): for each of --frames frames, arms the
 * output S2MM, starts every HLS block (downstream first), starts the input
 * (input.h: two MM2S transfers from DDR, or on the first frame the enable of
 * two free-running cameras), sleeps in WFI until the DMA completion
 * interrupts, checks that every block finished, and prints the frame time
 * measured with the generic timer. Exit 0 if every frame completed without
 * error (and the input's own criterion holds: no camera pixel lost), 1 on a
 * DMA, block or input failure, BSP_EXIT_USAGE (2) for bad arguments.
 *
 * The pipeline header (PIPELINE_HEADER, set by sw/apps/CMakeLists.txt) maps
 * the config's instances to their roles (through dma_roles.h or
 * camera_roles.h, which also choose the input side) and lists the pipeline's
 * own options (PIPE_OPTIONS) and the registers each sets (PIPE_SETTINGS).
 *
 * Arguments (sw/README.md): --width W --height H (at most the blocks'
 * max_width x max_height; with cameras, their sensor's size), --frames N,
 * then the pipeline's options. DMA input: 8-bit grey, W x H, in the config's
 * buffers `left` and `right` (`stereovp run ... --load aloeL.png@left:640x480`);
 * the 8-bit disparity map goes to buffer `disparity`.
 */
#include <inttypes.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>

#include "apps/stereo_pipeline/dma_engines.h"
#include "apps/stereo_pipeline/input.h"
#include "apps/stereo_pipeline/pipeline_header.h"
#include "bsp/board.h"
#include "bsp/bsp.h"
#include "drivers/axidma/axidma.h"
#include "drivers/gic/gic.h"
#include "drivers/hls/hls.h"
#include "drivers/mmio.h"
#include "drivers/timer/timer.h"
#include "lib/options.h"

#define DEFAULT_FRAMES 3u
#define MAX_FRAMES 100000u

#define PIPE_FIELD(field, flag, def, lo, hi, help) uint64_t field;
static struct {
    uint64_t width, height, frames;
    PIPE_OPTIONS(PIPE_FIELD)
} run = {
#define PIPE_DEFAULT(field, flag, def, lo, hi, help) .field = (def),
    .width = PIPE_MAX_WIDTH, .height = PIPE_MAX_HEIGHT, .frames = DEFAULT_FRAMES, PIPE_OPTIONS(PIPE_DEFAULT)};

#define PIPE_OPTION(field, flag, def, lo, hi, help) {flag, &run.field, (lo), (hi), help},
static const option_t options[] = {
    {"--width", &run.width, 1, PIPE_MAX_WIDTH, "frame width in pixels"},
    {"--height", &run.height, 1, PIPE_MAX_HEIGHT, "frame height in lines"},
    {"--frames", &run.frames, 1, MAX_FRAMES, "frames to run"},
    PIPE_OPTIONS(PIPE_OPTION)};

static uint32_t frame_bytes(void)
{
    return (uint32_t)(run.width * run.height);
}

/* ---- HLS blocks ---------------------------------------------------------- */

struct pipe_block {
    const char *name;
    uintptr_t base;
    const hls_ctrl_layout_t *layout;
    uint32_t width_offset, width_mask, width_shift;
    uint32_t height_offset, height_mask, height_shift;
    hls_block_t hls;
};

#define PIPE_LAYOUT(name, INST, P) static const hls_ctrl_layout_t layout_##INST = HLS_CTRL_LAYOUT(P);
PIPE_BLOCKS(PIPE_LAYOUT)

#define PIPE_BLOCK(block_name, INST, P)                                                    \
    {.name = block_name, .base = SOC_##INST##_BASE, .layout = &layout_##INST,             \
     .width_offset = P##_WIDTH_OFFSET, .width_mask = P##_WIDTH_VALUE_MASK,                 \
     .width_shift = P##_WIDTH_VALUE_SHIFT, .height_offset = P##_HEIGHT_OFFSET,             \
     .height_mask = P##_HEIGHT_VALUE_MASK, .height_shift = P##_HEIGHT_VALUE_SHIFT},
static struct pipe_block blocks[] = {PIPE_BLOCKS(PIPE_BLOCK)};
#define NUM_BLOCKS (sizeof blocks / sizeof blocks[0])

/* The pipeline's options into their registers; blocks latch them at ap_start. */
#define PIPE_SET(field, base, offset, mask, shift) \
    mmio_write32((base), (offset), MMIO_FIELD_PREP(run.field, (mask), (shift)));

static void setup_blocks(void)
{
    for (unsigned i = 0; i < NUM_BLOCKS; i++) {
        struct pipe_block *b = &blocks[i];
        hls_init(&b->hls, b->base, b->layout);
        hls_write(&b->hls, b->width_offset, MMIO_FIELD_PREP(run.width, b->width_mask, b->width_shift));
        hls_write(&b->hls, b->height_offset, MMIO_FIELD_PREP(run.height, b->height_mask, b->height_shift));
    }
    PIPE_SETTINGS(PIPE_SET)
}

/* ---- output DMA ---------------------------------------------------------- */

static struct dma_channel out = {.name = "output S2MM", .dir = AXIDMA_S2MM, .irq = PIPE_DMA_OUT_IRQ};

/* The input's channels first, then the output's: the first failed or busy one
 * decides (a busy channel is waited for even if a later one has failed). */
static bool frame_finished(void)
{
    input_state_t input = input_state();
    if (input != INPUT_DONE)
        return input == INPUT_FAILED;
    return out.errors || !out.busy;
}

/* ---- one frame ----------------------------------------------------------- */

/* Runs frame `frame`; returns its time in ticks (from *from, which the input
 * may set, to the last output byte in DDR) and sets *from to that completion,
 * or returns 0 on error. */
static uint64_t run_frame(unsigned frame, uint64_t *from)
{
    out.busy = true;
    out.errors = 0;
    if (axidma_simple_transfer(out.dma, PIPE_OUT_BASE, frame_bytes(), AXIDMA_S2MM) != AXIDMA_OK) {
        printf(PIPE_NAME ": cannot arm the output DMA\n");
        return 0;
    }
    for (unsigned i = NUM_BLOCKS; i-- > 0;)
        hls_start(&blocks[i].hls);

    bsp_irq_disable();
    if (input_start_frame(frame, frame + 1u == run.frames, from) != 0) {
        bsp_irq_enable();
        return 0;
    }
    while (!frame_finished()) {
        bsp_wfi();
        bsp_irq_enable();
        bsp_irq_disable();
    }
    bsp_irq_enable();

    bool ok = input_end_frame(frame) == 0;
    if (out.errors) {
        printf(PIPE_NAME ": %s error 0x%" PRIx32 "\n", out.name, out.errors);
        ok = false;
    }
    if (!ok)
        return 0;
    uint32_t received = axidma_s2mm_received(out.dma);
    if (received != frame_bytes()) {
        printf(PIPE_NAME ": output DMA received %" PRIu32 " bytes, expected %" PRIu32 "\n", received,
               frame_bytes());
        return 0;
    }
    for (unsigned i = 0; i < NUM_BLOCKS; i++)
        hls_wait_done(&blocks[i].hls);
    uint64_t ticks = out.done_ticks - *from;
    *from = out.done_ticks;
    return ticks;
}

static void print_settings(void)
{
    printf(PIPE_NAME ": %" PRIu64 "x%" PRIu64 ", %" PRIu64 " frames,", run.width, run.height, run.frames);
#define PIPE_PRINT(field, flag, def, lo, hi, help) printf(" " flag " %" PRIu64, run.field);
    PIPE_OPTIONS(PIPE_PRINT)
    printf(" (synthesised max_disparity %u);", (unsigned)PIPE_MAX_DISPARITY);
    input_print_source();
    printf(" -> disparity 0x%08" PRIx64 "\n", (uint64_t)PIPE_OUT_BASE);
}

int main(int argc, char **argv)
{
    int parsed = options_parse(argc, argv, options, sizeof options / sizeof options[0]);
    if (parsed != 0)
        return parsed > 0 ? 0 : BSP_EXIT_USAGE;
    if (frame_bytes() > PIPE_OUT_SIZE) {
        printf(PIPE_NAME ": a %" PRIu64 "x%" PRIu64 " frame does not fit the config's buffers\n", run.width,
               run.height);
        return BSP_EXIT_USAGE;
    }
    int rc = input_check_size((uint32_t)run.width, (uint32_t)run.height);
    if (rc != 0)
        return rc;
    print_settings();
    gic_init(BOARD_GIC_DIST_BASE, BOARD_GIC_CPU_BASE);
    if (input_setup((uint32_t)run.width, (uint32_t)run.height) != 0 ||
        pipe_dma_channel_setup(&out, PIPE_DMA_OUT_BASE, PIPE_DMA_OUT_LENGTH_WIDTH, frame_bytes()) != 0) {
        printf(PIPE_NAME ": DMA set-up failed (reset timeout or frame too long)\n");
        return 1;
    }
    setup_blocks();
    bsp_irq_enable();

    uint64_t from = 0, first_ticks = 0, later_ticks = 0;
    for (unsigned frame = 0; frame < run.frames; frame++) {
        uint64_t ticks = run_frame(frame, &from);
        if (ticks == 0) {
            input_stop();
            return 1;
        }
        if (frame == 0)
            first_ticks = ticks;
        else
            later_ticks += ticks;
        uint64_t us = timer_ticks_to_us(ticks);
        uint64_t fps_x10 = us ? 10000000u / us : 0;
        printf(PIPE_NAME ": frame %u: %" PRIu64 " us (%" PRIu64 ".%" PRIu64 " fps)", frame, us, fps_x10 / 10u,
               fps_x10 % 10u);
        input_print_frame();
        printf("\n");
    }
    input_stop();
    if (input_summary((unsigned)run.frames, first_ticks, later_ticks) != 0)
        return 1;
    printf(PIPE_NAME ": PASS\n");
    return 0;
}
