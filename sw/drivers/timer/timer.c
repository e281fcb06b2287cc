#include "drivers/timer/timer.h"

#include "bsp/bsp.h"
#include "drivers/gic/gic.h"

#define NS_PER_S 1000000000ull
#define US_PER_S 1000000ull

static volatile bool fired;
static timer_callback_t user_callback;
static void *user_context;

static uint64_t scale(uint64_t value, uint64_t mul, uint64_t div)
{
    /* value * mul / div without overflowing for long uptimes */
    return (value / div) * mul + (value % div) * mul / div;
}

uint64_t timer_ticks_to_ns(uint64_t ticks) { return scale(ticks, NS_PER_S, timer_frequency()); }
uint64_t timer_ticks_to_us(uint64_t ticks) { return scale(ticks, US_PER_S, timer_frequency()); }
uint64_t timer_us_to_ticks(uint64_t us) { return scale(us, timer_frequency(), US_PER_S); }

void timer_delay_us(uint64_t us)
{
    uint64_t start = timer_ticks();
    uint64_t ticks = timer_us_to_ticks(us);
    while (timer_ticks() - start < ticks) {
    }
}

static void write_ctl(uint64_t ctl)
{
    __asm__ volatile("msr cntp_ctl_el0, %0\n\tisb" ::"r"(ctl) : "memory");
}

static void timer_irq_handler(unsigned irq, void *context)
{
    (void)irq;
    (void)context;
    write_ctl(TIMER_CTL_IMASK);  /* disable: the PPI is level-sensitive */
    fired = true;
    if (user_callback)
        user_callback(user_context);
}

void timer_irq_init(unsigned ppi)
{
    write_ctl(TIMER_CTL_IMASK);
    gic_connect(ppi, timer_irq_handler, NULL);
    gic_enable(ppi);
}

void timer_set_callback(timer_callback_t callback, void *context)
{
    user_context = context;
    user_callback = callback;
}

void timer_oneshot_ticks(uint64_t ticks)
{
    uint64_t deadline = timer_ticks() + ticks;
    fired = false;
    __asm__ volatile("msr cntp_cval_el0, %0" ::"r"(deadline) : "memory");
    write_ctl(TIMER_CTL_ENABLE);
}

void timer_cancel(void)
{
    write_ctl(TIMER_CTL_IMASK);
}

bool timer_expired(void)
{
    return fired;
}

void timer_sleep_us(uint64_t us)
{
    bsp_irq_disable();
    timer_oneshot_ticks(timer_us_to_ticks(us));
    while (!fired) {
        bsp_wfi();          /* wakes on the pending IRQ even while masked */
        bsp_irq_enable();   /* take it */
        bsp_irq_disable();
    }
    bsp_irq_enable();
}
