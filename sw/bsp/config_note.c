/* The SoC this image was built for, as an ELF note the VP reads: name
 * "stereovp", type 1, the 64 hex digits of soc.h's SOC_CONFIG_SHA256. */
#include <stdint.h>

#include "soc.h"

#define STEREOVP_NOTE_CONFIG 1u

struct stereovp_config_note {
    uint32_t namesz;
    uint32_t descsz;
    uint32_t type;
    char name[12];  /* "stereovp\0" padded to 4 bytes */
    char desc[64];  /* no terminator: descsz counts the digits */
};

_Static_assert(sizeof(SOC_CONFIG_SHA256) == 65, "SOC_CONFIG_SHA256 is 64 hex digits");

__attribute__((section(".note.stereovp.config"), used, aligned(4)))
static const struct stereovp_config_note config_note = {
    9, 64, STEREOVP_NOTE_CONFIG, "stereovp", SOC_CONFIG_SHA256,
};
