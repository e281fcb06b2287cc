/*
 * Input from DDR (dma_roles.h): per frame, the left and right images stream
 * in with one MM2S transfer each from buffers `left` and `right`; the frame's
 * time counts from the first of them.
 */
#include <inttypes.h>
#include <stdio.h>

#include "apps/stereo_pipeline/dma_engines.h"
#include "apps/stereo_pipeline/input.h"
#include "apps/stereo_pipeline/pipeline_header.h"
#include "bsp/bsp.h"
#include "drivers/timer/timer.h"

#ifndef PIPE_INPUT_DMA
#error "input_dma.c: the pipeline header does not include apps/stereo_pipeline/dma_roles.h"
#endif

enum { CH_LEFT, CH_RIGHT, NUM_CHANNELS };
static struct dma_channel channels[NUM_CHANNELS] = {
    [CH_LEFT] = {.name = "left MM2S", .dir = AXIDMA_MM2S, .irq = PIPE_DMA_LEFT_IRQ},
    [CH_RIGHT] = {.name = "right MM2S", .dir = AXIDMA_MM2S, .irq = PIPE_DMA_RIGHT_IRQ},
};
static uint32_t frame_bytes;

int input_check_size(uint32_t width, uint32_t height)
{
    if (width * height > PIPE_LEFT_SIZE || width * height > PIPE_RIGHT_SIZE) {
        printf(PIPE_NAME ": a %" PRIu32 "x%" PRIu32 " frame does not fit the config's buffers\n", width, height);
        return BSP_EXIT_USAGE;
    }
    return 0;
}

void input_print_source(void)
{
    printf(" left 0x%08" PRIx64 " right 0x%08" PRIx64, (uint64_t)PIPE_LEFT_BASE, (uint64_t)PIPE_RIGHT_BASE);
}

int input_setup(uint32_t width, uint32_t height)
{
    frame_bytes = width * height;
    if (pipe_dma_channel_setup(&channels[CH_LEFT], PIPE_DMA_LEFT_BASE, PIPE_DMA_LEFT_LENGTH_WIDTH, frame_bytes) ||
        pipe_dma_channel_setup(&channels[CH_RIGHT], PIPE_DMA_RIGHT_BASE, PIPE_DMA_RIGHT_LENGTH_WIDTH, frame_bytes))
        return -1;
    return 0;
}

int input_start_frame(unsigned frame, bool last, uint64_t *from)
{
    (void)frame;
    (void)last;
    for (unsigned i = 0; i < NUM_CHANNELS; i++) {
        channels[i].busy = true;
        channels[i].errors = 0;
    }
    *from = timer_ticks();
    int rc = axidma_simple_transfer(channels[CH_LEFT].dma, PIPE_LEFT_BASE, frame_bytes, AXIDMA_MM2S);
    if (rc == AXIDMA_OK)
        rc = axidma_simple_transfer(channels[CH_RIGHT].dma, PIPE_RIGHT_BASE, frame_bytes, AXIDMA_MM2S);
    if (rc != AXIDMA_OK) {
        printf(PIPE_NAME ": cannot start the input DMAs (%d)\n", rc);
        return -1;
    }
    return 0;
}

/* The channels in order, the first failed or busy one decides (a busy left
 * channel is waited for even if the right one has failed). */
input_state_t input_state(void)
{
    for (unsigned i = 0; i < NUM_CHANNELS; i++) {
        if (channels[i].errors)
            return INPUT_FAILED;
        if (channels[i].busy)
            return INPUT_BUSY;
    }
    return INPUT_DONE;
}

int input_end_frame(unsigned frame)
{
    (void)frame;
    int rc = 0;
    for (unsigned i = 0; i < NUM_CHANNELS; i++) {
        if (channels[i].errors) {
            printf(PIPE_NAME ": %s error 0x%" PRIx32 "\n", channels[i].name, channels[i].errors);
            rc = -1;
        }
    }
    return rc;
}

void input_print_frame(void)
{
}

void input_stop(void)
{
}

int input_summary(unsigned frames, uint64_t first_ticks, uint64_t later_ticks)
{
    printf(PIPE_NAME ": mean frame time %" PRIu64 " us\n", timer_ticks_to_us((first_ticks + later_ticks) / frames));
    return 0;
}
