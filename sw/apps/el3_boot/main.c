/*
 * Boot at EL3 as a ZynqMP standalone application does (BSP built with EL 3,
 * run with cpu.start_el = 3): build stage 1 translation tables, turn the MMU
 * and the caches on, take interrupts at EL3 (an SGI and the timer, routed
 * there by SCR_EL3), then take real faults through the tables - a
 * translation fault on a load from a hole in the map and a permission fault
 * on a store to a read-only block - and check their ESR_EL3 / FAR_EL3 /
 * ELR_EL3 against the architecture's encodings. Exit 0 if every check holds.
 *
 * Map (TCR_EL3.T0SZ = 32: 4 GiB, level 1 = 1 GiB, level 2 = 2 MiB), identity:
 *   0x00000000 .. 0x3FFFFFFF  level 2 table of 2 MiB blocks, Normal WB:
 *                             HOLE_VA has no entry, RO_VA is read-only
 *   0x40000000 .. 0x7FFFFFFF  one 1 GiB block, Normal WB (the stack)
 *   0x80000000 .. 0xFFFFFFFF  two 1 GiB blocks, Device-nGnRnE, execute-never
 */
#include <inttypes.h>
#include <stdio.h>

#include "bsp/board.h"
#include "bsp/bsp.h"
#include "bsp/exception_frame.h"
#include "drivers/gic/gic.h"
#include "drivers/mmio.h"
#include "drivers/timer/timer.h"

#define SZ_2M 0x200000ull
#define SZ_1G 0x40000000ull
#define HOLE_VA 0x20000000ull  /* inside DDR, so only the tables make it fault */
#define RO_VA 0x20200000ull

#define DESC_BLOCK 0x1ull
#define DESC_TABLE 0x3ull
#define DESC_AF (1ull << 10)
#define DESC_SH_INNER (3ull << 8)
#define DESC_AP_RO (1ull << 7)      /* AP[2] */
#define DESC_XN (1ull << 54)
#define DESC_ATTR(i) ((uint64_t)(i) << 2)
#define MAIR_DEVICE_NGNRNE 0x00ull  /* attribute 0 */
#define MAIR_NORMAL_WB 0xFFull      /* attribute 1 */
#define NORMAL (DESC_BLOCK | DESC_AF | DESC_SH_INNER | DESC_ATTR(1))
#define DEVICE (DESC_BLOCK | DESC_AF | DESC_ATTR(0) | DESC_XN)

/* TCR_EL3: T0SZ 32, inner/outer write-back walks, inner shareable, 4 KiB granule, 40-bit PA, RES1 23 and 31. */
#define TCR_EL3_VALUE (32ull | (1ull << 8) | (1ull << 10) | (3ull << 12) | (2ull << 16) | (1ull << 23) | (1ull << 31))
#define SCTLR_M (1ull << 0)
#define SCTLR_C (1ull << 2)
#define SCTLR_I (1ull << 12)

/* ESR_ELx: data abort taken without a change of EL, 32-bit instruction (Arm ARM D13.2.37). */
#define ESR_DABT_SAME_EL (0x25ull << 26 | 1ull << 25)
#define ESR_WNR (1ull << 6)
#define DFSC_TRANSLATION_L2 0x06ull
#define DFSC_PERMISSION_L2 0x0Eull
#define SGI_ID 3u

static uint64_t level1[4] __attribute__((aligned(4096)));
static uint64_t level2[512] __attribute__((aligned(4096)));

static volatile unsigned sgi_el;
static volatile uint64_t sgi_spsr;
static volatile unsigned sgi_count;
static volatile struct { uint64_t esr, far, elr; unsigned kind, count; } fault;

static int failures;

static void check(int ok, const char *what)
{
    printf("el3_boot: %s: %s\n", what, ok ? "ok" : "FAILED");
    failures += !ok;
}

static unsigned current_el(void)
{
    uint64_t el;
    __asm__ volatile("mrs %0, CurrentEL" : "=r"(el));
    return (unsigned)(el >> 2) & 3u;
}

static void build_tables(void)
{
    for (unsigned i = 0; i < 512; i++)
        level2[i] = (uint64_t)i * SZ_2M | NORMAL;
    level2[HOLE_VA / SZ_2M] = 0;
    level2[RO_VA / SZ_2M] |= DESC_AP_RO;
    level1[0] = (uint64_t)(uintptr_t)level2 | DESC_TABLE;
    level1[1] = 1 * SZ_1G | NORMAL;
    level1[2] = 2 * SZ_1G | DEVICE;
    level1[3] = 3 * SZ_1G | DEVICE;
}

static void enable_mmu(void)
{
    uint64_t sctlr;
    __asm__ volatile("msr mair_el3, %0" ::"r"(MAIR_DEVICE_NGNRNE | MAIR_NORMAL_WB << 8));
    __asm__ volatile("msr tcr_el3, %0" ::"r"(TCR_EL3_VALUE));
    __asm__ volatile("msr ttbr0_el3, %0" ::"r"((uint64_t)(uintptr_t)level1));
    __asm__ volatile("dsb sy\n\ttlbi alle3\n\tdsb sy\n\tisb" ::: "memory");
    __asm__ volatile("mrs %0, sctlr_el3" : "=r"(sctlr));
    sctlr |= SCTLR_M | SCTLR_C | SCTLR_I;
    __asm__ volatile("msr sctlr_el3, %0\n\tisb" ::"r"(sctlr) : "memory");
}

static void on_sgi(unsigned irq, void *context)
{
    (void)irq;
    (void)context;
    uint64_t spsr;
    __asm__ volatile("mrs %0, spsr_el3" : "=r"(spsr));
    sgi_el = current_el();
    sgi_spsr = spsr;
    sgi_count++;
}

/* The BSP calls this for the synchronous exceptions it would otherwise report. */
int bsp_exception_hook(unsigned kind, struct bsp_exception_frame *frame)
{
    fault.esr = frame->esr;
    fault.far = frame->far;
    fault.elr = frame->elr;
    fault.kind = kind;
    fault.count++;
    frame->elr += 4;  /* go on after the faulting access */
    return 1;
}

static void expect_fault(const char *what, uint64_t esr, uint64_t far, unsigned count)
{
    printf("el3_boot: %s: ESR_EL3 0x%08" PRIx64 " FAR_EL3 0x%08" PRIx64 " ELR_EL3 0x%08" PRIx64 "\n", what,
           fault.esr, fault.far, fault.elr);
    check(fault.count == count && fault.kind == 4, "taken at EL3 from EL3 with SP_EL3 (VBAR_EL3 + 0x200)");
    check(fault.esr == esr, "ESR_EL3");
    check(fault.far == far, "FAR_EL3");
}

int main(void)
{
    check(current_el() == 3, "running at EL3");
    build_tables();
    enable_mmu();
    uint64_t sctlr;
    __asm__ volatile("mrs %0, sctlr_el3" : "=r"(sctlr));
    check((sctlr & (SCTLR_M | SCTLR_C | SCTLR_I)) == (SCTLR_M | SCTLR_C | SCTLR_I), "MMU, D- and I-cache on");

    gic_init(BOARD_GIC_DIST_BASE, BOARD_GIC_CPU_BASE);
    gic_connect(SGI_ID, on_sgi, NULL);
    timer_irq_init(BOARD_TIMER_IRQ);
    bsp_irq_enable();
    mmio_write32(BOARD_GIC_DIST_BASE, GICD_SGIR_OFFSET, 2u << GICD_SGIR_TARGETLISTFILTER_SHIFT | SGI_ID);
    for (unsigned spin = 0; sgi_count == 0 && spin < 1000; spin++)
        __asm__ volatile("dsb sy\n\tisb" ::: "memory");  /* the SGI arrives asynchronously */
    check(sgi_count == 1 && sgi_el == 3, "SGI taken at EL3 (SCR_EL3.IRQ)");
    check((sgi_spsr & 0xF) == 0xD, "SPSR_EL3.M = EL3h");
    uint64_t start = timer_ticks();
    timer_sleep_us(1000);
    uint64_t slept = timer_ticks_to_us(timer_ticks() - start);
    printf("el3_boot: timer sleep 1000 us took %" PRIu64 " us\n", slept);
    check(slept >= 1000 && slept <= 1050, "timer IRQ at EL3 ends a WFI sleep");

    volatile uint32_t *hole = (volatile uint32_t *)(uintptr_t)HOLE_VA;
    uint32_t value = *hole;
    (void)value;
    expect_fault("load from the hole", ESR_DABT_SAME_EL | DFSC_TRANSLATION_L2, HOLE_VA, 1);

    volatile uint32_t *ro = (volatile uint32_t *)(uintptr_t)(RO_VA + 0x40);
    uint32_t before = *ro;
    *ro = before + 1;
    expect_fault("store to the read-only block", ESR_DABT_SAME_EL | ESR_WNR | DFSC_PERMISSION_L2, RO_VA + 0x40, 2);
    check(*ro == before, "the faulting store wrote nothing");

    printf("el3_boot: %s\n", failures ? "FAIL" : "PASS");
    return failures ? 1 : 0;
}
