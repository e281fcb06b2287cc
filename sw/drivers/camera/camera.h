/*
 * Camera input (catalog block camera_input): a camera in front of a PL
 * receiver whose stream is a cross-clock FIFO into the PL clock. The camera
 * cannot be held back: a pixel arriving while the FIFO is full is lost
 * (counted in LOST, flagged in the sticky STATUS.OVERFLOW), so whatever reads
 * the stream must be running before camera_enable.
 */
#ifndef STEREOVP_DRIVERS_CAMERA_H
#define STEREOVP_DRIVERS_CAMERA_H

#include <stdbool.h>
#include <stdint.h>

typedef struct {
    uintptr_t base;
} camera_t;

void camera_init(camera_t *cam, uintptr_t base);

/* Starts the raster at once (the first frame begins at the write). */
void camera_enable(const camera_t *cam);
/* Stops after the frame being sent; the counters keep their values. */
void camera_disable(const camera_t *cam);
/* STATUS.RUNNING: a frame is being sent (from its first pixel to its last). */
bool camera_running(const camera_t *cam);

/* The sensor's size (the WIDTH and HEIGHT registers). */
uint32_t camera_width(const camera_t *cam);
uint32_t camera_height(const camera_t *cam);

/* Frames sent and pixels lost since reset. */
uint32_t camera_frames(const camera_t *cam);
uint32_t camera_lost(const camera_t *cam);

/* STATUS.OVERFLOW: a pixel was lost since the last camera_clear_overflow. */
bool camera_overflow(const camera_t *cam);
void camera_clear_overflow(const camera_t *cam);

#endif
