/*
 * The exception level the BSP runs the application at, and the system
 * registers of that level. BSP_EL is 1 (default: entered at EL1, EL2 or EL3,
 * the BSP drops to EL1h) or 3 (entered at EL3 as on a ZynqMP board, the BSP
 * stays there with IRQ and FIQ routed to EL3). Usable from C and assembler.
 */
#ifndef STEREOVP_BSP_BSP_EL_H
#define STEREOVP_BSP_BSP_EL_H

#ifndef BSP_EL
#define BSP_EL 1
#endif

#if BSP_EL == 3
#define BSP_REG(name) name##_el3
#define BSP_EL_NAME "EL3"
#elif BSP_EL == 1
#define BSP_REG(name) name##_el1
#define BSP_EL_NAME "EL1"
#else
#error "BSP_EL must be 1 or 3"
#endif

/* Exit status when a BSP built for EL3 is entered below EL3. */
#define BSP_EXIT_WRONG_EL 135

#endif
