/*
 * AArch64 exception vector table of the BSP's EL (VBAR_EL1 or VBAR_EL3, see
 * bsp_el.h; 2 KiB aligned, 16 entries of 0x80 bytes).
 *
 *  - IRQ from the current EL with SP_ELx (VBAR + 0x280), the only one the
 *    firmware runs with: saves the caller-saved integer and FP/SIMD registers
 *    plus ELR/SPSR, calls bsp_irq_dispatch() (provided by the GIC driver),
 *    restores and ERETs. Handlers run with interrupts masked (no nesting).
 *  - Every other entry (synchronous, FIQ, SError, and anything from SP_EL0 or
 *    a lower EL) saves the full integer context in a struct
 *    bsp_exception_frame and calls bsp_exception_handler(kind, frame).
 *    That reports the syndrome and exits, unless the application's
 *    bsp_exception_hook() handled the exception: then the context is
 *    restored (with the frame's ELR, which the hook may move on) and the
 *    code ERETs.
 */
#include "bsp/bsp_el.h"
#include "bsp/exception_frame.h"

    .macro vector_unexpected kind
    .balign 0x80
    sub     sp, sp, #BSP_EXC_FRAME_SIZE
    stp     x0, x1, [sp, #0]
    mov     x0, #\kind
    b       bsp_exception_entry
    .endm

    .macro vector_irq
    .balign 0x80
    b       bsp_irq_entry
    .endm

    .section .text.vectors, "ax"
    .balign 0x800
    .global __vectors_start
__vectors_start:
    /* Current EL with SP_EL0 */
    vector_unexpected 0
    vector_unexpected 1
    vector_unexpected 2
    vector_unexpected 3
    /* Current EL with SP_ELx */
    vector_unexpected 4
    vector_irq
    vector_unexpected 6
    vector_unexpected 7
    /* Lower EL, AArch64 */
    vector_unexpected 8
    vector_unexpected 9
    vector_unexpected 10
    vector_unexpected 11
    /* Lower EL, AArch32 */
    vector_unexpected 12
    vector_unexpected 13
    vector_unexpected 14
    vector_unexpected 15
    .balign 0x80

/* x0 = vector kind, x0/x1 already saved at [sp]. */
    .type bsp_exception_entry, %function
bsp_exception_entry:
    stp     x2, x3, [sp, #16]
    stp     x4, x5, [sp, #32]
    stp     x6, x7, [sp, #48]
    stp     x8, x9, [sp, #64]
    stp     x10, x11, [sp, #80]
    stp     x12, x13, [sp, #96]
    stp     x14, x15, [sp, #112]
    stp     x16, x17, [sp, #128]
    stp     x18, x19, [sp, #144]
    stp     x20, x21, [sp, #160]
    stp     x22, x23, [sp, #176]
    stp     x24, x25, [sp, #192]
    stp     x26, x27, [sp, #208]
    stp     x28, x29, [sp, #224]
    add     x1, sp, #BSP_EXC_FRAME_SIZE
    stp     x30, x1, [sp, #240]             /* x30, sp before the exception */
    mrs     x1, BSP_REG(elr)
    mrs     x2, BSP_REG(spsr)
    stp     x1, x2, [sp, #BSP_EXC_FRAME_ELR]
    mrs     x1, BSP_REG(esr)
    mrs     x2, BSP_REG(far)
    stp     x1, x2, [sp, #BSP_EXC_FRAME_ESR]
    mov     x1, sp
    bl      bsp_exception_handler           /* returns only if the hook handled it */
    ldp     x1, x2, [sp, #BSP_EXC_FRAME_ELR]
    msr     BSP_REG(elr), x1
    msr     BSP_REG(spsr), x2
    ldp     x0, x1, [sp, #0]
    ldp     x2, x3, [sp, #16]
    ldp     x4, x5, [sp, #32]
    ldp     x6, x7, [sp, #48]
    ldp     x8, x9, [sp, #64]
    ldp     x10, x11, [sp, #80]
    ldp     x12, x13, [sp, #96]
    ldp     x14, x15, [sp, #112]
    ldp     x16, x17, [sp, #128]
    ldp     x18, x19, [sp, #144]
    ldp     x20, x21, [sp, #160]
    ldp     x22, x23, [sp, #176]
    ldp     x24, x25, [sp, #192]
    ldp     x26, x27, [sp, #208]
    ldp     x28, x29, [sp, #224]
    ldr     x30, [sp, #240]
    add     sp, sp, #BSP_EXC_FRAME_SIZE
    eret
    .size bsp_exception_entry, . - bsp_exception_entry

#define IRQ_FRAME_SIZE  576                 /* 20 x-regs, ELR/SPSR, FPCR/FPSR, 24 q-regs */
#define IRQ_FRAME_Q     192

    .type bsp_irq_entry, %function
bsp_irq_entry:
    sub     sp, sp, #IRQ_FRAME_SIZE
    stp     x0, x1, [sp, #0]
    stp     x2, x3, [sp, #16]
    stp     x4, x5, [sp, #32]
    stp     x6, x7, [sp, #48]
    stp     x8, x9, [sp, #64]
    stp     x10, x11, [sp, #80]
    stp     x12, x13, [sp, #96]
    stp     x14, x15, [sp, #112]
    stp     x16, x17, [sp, #128]
    stp     x18, x30, [sp, #144]
    mrs     x0, BSP_REG(elr)
    mrs     x1, BSP_REG(spsr)
    stp     x0, x1, [sp, #160]
    mrs     x0, fpcr
    mrs     x1, fpsr
    stp     x0, x1, [sp, #176]
    add     x0, sp, #IRQ_FRAME_Q
    stp     q0, q1, [x0, #0]
    stp     q2, q3, [x0, #32]
    stp     q4, q5, [x0, #64]
    stp     q6, q7, [x0, #96]
    stp     q16, q17, [x0, #128]
    stp     q18, q19, [x0, #160]
    stp     q20, q21, [x0, #192]
    stp     q22, q23, [x0, #224]
    stp     q24, q25, [x0, #256]
    stp     q26, q27, [x0, #288]
    stp     q28, q29, [x0, #320]
    stp     q30, q31, [x0, #352]

    bl      bsp_irq_dispatch

    add     x0, sp, #IRQ_FRAME_Q
    ldp     q0, q1, [x0, #0]
    ldp     q2, q3, [x0, #32]
    ldp     q4, q5, [x0, #64]
    ldp     q6, q7, [x0, #96]
    ldp     q16, q17, [x0, #128]
    ldp     q18, q19, [x0, #160]
    ldp     q20, q21, [x0, #192]
    ldp     q22, q23, [x0, #224]
    ldp     q24, q25, [x0, #256]
    ldp     q26, q27, [x0, #288]
    ldp     q28, q29, [x0, #320]
    ldp     q30, q31, [x0, #352]
    ldp     x0, x1, [sp, #176]
    msr     fpcr, x0
    msr     fpsr, x1
    ldp     x0, x1, [sp, #160]
    msr     BSP_REG(elr), x0
    msr     BSP_REG(spsr), x1
    ldp     x0, x1, [sp, #0]
    ldp     x2, x3, [sp, #16]
    ldp     x4, x5, [sp, #32]
    ldp     x6, x7, [sp, #48]
    ldp     x8, x9, [sp, #64]
    ldp     x10, x11, [sp, #80]
    ldp     x12, x13, [sp, #96]
    ldp     x14, x15, [sp, #112]
    ldp     x16, x17, [sp, #128]
    ldp     x18, x30, [sp, #144]
    add     sp, sp, #IRQ_FRAME_SIZE
    eret
    .size bsp_irq_entry, . - bsp_irq_entry
