/* Arm GIC-400 (GICv2) distributor and CPU interface, single core. */
#ifndef STEREOVP_DRIVERS_GIC_H
#define STEREOVP_DRIVERS_GIC_H

#include <stdint.h>

#include "soc.h"

/* Interrupt IDs the distributor implements (32 per ISENABLER word). */
#define GIC_NUM_IRQS (GICD_ISENABLER_COUNT * 32u)
#define GIC_FIRST_SPI 32u
#define GIC_FIRST_SPECIAL_ID 1020u  /* 1020..1023: spurious / special */

/* Priorities: lower value = more urgent; PMR lets through values below it. */
#define GIC_PRIORITY_DEFAULT 0xA0u
#define GIC_PMR_ALLOW_ALL 0xF0u

typedef void (*gic_handler_t)(unsigned irq, void *context);

/* Disable and clear every SPI, give all IDs the default priority, route
 * SPIs to CPU0, enable the distributor and the CPU interface (PMR
 * GIC_PMR_ALLOW_ALL). Interrupts still need gic_enable() and PSTATE.I clear. */
void gic_init(uintptr_t distributor_base, uintptr_t cpu_interface_base);

/* Handler called from bsp_irq_dispatch for irq; returns -1 if irq is out of range. */
int gic_connect(unsigned irq, gic_handler_t handler, void *context);
void gic_disconnect(unsigned irq);

void gic_enable(unsigned irq);
void gic_disable(unsigned irq);
void gic_set_priority(unsigned irq, uint8_t priority);
void gic_set_priority_mask(uint8_t pmr);

/* Software-visible pending state (tests, SGIs). */
void gic_set_pending(unsigned irq);
void gic_clear_pending(unsigned irq);

/* Interrupts taken since gic_init that had no handler. */
unsigned gic_unhandled_count(void);

#endif
