/* ARM semihosting (AArch64: HLT #0xF000), the calls the BSP needs. */
#ifndef STEREOVP_BSP_SEMIHOST_H
#define STEREOVP_BSP_SEMIHOST_H

#include <stdint.h>

#define SEMIHOST_SYS_GET_CMDLINE 0x15u
#define SEMIHOST_SYS_EXIT 0x18u
#define SEMIHOST_ADP_STOPPED_APPLICATION_EXIT 0x20026u

static inline uint64_t semihost_call(uint64_t op, uint64_t arg)
{
    register uint64_t x0 __asm__("x0") = op;
    register uint64_t x1 __asm__("x1") = arg;
    __asm__ volatile("hlt #0xf000" : "+r"(x0) : "r"(x1) : "memory");
    return x0;
}

#endif
