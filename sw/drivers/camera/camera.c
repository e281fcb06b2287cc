/* Needs a config with a camera_input instance: the register layout is soc.h's CAMIN_*. */
#include "drivers/camera/camera.h"

#include "drivers/mmio.h"
#include "soc.h"

#ifndef CAMIN_CTRL_OFFSET
#error "drivers/camera: this config's soc.h has no camera_input registers (CAMIN_*)"
#endif

void camera_init(camera_t *cam, uintptr_t base)
{
    cam->base = base;
}

void camera_enable(const camera_t *cam)
{
    mmio_write32(cam->base, CAMIN_CTRL_OFFSET, MMIO_FIELD_PREP(1u, CAMIN_CTRL_ENABLE_MASK, CAMIN_CTRL_ENABLE_SHIFT));
}

void camera_disable(const camera_t *cam)
{
    mmio_write32(cam->base, CAMIN_CTRL_OFFSET, 0);
}

bool camera_running(const camera_t *cam)
{
    return (mmio_read32(cam->base, CAMIN_STATUS_OFFSET) & CAMIN_STATUS_RUNNING_MASK) != 0;
}

uint32_t camera_width(const camera_t *cam)
{
    return MMIO_FIELD_GET(mmio_read32(cam->base, CAMIN_WIDTH_OFFSET), CAMIN_WIDTH_VALUE_MASK, CAMIN_WIDTH_VALUE_SHIFT);
}

uint32_t camera_height(const camera_t *cam)
{
    return MMIO_FIELD_GET(mmio_read32(cam->base, CAMIN_HEIGHT_OFFSET), CAMIN_HEIGHT_VALUE_MASK,
                          CAMIN_HEIGHT_VALUE_SHIFT);
}

uint32_t camera_frames(const camera_t *cam)
{
    return MMIO_FIELD_GET(mmio_read32(cam->base, CAMIN_FRAMES_OFFSET), CAMIN_FRAMES_COUNT_MASK,
                          CAMIN_FRAMES_COUNT_SHIFT);
}

uint32_t camera_lost(const camera_t *cam)
{
    return MMIO_FIELD_GET(mmio_read32(cam->base, CAMIN_LOST_OFFSET), CAMIN_LOST_COUNT_MASK, CAMIN_LOST_COUNT_SHIFT);
}

bool camera_overflow(const camera_t *cam)
{
    return (mmio_read32(cam->base, CAMIN_STATUS_OFFSET) & CAMIN_STATUS_OVERFLOW_MASK) != 0;
}

void camera_clear_overflow(const camera_t *cam)
{
    /* w1c: writing RUNNING's bit (read-only) as 0 leaves it alone. */
    mmio_write32(cam->base, CAMIN_STATUS_OFFSET, CAMIN_STATUS_OVERFLOW_MASK);
}
