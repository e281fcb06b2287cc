/*
 * Stereo DVS event source (catalog block dvs_stereo): two sensors sending
 * their recording as 64-bit AER words (docs/EVENTS.md), one stream per eye,
 * each word when its time stamp is due after dvs_enable. The sensors can be
 * held back (a full stream makes them wait, counted in STALLS), so whatever
 * reads the streams may start after dvs_enable, at the cost of late words.
 */
#ifndef STEREOVP_DRIVERS_DVS_H
#define STEREOVP_DRIVERS_DVS_H

#include <stdbool.h>
#include <stdint.h>

typedef struct {
    uintptr_t base;
} dvs_t;

void dvs_init(dvs_t *dvs, uintptr_t base);

/* Starts the recording: its time 0 is this write. The counters restart. */
void dvs_enable(const dvs_t *dvs);
/* Stops it: the words due so far are sent, then END on both streams at once. */
void dvs_disable(const dvs_t *dvs);
/* STATUS.RUNNING: the recording is being sent. */
bool dvs_running(const dvs_t *dvs);
/* STATUS.DONE: END was sent on both streams (after the recording, or dvs_disable). */
bool dvs_done(const dvs_t *dvs);

/* Events sent on each stream, and those that waited for room, since dvs_enable. */
uint32_t dvs_events_left(const dvs_t *dvs);
uint32_t dvs_events_right(const dvs_t *dvs);
uint32_t dvs_stalls(const dvs_t *dvs);

/* The sensor's size, and the recording's length in microseconds (END's time). */
uint32_t dvs_width(const dvs_t *dvs);
uint32_t dvs_height(const dvs_t *dvs);
uint32_t dvs_duration_us(const dvs_t *dvs);

#endif
