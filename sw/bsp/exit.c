/*
 * _exit for picolibc's exit()/abort(): drain the console, then report the
 * status to the debugger/VP with semihosting SYS_EXIT. On AArch64 SYS_EXIT
 * takes a {reason, subcode} block, so the full status reaches the host
 * (picolibc's own semihost _exit only keeps zero/non-zero without
 * SYS_EXIT_EXTENDED, whose probe needs SYS_OPEN).
 */
#include <unistd.h>

#include "bsp/bsp.h"
#include "bsp/semihost.h"

void _exit(int status)
{
    uart_flush(&bsp_console);
    uint64_t block[2] = {SEMIHOST_ADP_STOPPED_APPLICATION_EXIT, (uint64_t)(int64_t)status};
    semihost_call(SEMIHOST_SYS_EXIT, (uint64_t)(uintptr_t)block);
    for (;;)
        bsp_wfi();  /* no debugger attached: stop here */
}
