/*
 * Input from two cameras (camera_roles.h). A camera cannot be held back: a
 * pixel that finds its cross-clock FIFO full is lost, and a block that is not
 * started when its frame arrives does not read the FIFO. So main.c starts the
 * blocks before the first frame's camera enable, and re-arms the S2MM and
 * restarts the blocks for every later frame as soon as the previous one is
 * in DDR, inside the cameras' vertical blanking. The cameras run freely from
 * their enable: a frame's time is S2MM completion to S2MM completion (the
 * cameras' period once sustained), the first frame's from the enable (a
 * camera frame plus the pipeline's drain). The cameras are disabled while
 * they send the last frame, so they stop after it. The run passes if no pixel
 * was lost.
 */
#include <inttypes.h>
#include <stdio.h>

#include "apps/stereo_pipeline/input.h"
#include "apps/stereo_pipeline/pipeline_header.h"
#include "bsp/board.h"
#include "bsp/bsp.h"
#include "drivers/camera/camera.h"
#include "drivers/timer/timer.h"

#ifndef PIPE_INPUT_CAMERA
#error "input_camera.c: the pipeline header does not include apps/stereo_pipeline/camera_roles.h"
#endif

/* A frame not in DDR this long after its start fails instead of waiting for
 * ever (a camera that stopped sending). Longer than any camera frame period
 * down to 1 fps, so a slow camera is no failure. */
#define FRAME_TIMEOUT_MS 1000u

/* How often the last frame's start is looked for (STATUS.RUNNING). A frame's
 * active part lasts longer than this at any sensible size and pixel clock
 * (640x480 at 20 MHz: 19.2 ms), so the disable lands inside it. Back-to-back
 * reads (every ~50 ns) made the VP's camera model lose most of the following
 * frame's pixels; reads 10 us apart lose none. */
#define RUNNING_POLL_US 10u

enum { CAM_LEFT, CAM_RIGHT, NUM_CAMERAS };
static const char *const names[NUM_CAMERAS] = {"cam_left", "cam_right"};
static const uintptr_t bases[NUM_CAMERAS] = {PIPE_CAM_LEFT_BASE, PIPE_CAM_RIGHT_BASE};
static camera_t cameras[NUM_CAMERAS];
/* LOST at set-up (it counts since reset), and LOST since then, FRAMES and
 * OVERFLOW as of the last frame's end: what the cameras do after the run's
 * frames is not the run's. */
static uint32_t lost_at_setup[NUM_CAMERAS], lost[NUM_CAMERAS], sent[NUM_CAMERAS];
static bool overflow;

int input_check_size(uint32_t width, uint32_t height)
{
    bool ok = true;
    for (unsigned i = 0; i < NUM_CAMERAS; i++) {
        camera_init(&cameras[i], bases[i]);
        ok = ok && camera_width(&cameras[i]) == width && camera_height(&cameras[i]) == height;
    }
    if (!ok) {
        printf(PIPE_NAME ": --width/--height %" PRIu32 "x%" PRIu32 " differ from the cameras' sensors (", width,
               height);
        for (unsigned i = 0; i < NUM_CAMERAS; i++)
            printf("%s%s %" PRIu32 "x%" PRIu32, i ? ", " : "", names[i], camera_width(&cameras[i]),
                   camera_height(&cameras[i]));
        printf("): a camera sends whole frames of its sensor's size\n");
        return BSP_EXIT_USAGE;
    }
    return 0;
}

void input_print_source(void)
{
    for (unsigned i = 0; i < NUM_CAMERAS; i++)
        printf(" %s 0x%08" PRIx64, names[i], (uint64_t)bases[i]);
}

int input_setup(uint32_t width, uint32_t height)
{
    (void)width;
    (void)height;
    for (unsigned i = 0; i < NUM_CAMERAS; i++) {
        lost_at_setup[i] = camera_lost(&cameras[i]);
        camera_clear_overflow(&cameras[i]);
    }
    timer_irq_init(BOARD_TIMER_IRQ);
    return 0;
}

int input_start_frame(unsigned frame, bool last, uint64_t *from)
{
    uint64_t timeout = timer_us_to_ticks(FRAME_TIMEOUT_MS * 1000ull);
    timer_oneshot_ticks(timeout);
    if (frame == 0) {
        *from = timer_ticks();
        for (unsigned i = 0; i < NUM_CAMERAS; i++)
            camera_enable(&cameras[i]);
    }
    if (last) {
        /* A camera stops after the frame it is sending: disabled once the last
         * frame has begun, it sends no frame after it that no block would read
         * (its pixels would be lost). STATUS is read every RUNNING_POLL_US, not
         * back to back (that loses pixels in the VP's camera model: see the
         * note at RUNNING_POLL_US). IRQs are masked here, so the poll has its
         * own deadline; past it the watchdog ends the wait. */
        uint64_t deadline = timer_ticks() + timeout;
        for (unsigned i = 0; i < NUM_CAMERAS; i++) {
            while (!camera_running(&cameras[i]) && timer_ticks() < deadline)
                timer_delay_us(RUNNING_POLL_US);
            camera_disable(&cameras[i]);
        }
    }
    return 0;
}

/* Nothing to wait for on this side (the S2MM's completion ends the frame) but the watchdog. */
input_state_t input_state(void)
{
    return timer_expired() ? INPUT_FAILED : INPUT_DONE;
}

/* Says so and returns true if a pixel was lost (as of the last frame's end). */
static bool failed_by_losses(void)
{
    if (!lost[CAM_LEFT] && !lost[CAM_RIGHT] && !overflow)
        return false;
    printf(PIPE_NAME ": FAIL: pixels lost (%s %" PRIu32 ", %s %" PRIu32
           "): a camera's cross-clock FIFO overflowed (its block was not reading)\n",
           names[CAM_LEFT], lost[CAM_LEFT], names[CAM_RIGHT], lost[CAM_RIGHT]);
    return true;
}

int input_end_frame(unsigned frame)
{
    bool timed_out = timer_expired();
    timer_cancel();
    for (unsigned i = 0; i < NUM_CAMERAS; i++) {
        lost[i] = camera_lost(&cameras[i]) - lost_at_setup[i];
        sent[i] = camera_frames(&cameras[i]);
        overflow = camera_overflow(&cameras[i]) || overflow;
    }
    if (timed_out) {
        printf(PIPE_NAME ": frame %u not in DDR within %u ms (cameras sent %" PRIu32 " and %" PRIu32 " frames)\n",
               frame, FRAME_TIMEOUT_MS, sent[CAM_LEFT], sent[CAM_RIGHT]);
        /* The likely cause: a frame short of lost pixels ends only with the next one's. */
        failed_by_losses();
        return -1;
    }
    return 0;
}

void input_print_frame(void)
{
    printf("; lost %s %" PRIu32 ", %s %" PRIu32, names[CAM_LEFT], lost[CAM_LEFT], names[CAM_RIGHT], lost[CAM_RIGHT]);
}

void input_stop(void)
{
    for (unsigned i = 0; i < NUM_CAMERAS; i++)
        camera_disable(&cameras[i]);
}

int input_summary(unsigned frames, uint64_t first_ticks, uint64_t later_ticks)
{
    printf(PIPE_NAME ": first frame %" PRIu64 " us from the camera enable\n", timer_ticks_to_us(first_ticks));
    if (frames > 1) {
        uint64_t mean_us = timer_ticks_to_us(later_ticks / (frames - 1u));
        /* fps from the ticks, not the truncated microseconds, to the nearest tenth */
        uint64_t fps_x10 = (10u * timer_frequency() * (frames - 1u) + later_ticks / 2u) / later_ticks;
        printf(PIPE_NAME ": mean period %" PRIu64 " us over frames 1..%u: %" PRIu64 ".%" PRIu64 " fps sustained\n",
               mean_us, frames - 1u, fps_x10 / 10u, fps_x10 % 10u);
    } else {
        printf(PIPE_NAME ": one frame: no sustained period (run --frames 2 or more)\n");
    }
    printf(PIPE_NAME ": lost pixels: %s %" PRIu32 ", %s %" PRIu32 "; frames sent: %s %" PRIu32 ", %s %" PRIu32 "\n",
           names[CAM_LEFT], lost[CAM_LEFT], names[CAM_RIGHT], lost[CAM_RIGHT], names[CAM_LEFT], sent[CAM_LEFT],
           names[CAM_RIGHT], sent[CAM_RIGHT]);
    return failed_by_losses() ? 1 : 0;
}
