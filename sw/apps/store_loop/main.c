/* Store-heavy loop for the ISS benchmark: memset and memcpy over two
 * STORE_LOOP_BYTES buffers in DDR (heap, pages without code), STORE_LOOP_PASSES
 * times, then a checksum so the work cannot be optimised away. No MMIO in
 * the loop. Both sizes are set by the build. */
#include <inttypes.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef STORE_LOOP_BYTES
#define STORE_LOOP_BYTES (64u << 20)
#endif
#ifndef STORE_LOOP_PASSES
#define STORE_LOOP_PASSES 2u
#endif

int main(void)
{
    uint8_t *a = malloc(STORE_LOOP_BYTES);
    uint8_t *b = malloc(STORE_LOOP_BYTES);
    if (!a || !b) {
        printf("store_loop: cannot allocate 2 x %u bytes\n", (unsigned)STORE_LOOP_BYTES);
        return 1;
    }
    for (unsigned pass = 0; pass < STORE_LOOP_PASSES; pass++) {
        memset(a, (int)(0x5A + pass), STORE_LOOP_BYTES);
        memcpy(b, a, STORE_LOOP_BYTES);
    }
    uint64_t sum = 0;
    for (uint32_t i = 0; i < STORE_LOOP_BYTES; i += 4096)
        sum += b[i];
    const uint64_t expected = (uint64_t)(0x5A + STORE_LOOP_PASSES - 1) * (STORE_LOOP_BYTES / 4096);
    printf("store_loop: %u passes of memset + memcpy over %u bytes, checksum %" PRIu64 "\n",
           (unsigned)STORE_LOOP_PASSES, (unsigned)STORE_LOOP_BYTES, sum);
    return sum == expected ? 0 : 1;
}
