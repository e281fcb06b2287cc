/* Compute-bound loop for the ISS benchmark: xorshift64 with no memory-mapped
 * I/O inside the loop. Argument: --iterations N (default 33333333, about
 * 200 M instructions: the loop body is 6 instructions with GCC 12 -O2). */
#include <inttypes.h>
#include <stdint.h>
#include <stdio.h>

#include "bsp/bsp.h"
#include "lib/options.h"

#define COMPUTE_LOOP_SEED 0x9E3779B97F4A7C15ull

static uint64_t iterations = 33333333u;

static const option_t options[] = {
    {"--iterations", &iterations, 1, UINT64_MAX, "loop iterations (6 instructions each)"},
};

static uint64_t run(uint64_t n)
{
    uint64_t x = COMPUTE_LOOP_SEED;
    uint64_t sum = 0;
    /* Counting down keeps the body at 6 instructions (subs + b.ne close it). */
    for (uint64_t i = n; i != 0; i--) {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        sum += x;
    }
    return sum;
}

int main(int argc, char **argv)
{
    int parsed = options_parse(argc, argv, options, sizeof options / sizeof options[0]);
    if (parsed != 0)
        return parsed > 0 ? 0 : BSP_EXIT_USAGE;
    uint64_t result = run(iterations);
    printf("compute_loop: %" PRIu64 " iterations, result 0x%016" PRIx64 "\n", iterations, result);
    return 0;
}
