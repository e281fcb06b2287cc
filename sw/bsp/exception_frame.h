/* Layout of the context bsp/vectors.S saves for an unexpected exception. */
#ifndef STEREOVP_BSP_EXCEPTION_FRAME_H
#define STEREOVP_BSP_EXCEPTION_FRAME_H

#define BSP_EXC_FRAME_ELR 256
#define BSP_EXC_FRAME_ESR 272
#define BSP_EXC_FRAME_SIZE 288

#ifndef __ASSEMBLER__
#include <stdint.h>

struct bsp_exception_frame {
    uint64_t x[31];  /* x0..x30 */
    uint64_t sp;     /* SP at the time of the exception */
    uint64_t elr;
    uint64_t spsr;
    uint64_t esr;
    uint64_t far;
};

_Static_assert(sizeof(struct bsp_exception_frame) == BSP_EXC_FRAME_SIZE, "frame size");
_Static_assert(__builtin_offsetof(struct bsp_exception_frame, elr) == BSP_EXC_FRAME_ELR, "elr");
_Static_assert(__builtin_offsetof(struct bsp_exception_frame, esr) == BSP_EXC_FRAME_ESR, "esr");

/* kind = index of the vector entry (0..15), see bsp/vectors.S. Returns only
 * when bsp_exception_hook() handled the exception. */
void bsp_exception_handler(unsigned kind, struct bsp_exception_frame *frame);

/* An application's handler for exceptions the BSP would report as fatal:
 * return non-zero if handled, after moving frame->elr past the cause if it
 * should not run again. The BSP's default handles nothing. */
int bsp_exception_hook(unsigned kind, struct bsp_exception_frame *frame);
#endif

#endif
