/*
 * Stereo pipeline driver, one source for every DMA-fed pipeline of two
 * images in and one disparity map out (census_stereo on
 * configs/census_640x480.yaml, adsw_stereo on configs/adsw_640x480.yaml):
 * for each of --frames frames, arms the output S2MM, starts every HLS block
 * (downstream first), streams the left and right images in with two MM2S
 * transfers, sleeps in WFI until the DMA completion interrupts, checks that
 * every block finished, and prints the frame time measured with the generic
 * timer. Exit 0 if every frame completed without error, 1 on a DMA or block
 * failure, BSP_EXIT_USAGE (2) for bad arguments.
 *
 * The pipeline header (PIPELINE_HEADER, set by sw/apps/CMakeLists.txt) maps
 * the config's instances to their roles and lists the pipeline's own options
 * (PIPE_OPTIONS) and the registers each sets (PIPE_SETTINGS).
 *
 * Arguments (sw/README.md): --width W --height H (at most the blocks'
 * max_width x max_height), --frames N, then the pipeline's options.
 * Images: 8-bit grey, W x H, in the config's buffers `left` and `right`
 * (`stereovp run ... --load aloeL.png@left:640x480`); the 8-bit disparity map
 * goes to buffer `disparity`.
 */
#include <inttypes.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>

#define PIPE_STR(x) #x
#define PIPE_XSTR(x) PIPE_STR(x)
#include PIPE_XSTR(PIPELINE_HEADER)
#include "bsp/board.h"
#include "bsp/bsp.h"
#include "drivers/axidma/axidma.h"
#include "drivers/gic/gic.h"
#include "drivers/hls/hls.h"
#include "drivers/mmio.h"
#include "drivers/timer/timer.h"
#include "lib/dma_channel.h"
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

/* ---- DMA ----------------------------------------------------------------- */


static axidma_t dma_left, dma_right, dma_out_own;
static axidma_t *const dma_out = PIPE_DMA_OUT_BASE == PIPE_DMA_LEFT_BASE    ? &dma_left
                                 : PIPE_DMA_OUT_BASE == PIPE_DMA_RIGHT_BASE ? &dma_right
                                                                            : &dma_out_own;

enum { CH_LEFT, CH_RIGHT, CH_OUT, NUM_CHANNELS };
static struct dma_channel channels[NUM_CHANNELS] = {
    [CH_LEFT] = {.name = "left MM2S", .dma = &dma_left, .dir = AXIDMA_MM2S, .irq = PIPE_DMA_LEFT_IRQ},
    [CH_RIGHT] = {.name = "right MM2S", .dma = &dma_right, .dir = AXIDMA_MM2S, .irq = PIPE_DMA_RIGHT_IRQ},
    [CH_OUT] = {.name = "output S2MM", .dma = NULL, .dir = AXIDMA_S2MM, .irq = PIPE_DMA_OUT_IRQ},
};

static int setup_dma(void)
{
    channels[CH_OUT].dma = dma_out;
    if (axidma_init(&dma_left, PIPE_DMA_LEFT_BASE, PIPE_DMA_LEFT_LENGTH_WIDTH) != AXIDMA_OK ||
        axidma_init(&dma_right, PIPE_DMA_RIGHT_BASE, PIPE_DMA_RIGHT_LENGTH_WIDTH) != AXIDMA_OK)
        return -1;
    if (dma_out == &dma_out_own &&
        axidma_init(&dma_out_own, PIPE_DMA_OUT_BASE, PIPE_DMA_OUT_LENGTH_WIDTH) != AXIDMA_OK)
        return -1;
    for (unsigned i = 0; i < NUM_CHANNELS; i++) {
        struct dma_channel *ch = &channels[i];
        if (frame_bytes() > ch->dma->max_length)
            return -1;
        gic_connect(ch->irq, dma_channel_irq, ch);
        gic_enable(ch->irq);
        axidma_irq_enable(ch->dma, AXIDMA_IRQ_IOC | AXIDMA_IRQ_ERROR, ch->dir);
    }
    return 0;
}

static bool frame_finished(void)
{
    for (unsigned i = 0; i < NUM_CHANNELS; i++) {
        if (channels[i].errors)
            return true;
        if (channels[i].busy)
            return false;
    }
    return true;
}

/* ---- one frame ----------------------------------------------------------- */

/* Runs one frame; returns its time in ticks (start of input to the last
 * output byte in DDR), or 0 on error. */
static uint64_t run_frame(void)
{
    for (unsigned i = 0; i < NUM_CHANNELS; i++) {
        channels[i].busy = true;
        channels[i].errors = 0;
    }
    if (axidma_simple_transfer(dma_out, PIPE_OUT_BASE, frame_bytes(), AXIDMA_S2MM) != AXIDMA_OK) {
        printf(PIPE_NAME ": cannot arm the output DMA\n");
        return 0;
    }
    for (unsigned i = NUM_BLOCKS; i-- > 0;)
        hls_start(&blocks[i].hls);

    bsp_irq_disable();
    uint64_t start = timer_ticks();
    int rc = axidma_simple_transfer(&dma_left, PIPE_LEFT_BASE, frame_bytes(), AXIDMA_MM2S);
    if (rc == AXIDMA_OK)
        rc = axidma_simple_transfer(&dma_right, PIPE_RIGHT_BASE, frame_bytes(), AXIDMA_MM2S);
    if (rc != AXIDMA_OK) {
        bsp_irq_enable();
        printf(PIPE_NAME ": cannot start the input DMAs (%d)\n", rc);
        return 0;
    }
    while (!frame_finished()) {
        bsp_wfi();
        bsp_irq_enable();
        bsp_irq_disable();
    }
    bsp_irq_enable();

    bool ok = true;
    for (unsigned i = 0; i < NUM_CHANNELS; i++) {
        if (channels[i].errors) {
            printf(PIPE_NAME ": %s error 0x%" PRIx32 "\n", channels[i].name, channels[i].errors);
            ok = false;
        }
    }
    if (!ok)
        return 0;
    uint32_t received = axidma_s2mm_received(dma_out);
    if (received != frame_bytes()) {
        printf(PIPE_NAME ": output DMA received %" PRIu32 " bytes, expected %" PRIu32 "\n", received,
               frame_bytes());
        return 0;
    }
    for (unsigned i = 0; i < NUM_BLOCKS; i++)
        hls_wait_done(&blocks[i].hls);
    return channels[CH_OUT].done_ticks - start;
}

static void print_settings(void)
{
    printf(PIPE_NAME ": %" PRIu64 "x%" PRIu64 ", %" PRIu64 " frames,", run.width, run.height, run.frames);
#define PIPE_PRINT(field, flag, def, lo, hi, help) printf(" " flag " %" PRIu64, run.field);
    PIPE_OPTIONS(PIPE_PRINT)
    printf(" (synthesised max_disparity %u); left 0x%08" PRIx64 " right 0x%08" PRIx64 " -> disparity 0x%08" PRIx64
           "\n", (unsigned)PIPE_MAX_DISPARITY, (uint64_t)PIPE_LEFT_BASE, (uint64_t)PIPE_RIGHT_BASE,
           (uint64_t)PIPE_OUT_BASE);
}

int main(int argc, char **argv)
{
    int parsed = options_parse(argc, argv, options, sizeof options / sizeof options[0]);
    if (parsed != 0)
        return parsed > 0 ? 0 : BSP_EXIT_USAGE;
    if (frame_bytes() > PIPE_LEFT_SIZE || frame_bytes() > PIPE_RIGHT_SIZE || frame_bytes() > PIPE_OUT_SIZE) {
        printf(PIPE_NAME ": a %" PRIu64 "x%" PRIu64 " frame does not fit the config's buffers\n", run.width,
               run.height);
        return BSP_EXIT_USAGE;
    }
    print_settings();
    gic_init(BOARD_GIC_DIST_BASE, BOARD_GIC_CPU_BASE);
    if (setup_dma() != 0) {
        printf(PIPE_NAME ": DMA set-up failed (reset timeout or frame too long)\n");
        return 1;
    }
    setup_blocks();
    bsp_irq_enable();

    uint64_t total_ticks = 0;
    for (unsigned frame = 0; frame < run.frames; frame++) {
        uint64_t ticks = run_frame();
        if (ticks == 0)
            return 1;
        total_ticks += ticks;
        uint64_t us = timer_ticks_to_us(ticks);
        uint64_t fps_x10 = us ? 10000000u / us : 0;
        printf(PIPE_NAME ": frame %u: %" PRIu64 " us (%" PRIu64 ".%" PRIu64 " fps)\n", frame, us, fps_x10 / 10u,
               fps_x10 % 10u);
    }
    uint64_t mean_us = timer_ticks_to_us(total_ticks / run.frames);
    printf(PIPE_NAME ": mean frame time %" PRIu64 " us\n", mean_us);
    printf(PIPE_NAME ": PASS\n");
    return 0;
}
