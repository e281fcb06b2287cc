/* memset, memcpy and memmove for the firmware, in place of picolibc's.
 *
 * Debian's picolibc for aarch64 ships byte loops (5 instructions in 2 blocks
 * per byte); these move aligned bulk as 64-byte unrolled runs of 8-byte
 * words (GCC pairs them into ldp/stp) and only the unaligned head and tail
 * byte by byte.
 *
 * Every access is naturally aligned: with the MMU off all data accesses are
 * Device-nGnRnE, where an unaligned access faults whatever SCTLR.A says
 * (sw/README.md). When source and destination differ in alignment the copy
 * loads aligned source words and merges neighbours with shifts. No access
 * touches a byte outside the caller's ranges (the partial words at the ends
 * go byte by byte), so the host test under AddressSanitizer sees none.
 *
 * Plain C, also compiled for the host (tests/sw/bsp_mem_test.cpp, with the
 * names renamed). */
#include <stddef.h>
#include <stdint.h>

#if __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#error "bsp/mem.c merges misaligned words in little-endian order"
#endif

/* may_alias: the words overlay objects of any type. */
typedef uint64_t __attribute__((may_alias)) word_t;
#define W sizeof(word_t)
#define BULK (8 * W) /* bytes per unrolled iteration */

/* Hides a pointer's value from the optimiser once per iteration. Without it
 * GCC's loop distribution recognises these loops as memset/memcpy and
 * replaces them with calls to memset/memcpy, i.e. to themselves. An empty asm
 * in the source, rather than -fno-tree-loop-distribute-patterns on this file,
 * so the CMake build, the SDK's stereovp.mk and the host test need no
 * per-file flags. */
#define OPAQUE(p) __asm__("" : "+r"(p))

static int word_aligned(const void *p)
{
    return ((uintptr_t)p & (W - 1)) == 0;
}

void *memset(void *dst, int c, size_t n)
{
    unsigned char *d = dst;
    const unsigned char b = (unsigned char)c;
    if (n >= 2 * W) {
        for (; !word_aligned(d); n--) {
            *d++ = b;
            OPAQUE(d);
        }
        const uint64_t v = b * UINT64_C(0x0101010101010101);
        word_t *wd = (word_t *)d;
        for (; n >= BULK; n -= BULK) {
            wd[0] = v;
            wd[1] = v;
            wd[2] = v;
            wd[3] = v;
            wd[4] = v;
            wd[5] = v;
            wd[6] = v;
            wd[7] = v;
            wd += 8;
            OPAQUE(wd);
        }
        for (; n >= W; n -= W) {
            *wd++ = v;
            OPAQUE(wd);
        }
        d = (unsigned char *)wd;
    }
    for (; n; n--) {
        *d++ = b;
        OPAQUE(d);
    }
    return dst;
}

/* Lowest address first: safe for any overlap with d below s. Every load of a
 * step comes before its stores, and each store lands below the source bytes
 * not yet read. */
static void copy_forward(unsigned char *d, const unsigned char *s, size_t n)
{
    if (n >= 2 * W) {
        for (; !word_aligned(d); n--) {
            *d++ = *s++;
            OPAQUE(d);
        }
        word_t *wd = (word_t *)d;
        if (word_aligned(s)) {
            const word_t *ws = (const word_t *)s;
            for (; n >= BULK; n -= BULK) {
                const uint64_t a0 = ws[0], a1 = ws[1], a2 = ws[2], a3 = ws[3];
                const uint64_t a4 = ws[4], a5 = ws[5], a6 = ws[6], a7 = ws[7];
                wd[0] = a0;
                wd[1] = a1;
                wd[2] = a2;
                wd[3] = a3;
                wd[4] = a4;
                wd[5] = a5;
                wd[6] = a6;
                wd[7] = a7;
                ws += 8;
                wd += 8;
                OPAQUE(wd);
            }
            for (; n >= W; n -= W) {
                *wd++ = *ws++;
                OPAQUE(wd);
            }
            s = (const unsigned char *)ws;
        } else {
            /* s sits k bytes past a word boundary: `carry` holds the W - k
             * source bytes up to the next boundary (read bytewise, they begin
             * inside the caller's range), each aligned word loaded supplies
             * the rest of one destination word and the next carry. */
            const unsigned k = (uintptr_t)s & (W - 1);
            const unsigned head = W - k;
            uint64_t carry = 0;
            for (unsigned j = 0; j < head; j++)
                carry |= (uint64_t)s[j] << (8 * j);
            const word_t *ws = (const word_t *)(s + head);
            size_t ahead = n - head; /* source bytes from ws on; n >= W > head */
            for (; ahead >= W; ahead -= W) {
                const uint64_t next = *ws++;
                *wd++ = carry | (next << (8 * head));
                carry = next >> (8 * k);
                OPAQUE(wd);
            }
            /* The carried bytes are still in memory (nothing was stored at or
             * above them): the tail loop re-reads them. */
            n = ahead + head;
            s = (const unsigned char *)ws - head;
        }
        d = (unsigned char *)wd;
    }
    for (; n; n--) {
        *d++ = *s++;
        OPAQUE(d);
    }
}

/* Highest address first, the mirror of copy_forward: safe with d above s. */
static void copy_backward(unsigned char *d, const unsigned char *s, size_t n)
{
    d += n;
    s += n;
    if (n >= 2 * W) {
        for (; !word_aligned(d); n--) {
            *--d = *--s;
            OPAQUE(d);
        }
        word_t *wd = (word_t *)d;
        if (word_aligned(s)) {
            const word_t *ws = (const word_t *)s;
            for (; n >= BULK; n -= BULK) {
                ws -= 8;
                wd -= 8;
                const uint64_t a0 = ws[0], a1 = ws[1], a2 = ws[2], a3 = ws[3];
                const uint64_t a4 = ws[4], a5 = ws[5], a6 = ws[6], a7 = ws[7];
                wd[7] = a7;
                wd[6] = a6;
                wd[5] = a5;
                wd[4] = a4;
                wd[3] = a3;
                wd[2] = a2;
                wd[1] = a1;
                wd[0] = a0;
                OPAQUE(wd);
            }
            for (; n >= W; n -= W) {
                *--wd = *--ws;
                OPAQUE(wd);
            }
            s = (const unsigned char *)ws;
        } else {
            /* The source end sits k bytes past a word boundary: `carry`
             * holds those k bytes in its low bytes; each aligned word loaded
             * below supplies the low W - k bytes of one destination word. */
            const unsigned k = (uintptr_t)s & (W - 1);
            const word_t *ws = (const word_t *)(s - k);
            uint64_t carry = 0;
            for (unsigned j = 0; j < k; j++)
                carry |= (uint64_t)s[(ptrdiff_t)j - (ptrdiff_t)k] << (8 * j);
            size_t below = n - k; /* source bytes below ws; n >= W > k */
            for (; below >= W; below -= W) {
                const uint64_t next = *--ws;
                *--wd = (next >> (8 * k)) | (carry << (8 * (W - k)));
                carry = next;
                OPAQUE(wd);
            }
            n = below + k;
            s = (const unsigned char *)ws + k;
        }
        d = (unsigned char *)wd;
    }
    for (; n; n--) {
        *--d = *--s;
        OPAQUE(d);
    }
}

void *memcpy(void *restrict dst, const void *restrict src, size_t n)
{
    copy_forward(dst, src, n);
    return dst;
}

void *memmove(void *dst, const void *src, size_t n)
{
    /* d - s as unsigned is at least n when d lies below s (it wraps) or at
     * or above s + n: then copying upwards never overwrites unread bytes. */
    if ((uintptr_t)dst - (uintptr_t)src >= n)
        copy_forward(dst, src, n);
    else if (dst != src)
        copy_backward(dst, src, n);
    return dst;
}
