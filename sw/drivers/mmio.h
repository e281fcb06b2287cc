/* 32-bit memory-mapped register access shared by the drivers. */
#ifndef STEREOVP_DRIVERS_MMIO_H
#define STEREOVP_DRIVERS_MMIO_H

#include <stdint.h>

static inline uint32_t mmio_read32(uintptr_t base, uint32_t offset)
{
    return *(volatile const uint32_t *)(base + offset);
}

static inline void mmio_write32(uintptr_t base, uint32_t offset, uint32_t value)
{
    *(volatile uint32_t *)(base + offset) = value;
}

/* Extract / insert a register field given its generated mask and shift. */
#define MMIO_FIELD_GET(value, mask, shift) (((value) & (mask)) >> (shift))
#define MMIO_FIELD_PREP(value, mask, shift) (((uint32_t)(value) << (shift)) & (mask))

/* Complete all outstanding memory accesses (e.g. buffer writes before a DMA start). */
static inline void mmio_barrier(void)
{
    __asm__ volatile("dsb sy" ::: "memory");
}

#endif
