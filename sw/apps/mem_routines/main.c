/* The BSP's memset, memcpy and memmove (bsp/mem.c) as compiled for the target,
 * on the target: every destination and source alignment 0..15 (each residue
 * mod 8 twice), lengths 0..144 (the byte, word and 64-byte paths with every
 * remainder) and, for memmove, every overlap up to 16 bytes both ways. Each
 * result is checked byte by byte against the value it must have by
 * construction (bytes outside the destination included). The fills and checks
 * go through volatile pointers, so GCC cannot turn them into calls to the
 * routines under test. Prints the number of cases and "PASS", exit 0; the
 * first wrong byte and exit 1. */
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#define ALIGNMENTS 16
#define MAX_LEN 144
#define MAX_SHIFT 16
#define GUARD 0xEE
#define SIZE (MAX_SHIFT + ALIGNMENTS + MAX_LEN + MAX_SHIFT)

/* 8-byte aligned, so offsets are alignments. */
static uint64_t src_words[SIZE / 8 + 1], dst_words[SIZE / 8 + 1];
static unsigned long cases;

static uint8_t pattern(size_t i)
{
    return (uint8_t)(i * 7 + 3);
}

static void fill(uint8_t *buf, int with_pattern)
{
    volatile uint8_t *v = buf;
    for (size_t i = 0; i < SIZE; i++)
        v[i] = with_pattern ? pattern(i) : GUARD;
}

/* Byte i of the buffer after the operation must be expect(i). */
static int check(const char *what, const uint8_t *buf, size_t a, size_t b, size_t n,
                 uint8_t (*expect)(size_t, size_t, size_t, size_t))
{
    const volatile uint8_t *v = buf;
    cases++;
    for (size_t i = 0; i < SIZE; i++) {
        const uint8_t want = expect(i, a, b, n);
        if (v[i] != want) {
            printf("mem_routines: FAIL %s(%zu, %zu, %zu): byte %zu is 0x%02x, not 0x%02x\n", what, a, b, n, i, v[i], want);
            return 1;
        }
    }
    return 0;
}

/* memset(buf + off, c, n) over the pattern; a = off, b = c. */
static uint8_t expect_set(size_t i, size_t off, size_t c, size_t n)
{
    return i >= off && i < off + n ? (uint8_t)c : pattern(i);
}

/* memcpy(dst + d, src + s, n) over the guard. */
static uint8_t expect_copy(size_t i, size_t d, size_t s, size_t n)
{
    return i >= d && i < d + n ? pattern(i - d + s) : GUARD;
}

/* memmove(buf + d, buf + s, n) within the pattern. */
static uint8_t expect_move(size_t i, size_t d, size_t s, size_t n)
{
    return i >= d && i < d + n ? pattern(i - d + s) : pattern(i);
}

int main(void)
{
    uint8_t *src = (uint8_t *)src_words, *dst = (uint8_t *)dst_words;
    fill(src, 1);
    for (size_t n = 0; n <= MAX_LEN; n++) {
        for (size_t a = 0; a < ALIGNMENTS; a++) {
            fill(dst, 1);
            if (memset(dst + a, 0xA5, n) != dst + a || check("memset", dst, a, 0xA5, n, expect_set))
                return 1;
            for (size_t b = 0; b < ALIGNMENTS; b++) {
                fill(dst, 0);
                if (memcpy(dst + a, src + b, n) != dst + a || check("memcpy", dst, a, b, n, expect_copy))
                    return 1;
            }
            const size_t s = MAX_SHIFT + a;
            for (size_t d = s - MAX_SHIFT; d <= s + MAX_SHIFT; d++) {
                fill(dst, 1);
                if (memmove(dst + d, dst + s, n) != dst + d || check("memmove", dst, d, s, n, expect_move))
                    return 1;
            }
        }
    }
    printf("mem_routines: %lu cases PASS\n", cases);
    return 0;
}
