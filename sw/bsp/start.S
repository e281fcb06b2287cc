/*
 * Reset entry of the stereovp firmware (AArch64, MMU and caches off).
 *
 * Core 0 continues, every other core parks in WFE. With BSP_EL 1 (bsp_el.h):
 * if entered at EL3 or EL2 the code drops to EL1h (AArch64); at EL1 it goes
 * straight on. With BSP_EL 3 it must be entered at EL3 and stays there, with
 * IRQ and FIQ routed to EL3 (SCR_EL3) and EL1 in AArch64; entered lower it
 * exits with BSP_EXIT_WRONG_EL through semihosting. Then: FP/SIMD on, SP
 * from the linker script, BSS cleared, TLS pointer set (picolibc keeps errno
 * in TLS), VBAR_ELx installed, constructors, then main(argc, argv) from the
 * semihosting command line (bsp/args.c) and exit(main's return value).
 */
#include "bsp/bsp_el.h"

#define MPIDR_AFF_MASK      0xFFFFFF        /* Aff2:Aff1:Aff0 */
#define SCR_EL3_VALUE       0x430           /* RW (EL1 is AArch64), RES1 bits 5:4; secure EL1 */
#define HCR_EL2_RW          (1 << 31)       /* EL1 is AArch64 */
#define CNTHCTL_EL1PCEN_PCTEN 0x3           /* EL1 may use the physical counter and timer */
#define CPTR_EL2_RES1       0x33FF          /* TFP = 0: no FP/SIMD traps */
#define SPSR_EL1H_MASKED    0x3C5           /* EL1h, D, A, I, F masked */
#define SCTLR_EL1_VALUE     0x30D00800      /* RES1 bits only: MMU, caches, alignment checks off */
#define CPACR_EL1_FPEN      (3 << 20)       /* no FP/SIMD traps at EL1/EL0 */
#define SCR_EL3_AT_EL3      0x436           /* RW, RES1 bits 5:4, IRQ and FIQ to EL3; Secure */
#define SCTLR_EL3_VALUE     0x30C50830      /* RES1 bits only: MMU, caches, alignment checks off */
#define SEMIHOST_SYS_WRITE0 0x04
#define SEMIHOST_SYS_EXIT_EXTENDED 0x20

    .section .text.boot, "ax"
    .global _start
    .type _start, %function
_start:
    mrs     x0, mpidr_el1
    and     x0, x0, #MPIDR_AFF_MASK
    cbnz    x0, .Lpark

    mrs     x0, CurrentEL
    ubfx    x0, x0, #2, #2
    cmp     x0, #3
#if BSP_EL == 3
    b.eq    .Lat_el3
    adr     x1, .Lwrong_el_text
    mov     x0, #SEMIHOST_SYS_WRITE0
    hlt     #0xf000
    adr     x1, .Lwrong_el_exit
    mov     x0, #SEMIHOST_SYS_EXIT_EXTENDED
    hlt     #0xf000
    b       .Lpark

.Lat_el3:
    msr     daifset, #0xf
    mov     x0, #SCR_EL3_AT_EL3
    msr     scr_el3, x0
    msr     cptr_el3, xzr                   /* no FP/SIMD traps */
    ldr     x0, =SCTLR_EL3_VALUE
    msr     sctlr_el3, x0
    isb
    b       .Lrun
#else
    b.eq    .Lfrom_el3
    cmp     x0, #2
    b.eq    .Lfrom_el2
    cmp     x0, #1
    b.eq    .Lel1
    b       .Lpark                          /* EL0: cannot boot from here */

.Lfrom_el3:
    mov     x0, #SCR_EL3_VALUE
    msr     scr_el3, x0
    msr     cptr_el3, xzr
    mov     x0, #SPSR_EL1H_MASKED
    msr     spsr_el3, x0
    adr     x0, .Lel1
    msr     elr_el3, x0
    eret

.Lfrom_el2:
    mov     x0, #HCR_EL2_RW
    msr     hcr_el2, x0
    mrs     x0, cnthctl_el2
    orr     x0, x0, #CNTHCTL_EL1PCEN_PCTEN
    msr     cnthctl_el2, x0
    msr     cntvoff_el2, xzr
    mov     x0, #CPTR_EL2_RES1
    msr     cptr_el2, x0
    mov     x0, #SPSR_EL1H_MASKED
    msr     spsr_el2, x0
    adr     x0, .Lel1
    msr     elr_el2, x0
    eret

.Lel1:
    msr     daifset, #0xf
    ldr     x0, =SCTLR_EL1_VALUE
    msr     sctlr_el1, x0
    mov     x0, #CPACR_EL1_FPEN
    msr     cpacr_el1, x0
    isb
#endif

.Lrun:
    msr     spsel, #1
    ldr     x0, =__stack_top
    mov     sp, x0
    mov     x29, xzr
    mov     x30, xzr

    ldr     x0, =__vectors_start
    msr     BSP_REG(vbar), x0
    isb

    /* Zero .tbss and .bss (16-byte aligned bounds from the linker script). */
    ldr     x0, =__bss_start
    ldr     x1, =__bss_end
1:  cmp     x0, x1
    b.hs    2f
    stp     xzr, xzr, [x0], #16
    b       1b
2:
    /* TLS variant 1: TPIDR_EL0 points at the TCB just below the TLS block. */
    ldr     x0, =__tls_base
    ldr     x1, =__arm64_tls_tcb_offset
    sub     x0, x0, x1
    msr     tpidr_el0, x0

    bl      bsp_init
    bl      __libc_init_array
    bl      bsp_start_main                  /* main(argc, argv) */
    bl      exit                            /* atexit, destructors, then _exit */

.Lpark:
    wfe
    b       .Lpark
    .size _start, . - _start

#if BSP_EL == 3
    .balign 8
.Lwrong_el_exit:                            /* {ADP_Stopped_ApplicationExit, status} */
    .quad   0x20026, BSP_EXIT_WRONG_EL
.Lwrong_el_text:
    .asciz  "BSP built for EL3 entered below EL3 (run with cpu.start_el = 3)\n"
    .balign 4
#endif
