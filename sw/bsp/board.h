/*
 * The one place where the BSP takes platform facts from the generated soc.h.
 * Drivers take bases and clocks as arguments; apps and the BSP pass these.
 */
#ifndef STEREOVP_BSP_BOARD_H
#define STEREOVP_BSP_BOARD_H

#include "soc.h"

/* Console: UART0 at 115200 8N1. */
#define BOARD_CONSOLE_UART_BASE SOC_UART0_BASE
#define BOARD_CONSOLE_UART_REF_HZ SOC_UART0_REF_CLOCK
#define BOARD_CONSOLE_BAUD 115200u

/* GIC-400: distributor and CPU interface windows. */
#define BOARD_GIC_DIST_BASE SOC_GIC_BASE
#define BOARD_GIC_CPU_BASE SOC_GIC_CPU_INTERFACE_BASE

/* Generic timer: EL1 non-secure physical timer PPI. */
#define BOARD_TIMER_IRQ SOC_CPU_TIMER_IRQ

#endif
