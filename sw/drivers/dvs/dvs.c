/* Needs a config with a dvs_stereo instance: the register layout is soc.h's DVS_*. */
#include "drivers/dvs/dvs.h"

#include "drivers/mmio.h"
#include "soc.h"

#ifndef DVS_CTRL_OFFSET
#error "drivers/dvs: this config's soc.h has no dvs_stereo registers (DVS_*)"
#endif

void dvs_init(dvs_t *dvs, uintptr_t base)
{
    dvs->base = base;
}

void dvs_enable(const dvs_t *dvs)
{
    mmio_write32(dvs->base, DVS_CTRL_OFFSET, MMIO_FIELD_PREP(1u, DVS_CTRL_ENABLE_MASK, DVS_CTRL_ENABLE_SHIFT));
}

void dvs_disable(const dvs_t *dvs)
{
    mmio_write32(dvs->base, DVS_CTRL_OFFSET, 0);
}

bool dvs_running(const dvs_t *dvs)
{
    return (mmio_read32(dvs->base, DVS_STATUS_OFFSET) & DVS_STATUS_RUNNING_MASK) != 0;
}

bool dvs_done(const dvs_t *dvs)
{
    return (mmio_read32(dvs->base, DVS_STATUS_OFFSET) & DVS_STATUS_DONE_MASK) != 0;
}

uint32_t dvs_events_left(const dvs_t *dvs)
{
    return MMIO_FIELD_GET(mmio_read32(dvs->base, DVS_EVENTS_LEFT_OFFSET), DVS_EVENTS_LEFT_COUNT_MASK,
                          DVS_EVENTS_LEFT_COUNT_SHIFT);
}

uint32_t dvs_events_right(const dvs_t *dvs)
{
    return MMIO_FIELD_GET(mmio_read32(dvs->base, DVS_EVENTS_RIGHT_OFFSET), DVS_EVENTS_RIGHT_COUNT_MASK,
                          DVS_EVENTS_RIGHT_COUNT_SHIFT);
}

uint32_t dvs_stalls(const dvs_t *dvs)
{
    return MMIO_FIELD_GET(mmio_read32(dvs->base, DVS_STALLS_OFFSET), DVS_STALLS_COUNT_MASK, DVS_STALLS_COUNT_SHIFT);
}

uint32_t dvs_width(const dvs_t *dvs)
{
    return MMIO_FIELD_GET(mmio_read32(dvs->base, DVS_WIDTH_OFFSET), DVS_WIDTH_VALUE_MASK, DVS_WIDTH_VALUE_SHIFT);
}

uint32_t dvs_height(const dvs_t *dvs)
{
    return MMIO_FIELD_GET(mmio_read32(dvs->base, DVS_HEIGHT_OFFSET), DVS_HEIGHT_VALUE_MASK, DVS_HEIGHT_VALUE_SHIFT);
}

uint32_t dvs_duration_us(const dvs_t *dvs)
{
    return MMIO_FIELD_GET(mmio_read32(dvs->base, DVS_DURATION_US_OFFSET), DVS_DURATION_US_VALUE_MASK,
                          DVS_DURATION_US_VALUE_SHIFT);
}
