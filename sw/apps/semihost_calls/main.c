/*
 * Exercises the ARM semihosting calls the VP implements, through a shim of
 * its own (the calls are what is under test, not the BSP):
 * SYS_WRITEC, SYS_WRITE0, SYS_WRITE, SYS_CLOCK, SYS_ELAPSED, SYS_TICKFREQ,
 * then SYS_EXIT_EXTENDED with SEMIHOST_CALLS_EXIT_CODE. All output goes
 * through semihosting (fd 1 for SYS_WRITE), none through the UART.
 */
#include <inttypes.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>

#define SYS_WRITEC 0x03u
#define SYS_WRITE0 0x04u
#define SYS_WRITE 0x05u
#define SYS_CLOCK 0x10u
#define SYS_EXIT_EXTENDED 0x20u
#define SYS_ELAPSED 0x30u
#define SYS_TICKFREQ 0x31u
#define ADP_STOPPED_APPLICATION_EXIT 0x20026u

#define SEMIHOST_STDOUT 1u
#define SEMIHOST_CALLS_EXIT_CODE 23
#define BUSY_LOOP_ITERATIONS 1000000u

static uint64_t semihost(uint64_t op, uint64_t arg)
{
    register uint64_t x0 __asm__("x0") = op;
    register uint64_t x1 __asm__("x1") = arg;
    __asm__ volatile("hlt #0xf000" : "+r"(x0) : "r"(x1) : "memory");
    return x0;
}

static void write0(const char *s)
{
    semihost(SYS_WRITE0, (uintptr_t)s);
}

__attribute__((format(printf, 1, 2))) static void report(const char *format, ...)
{
    char line[128];
    va_list args;
    va_start(args, format);
    vsnprintf(line, sizeof line, format, args);
    va_end(args);
    write0(line);
}

int main(void)
{
    static const char writec_text[] = "WRITEC ok\n";
    for (const char *p = writec_text; *p; p++)
        semihost(SYS_WRITEC, (uintptr_t)p);

    write0("WRITE0 ok\n");

    static const char write_text[] = "WRITE ok\n";
    uint64_t block[3] = {SEMIHOST_STDOUT, (uintptr_t)write_text, sizeof write_text - 1};
    uint64_t not_written = semihost(SYS_WRITE, (uintptr_t)block);
    report("WRITE returned %" PRIu64 " (bytes not written)\n", not_written);

    uint64_t clock0 = semihost(SYS_CLOCK, 0);
    uint64_t elapsed0 = 0;
    uint64_t status0 = semihost(SYS_ELAPSED, (uintptr_t)&elapsed0);
    for (volatile uint32_t i = 0; i < BUSY_LOOP_ITERATIONS; i++) {
    }
    uint64_t clock1 = semihost(SYS_CLOCK, 0);
    uint64_t elapsed1 = 0;
    uint64_t status1 = semihost(SYS_ELAPSED, (uintptr_t)&elapsed1);
    uint64_t tickfreq = semihost(SYS_TICKFREQ, 0);

    report("CLOCK %" PRIu64 " -> %" PRIu64 " centiseconds\n", clock0, clock1);
    report("ELAPSED status %" PRId64 " / %" PRId64 "\n", (int64_t)status0, (int64_t)status1);
    report("ELAPSED %" PRIu64 " -> %" PRIu64 " ticks\n", elapsed0, elapsed1);
    report("TICKFREQ %" PRIu64 " Hz\n", tickfreq);
    if (tickfreq != 0 && tickfreq != UINT64_MAX)
        report("busy loop took %" PRIu64 " us\n", (elapsed1 - elapsed0) * 1000000u / tickfreq);

    write0("exiting via SYS_EXIT_EXTENDED\n");
    uint64_t exit_block[2] = {ADP_STOPPED_APPLICATION_EXIT, SEMIHOST_CALLS_EXIT_CODE};
    semihost(SYS_EXIT_EXTENDED, (uintptr_t)exit_block);
    return 1;  /* only if SYS_EXIT_EXTENDED returned */
}
