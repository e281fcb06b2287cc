/*
 * Generic timer + GIC: sleeps in WFI on one-shot timer interrupts for a few
 * durations and prints what the counter measured. Exit 0 if every sleep
 * lasted at least its request and at most TIMER_IRQ_SLACK_US longer.
 */
#include <inttypes.h>
#include <stdio.h>

#include "bsp/board.h"
#include "bsp/bsp.h"
#include "drivers/gic/gic.h"
#include "drivers/timer/timer.h"

#ifndef TIMER_IRQ_SLACK_US
#define TIMER_IRQ_SLACK_US 50u  /* IRQ latency allowed on top of each sleep */
#endif

static const uint32_t sleeps_ms[] = {1, 2, 5, 10};

int main(void)
{
    gic_init(BOARD_GIC_DIST_BASE, BOARD_GIC_CPU_BASE);
    timer_irq_init(BOARD_TIMER_IRQ);
    bsp_irq_enable();

    printf("timer_irq: CNTFRQ_EL0 = %" PRIu64 " Hz\n", timer_frequency());
    int failures = 0;
    for (unsigned i = 0; i < sizeof sleeps_ms / sizeof sleeps_ms[0]; i++) {
        uint64_t request_us = (uint64_t)sleeps_ms[i] * 1000u;
        uint64_t start = timer_ticks();
        timer_sleep_us(request_us);
        uint64_t slept_us = timer_ticks_to_us(timer_ticks() - start);
        int ok = slept_us >= request_us && slept_us <= request_us + TIMER_IRQ_SLACK_US;
        printf("timer_irq: sleep %" PRIu32 " ms took %" PRIu64 " us %s\n", sleeps_ms[i], slept_us,
               ok ? "ok" : "OUT OF RANGE");
        failures += !ok;
    }
    if (gic_unhandled_count() != 0) {
        printf("timer_irq: %u interrupts without a handler\n", gic_unhandled_count());
        failures++;
    }
    printf("timer_irq: %s\n", failures ? "FAIL" : "PASS");
    return failures ? 1 : 0;
}
