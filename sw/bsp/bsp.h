/* Board support: start-up hooks, console, interrupt masking, exit. */
#ifndef STEREOVP_BSP_BSP_H
#define STEREOVP_BSP_BSP_H

#include "drivers/uart/uart.h"

/* Exit status the BSP uses when the firmware takes an unexpected exception. */
#define BSP_EXIT_EXCEPTION 134
/* Exit status for a command line the firmware cannot take (too long, too many
 * arguments); apps use it for bad arguments too. */
#define BSP_EXIT_USAGE 2

/* Command line (semihosting SYS_GET_CMDLINE): buffer size including the NUL,
 * and the most arguments main() can get, argv[0] included. */
#define BSP_CMDLINE_MAX 4096u
#define BSP_ARGV_MAX 64

/* Called by start.S after constructors: fetches the command line, splits it
 * and returns main(argc, argv), or BSP_EXIT_USAGE if it cannot. */
int bsp_start_main(void);

/* Called by start.S before constructors and main: brings up the console. */
void bsp_init(void);

/* The UART behind stdin/stdout/stderr. */
extern uart_t bsp_console;

/* Write a string straight to the console UART, bypassing stdio (safe in handlers). */
void bsp_console_puts(const char *s);
void bsp_console_puthex(uint64_t value, unsigned digits);  /* 1..16 hex digits */

/* PSTATE.I: mask / unmask IRQs at EL1. The ISB makes the unmasking take
 * effect before the next instruction, so a pending IRQ is taken right here. */
static inline void bsp_irq_enable(void) { __asm__ volatile("msr daifclr, #2\n\tisb" ::: "memory"); }
static inline void bsp_irq_disable(void) { __asm__ volatile("msr daifset, #2" ::: "memory"); }

/* Wait for an interrupt. Call with IRQs masked and unmask afterwards to wait
 * without missing one that arrives between the check and the WFI. */
static inline void bsp_wfi(void) { __asm__ volatile("dsb sy\n\twfi" ::: "memory"); }

/* IRQ entry hook called by bsp/vectors.S; the GIC driver provides it. */
void bsp_irq_dispatch(void);

#endif
