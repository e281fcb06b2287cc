/* The SDK example: prints where it runs, counts to ten with the generic
 * timer between lines, and exits with the number of lines it printed. */
#include <stdint.h>
#include <stdio.h>

#include "drivers/timer/timer.h"
#include "soc.h"

int main(void)
{
    unsigned lines = 0;
    printf("sdk_example on %s: UART0 at 0x%08lx\n", SOC_PLATFORM_NAME, (unsigned long)SOC_UART0_BASE);
    lines++;
    for (unsigned i = 1; i <= 3; i++) {
        timer_delay_us(10);
        printf("sdk_example: tick %u at %llu us\n", i, (unsigned long long)timer_now_us());
        lines++;
    }
    return (int)lines;
}
