/* Prints a greeting naming the SoC from soc.h and how long it took. Exit status 0. */
#include <inttypes.h>
#include <stdio.h>

#include "drivers/timer/timer.h"
#include "soc.h"

#define HELLO_EXIT_CODE 0

int main(void)
{
    uint64_t start = timer_ticks();
    printf("Hello from stereovp on %s (%" PRIu64 " MHz Cortex-A53, UART0 at 0x%08" PRIx64 ")\n",
           SOC_PLATFORM_NAME, (uint64_t)(SOC_CPU_FREQUENCY_HZ / 1000000u), (uint64_t)SOC_UART0_BASE);
    uint64_t end = timer_ticks();
    printf("simulated time: %" PRIu64 " us since reset, printf took %" PRIu64 " ns\n",
           timer_ticks_to_us(end), timer_ticks_to_ns(end - start));
    return HELLO_EXIT_CODE;
}
