/* Store-heavy loop for the ISS benchmark: memset and memcpy over two buffers
 * in DDR (heap, pages without code), then a checksum so the work cannot be
 * optimised away. No MMIO in the loop. Arguments: --bytes N (default 64 MiB)
 * and --passes N (default 2). */
#include <inttypes.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bsp/bsp.h"
#include "lib/options.h"

static uint64_t bytes = 64u << 20;
static uint64_t passes = 2;

static const option_t options[] = {
    {"--bytes", &bytes, 4096, 256u << 20, "size of each buffer (a multiple of 4096)"},
    {"--passes", &passes, 1, 1000, "memset + memcpy passes"},
};

int main(int argc, char **argv)
{
    int parsed = options_parse(argc, argv, options, sizeof options / sizeof options[0]);
    if (parsed != 0)
        return parsed > 0 ? 0 : BSP_EXIT_USAGE;
    if (bytes % 4096) {
        printf("store_loop: --bytes %" PRIu64 " is not a multiple of 4096\n", bytes);
        return BSP_EXIT_USAGE;
    }
    uint8_t *a = malloc(bytes);
    uint8_t *b = malloc(bytes);
    if (!a || !b) {
        printf("store_loop: cannot allocate 2 x %" PRIu64 " bytes\n", bytes);
        return 1;
    }
    for (uint64_t pass = 0; pass < passes; pass++) {
        memset(a, (int)(0x5A + pass), bytes);
        memcpy(b, a, bytes);
    }
    uint64_t sum = 0;
    for (uint64_t i = 0; i < bytes; i += 4096)
        sum += b[i];
    const uint64_t expected = (uint64_t)((0x5A + passes - 1) & 0xFF) * (bytes / 4096);
    printf("store_loop: %" PRIu64 " passes of memset + memcpy over %" PRIu64 " bytes, checksum %" PRIu64 "\n",
           passes, bytes, sum);
    return sum == expected ? 0 : 1;
}
