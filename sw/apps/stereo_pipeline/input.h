/*
 * The input side of the stereo pipeline driver (main.c): what brings a
 * frame's left and right images to the first blocks. One implementation per
 * kind of SoC, a compile-time choice: the pipeline header includes the roles
 * header of its config, and the app is built with that header's source
 * (sw/apps/CMakeLists.txt):
 *
 *   dma_roles.h    -> input_dma.c     two MM2S transfers per frame from DDR buffers `left`, `right`
 *   camera_roles.h -> input_camera.c  two cameras, enabled once, sending frame after frame
 *
 * Each source checks it is compiled against its own roles header. Messages
 * are printed prefixed with PIPE_NAME.
 */
#ifndef STEREO_PIPELINE_INPUT_H
#define STEREO_PIPELINE_INPUT_H

#include <stdbool.h>
#include <stdint.h>

/* Before anything is set up: 0 if a width x height frame can come in, else
 * BSP_EXIT_USAGE after saying why. */
int input_check_size(uint32_t width, uint32_t height);

/* Where the images come from, for the settings line (" left 0x... right 0x..."). */
void input_print_source(void);

/* Engines and interrupts (gic_init has run): 0, or -1 (a DMA reset timed out
 * or the frame is longer than a length register). */
int input_setup(uint32_t width, uint32_t height);

/* Starts frame `frame`'s input (`last`: the run's last frame), with IRQs
 * masked, after the blocks started. Sets *from to the tick the frame's time
 * counts from when this input starts the clock (the DMAs: every frame; the
 * cameras: at their enable), else leaves it (the previous frame's
 * completion). 0, or -1 after saying why. */
int input_start_frame(unsigned frame, bool last, uint64_t *from);

/* While waiting for the frame: the input has failed (the wait ends), is still
 * in flight, or is done. */
typedef enum { INPUT_FAILED, INPUT_BUSY, INPUT_DONE } input_state_t;
input_state_t input_state(void);

/* After the wait: 0, or -1 after printing what failed. */
int input_end_frame(unsigned frame);

/* Printed at the end of a frame's time line, e.g. its lost pixels (may print nothing). */
void input_print_frame(void);

/* After the last frame, or a failed one: stops the input. */
void input_stop(void);

/* With every frame done: prints the summary from the first frame's time and
 * the sum of the later ones', returns 0 if the run passed, else 1 after
 * saying why. */
int input_summary(unsigned frames, uint64_t first_ticks, uint64_t later_ticks);

#endif
