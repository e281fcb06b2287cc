/* Compute-bound loop for the ISS benchmark: xorshift64 with no memory-mapped
 * I/O inside the loop. COMPUTE_LOOP_ITERATIONS is set by the build. */
#include <inttypes.h>
#include <stdint.h>
#include <stdio.h>

#ifndef COMPUTE_LOOP_ITERATIONS
#define COMPUTE_LOOP_ITERATIONS 33333333ull
#endif

#define COMPUTE_LOOP_SEED 0x9E3779B97F4A7C15ull

static uint64_t run(uint64_t iterations)
{
    uint64_t x = COMPUTE_LOOP_SEED;
    uint64_t sum = 0;
    for (uint64_t i = 0; i < iterations; i++) {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        sum += x;
    }
    return sum;
}

int main(void)
{
    uint64_t result = run(COMPUTE_LOOP_ITERATIONS);
    printf("compute_loop: %" PRIu64 " iterations, result 0x%016" PRIx64 "\n",
           (uint64_t)COMPUTE_LOOP_ITERATIONS, result);
    return 0;
}
