/*
 * ARM generic timer (architected, system-register access): the physical
 * counter for time stamps and the EL1 physical timer (CNTP_*_EL0) for
 * one-shot interrupts and sleeping in WFI.
 */
#ifndef STEREOVP_DRIVERS_TIMER_H
#define STEREOVP_DRIVERS_TIMER_H

#include <stdbool.h>
#include <stdint.h>

/* CNTP_CTL_EL0 bits (Arm ARM D13.8). */
#define TIMER_CTL_ENABLE (1u << 0)
#define TIMER_CTL_IMASK (1u << 1)
#define TIMER_CTL_ISTATUS (1u << 2)

static inline uint64_t timer_frequency(void)
{
    uint64_t f;
    __asm__ volatile("mrs %0, cntfrq_el0" : "=r"(f));
    return f;
}

static inline uint64_t timer_ticks(void)
{
    uint64_t t;
    __asm__ volatile("isb\n\tmrs %0, cntpct_el0" : "=r"(t)::"memory");
    return t;
}

uint64_t timer_ticks_to_ns(uint64_t ticks);
uint64_t timer_ticks_to_us(uint64_t ticks);
uint64_t timer_us_to_ticks(uint64_t us);

static inline uint64_t timer_now_ns(void) { return timer_ticks_to_ns(timer_ticks()); }
static inline uint64_t timer_now_us(void) { return timer_ticks_to_us(timer_ticks()); }

/* Spin on the counter (no interrupts needed). */
void timer_delay_us(uint64_t us);

/* Interrupt-driven part: connects and enables the timer PPI in the GIC
 * (gic_init must have run). The callback, if any, runs in IRQ context. */
typedef void (*timer_callback_t)(void *context);
void timer_irq_init(unsigned ppi);
void timer_set_callback(timer_callback_t callback, void *context);

/* Program a one-shot expiry `ticks` from now (CNTP_CVAL_EL0), or cancel it. */
void timer_oneshot_ticks(uint64_t ticks);
void timer_cancel(void);
bool timer_expired(void);  /* one-shot fired since the last timer_oneshot_ticks */

/* Sleep in WFI until a one-shot `us` from now has fired (PSTATE.I is
 * unmasked on return). Needs timer_irq_init. */
void timer_sleep_us(uint64_t us);

#endif
