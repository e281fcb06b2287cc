/*
 * Report an unexpected exception on the console and exit with
 * BSP_EXIT_EXCEPTION. Uses the UART directly (not stdio): the exception may
 * have been taken inside printf.
 */
#include <stdlib.h>

#include "bsp/bsp.h"
#include "bsp/bsp_el.h"
#include "bsp/exception_frame.h"

#define ESR_EC_SHIFT 26
#define ESR_EC_MASK 0x3Fu
#define ESR_ISS_MASK 0x1FFFFFFu

static const char *const vector_names[16] = {
    "synchronous (SP_EL0)", "IRQ (SP_EL0)", "FIQ (SP_EL0)", "SError (SP_EL0)",
    "synchronous", "IRQ", "FIQ", "SError",
    "synchronous (lower EL, AArch64)", "IRQ (lower EL, AArch64)",
    "FIQ (lower EL, AArch64)", "SError (lower EL, AArch64)",
    "synchronous (lower EL, AArch32)", "IRQ (lower EL, AArch32)",
    "FIQ (lower EL, AArch32)", "SError (lower EL, AArch32)",
};

static const char *exception_class_name(unsigned ec)
{
    switch (ec) {
    case 0x00: return "unknown reason (undefined instruction)";
    case 0x01: return "trapped WFI/WFE";
    case 0x07: return "FP/SIMD access trapped";
    case 0x0E: return "illegal execution state";
    case 0x15: return "SVC in AArch64";
    case 0x18: return "trapped MSR/MRS/system instruction";
    case 0x20: return "instruction abort from a lower EL";
    case 0x21: return "instruction abort (same EL)";
    case 0x22: return "PC alignment fault";
    case 0x24: return "data abort from a lower EL";
    case 0x25: return "data abort (same EL)";
    case 0x26: return "SP alignment fault";
    case 0x2C: return "floating-point exception";
    case 0x2F: return "SError interrupt";
    case 0x30: return "breakpoint from a lower EL";
    case 0x31: return "breakpoint (same EL)";
    case 0x3C: return "BRK instruction";
    default: return "other";
    }
}

static void print_reg(const char *name, uint64_t value)
{
    bsp_console_puts(name);
    bsp_console_puthex(value, 16);
    bsp_console_puts("\n");
}

__attribute__((weak)) int bsp_exception_hook(unsigned kind, struct bsp_exception_frame *frame)
{
    (void)kind;
    (void)frame;
    return 0;
}

void bsp_exception_handler(unsigned kind, struct bsp_exception_frame *frame)
{
    if (bsp_exception_hook(kind, frame))
        return;
    unsigned ec = (unsigned)(frame->esr >> ESR_EC_SHIFT) & ESR_EC_MASK;

    bsp_console_puts("\n*** unexpected exception: ");
    bsp_console_puts(kind < 16 ? vector_names[kind] : "?");
    bsp_console_puts("\n*** exception class ");
    bsp_console_puthex(ec, 2);
    bsp_console_puts(": ");
    bsp_console_puts(exception_class_name(ec));
    bsp_console_puts("\n");
    print_reg("ESR_" BSP_EL_NAME "  = ", frame->esr);
    print_reg("ISS      = ", frame->esr & ESR_ISS_MASK);
    print_reg("ELR_" BSP_EL_NAME "  = ", frame->elr);
    print_reg("FAR_" BSP_EL_NAME "  = ", frame->far);
    print_reg("SPSR_" BSP_EL_NAME " = ", frame->spsr);
    print_reg("SP       = ", frame->sp);
    print_reg("LR (x30) = ", frame->x[30]);
    _Exit(BSP_EXIT_EXCEPTION);
}

/* Default IRQ hook when no interrupt controller driver is linked. */
__attribute__((weak)) void bsp_irq_dispatch(void)
{
    bsp_console_puts("\n*** IRQ taken with no interrupt controller driver\n");
    _Exit(BSP_EXIT_EXCEPTION);
}
