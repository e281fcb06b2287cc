/*
 * Event-camera stereo (seeds/004): a DVS pair (dvs_stereo) streams address
 * events into the cooperative spiking network (spiking_stereo), and the S2MM
 * of dma_out writes the network's filtered disparity events to the `events`
 * buffer, one 64-bit AER word each, ending with END (docs/EVENTS.md). The
 * firmware arms the S2MM, sets the network's registers, starts it, enables
 * the sensors and sleeps in WFI until the S2MM completes on END's TLAST; then
 * it walks the words, keeps each pixel's latest disparity in the `map`
 * buffer (255 where none came) and prints the counts. Arguments
 * (sw/README.md): the network's thresholds and weights, each 0 to keep the
 * block's value:
 *   --cd-weight N --cd-threshold N --dd-threshold N --w-exc N --w-inh N
 *   --w-rec N --filter-us N
 * and --capacity N, the bytes of the events buffer the S2MM may fill (all of
 * it, at most the DMA's length register).
 * Exit 0 when the run completed and the words agree with the network's and
 * the sensors' counters, 1 if not, BSP_EXIT_USAGE (2) for bad arguments or a
 * parameter the network refused.
 */
#include <inttypes.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "bsp/board.h"
#include "bsp/bsp.h"
#include "drivers/axidma/axidma.h"
#include "drivers/dvs/dvs.h"
#include "drivers/gic/gic.h"
#include "drivers/hls/hls.h"
#include "drivers/timer/timer.h"
#include "lib/dma_channel.h"
#include "lib/options.h"
#include "soc.h"

/* A run still going this long after the recording's end has stopped (an
 * output buffer too small holds the network back, or a block hangs): the
 * network keeps up with the sensors' read-out, so its backlog at the end is
 * a few milliseconds at most. */
#define DRAIN_TIMEOUT_US 1000000u

#define NO_DISPARITY 255u
#define MAX_DISPARITIES 256u

/* The AER words (docs/EVENTS.md), laid out by the block's catalog entry. */
#define AER_CONTROL (1ull << SNN_AER_CONTROL_SHIFT)
#define AER_KIND(w) ((unsigned)((w) >> SNN_AER_D_SHIFT) & SNN_AER_D_MASK)
#define AER_X(w) ((unsigned)((w) >> SNN_AER_X_SHIFT) & SNN_AER_COORD_MASK)
#define AER_Y(w) ((unsigned)((w) >> SNN_AER_Y_SHIFT) & SNN_AER_COORD_MASK)
#define AER_D(w) ((unsigned)((w) >> SNN_AER_D_SHIFT) & SNN_AER_D_MASK)

/* The network's run parameters: each is an option and a register of the block. */
struct parameter {
    const char *flag;
    uint32_t offset;
    uint64_t max;
    const char *help;
    uint64_t value; /* 0: keep the block's */
};

static struct parameter parameters[] = {
    {"--cd-weight", SNN_CD_WEIGHT_OFFSET, 0xFFFF, "coincidence detector input weight w (0: the block's)", 0},
    {"--cd-threshold", SNN_CD_THRESHOLD_OFFSET, 0xFFFF, "coincidence threshold, w < theta_c <= 2w (0: the block's)", 0},
    {"--dd-threshold", SNN_DD_THRESHOLD_OFFSET, 0xFFFF, "disparity detector threshold theta_d (0: the block's)", 0},
    {"--w-exc", SNN_W_EXC_OFFSET, 0xFFFF, "excitatory weight (0: the block's)", 0},
    {"--w-inh", SNN_W_INH_OFFSET, 0xFFFF, "inhibitory weight (0: the block's)", 0},
    {"--w-rec", SNN_W_REC_OFFSET, 0xFFFF, "mutual inhibition weight (0: the block's)", 0},
    {"--filter-us", SNN_FILTER_US_OFFSET, 0xFFFFFFFFu, "CD spike to DD spike window, us (0: the block's)", 0},
};
#define NUM_PARAMETERS (sizeof parameters / sizeof parameters[0])

static uint64_t capacity = SOC_BUFFER_EVENTS_SIZE;

/* --capacity, then one entry per parameter (filled by add_parameter_options). */
static option_t options[1 + NUM_PARAMETERS] = {
    {"--capacity", &capacity, 8, SOC_BUFFER_EVENTS_SIZE, "bytes of the events buffer the S2MM may fill, whole words"},
};

static void add_parameter_options(void)
{
    for (unsigned i = 0; i < NUM_PARAMETERS; i++)
        options[1 + i] = (option_t){parameters[i].flag, &parameters[i].value, 0, parameters[i].max, parameters[i].help};
}

static const hls_ctrl_layout_t snn_layout = HLS_CTRL_LAYOUT(SNN);
static hls_block_t snn;
static dvs_t dvs;
static axidma_t dma;
static struct dma_channel out = {.name = "events S2MM", .dir = AXIDMA_S2MM, .irq = SOC_DMA_OUT_IRQ_S2MM};
static volatile bool watchdog_fired;
static bool refused;

static void on_watchdog(void *context)
{
    (void)context;
    watchdog_fired = true;
}

static void setup_interrupts(void)
{
    gic_init(BOARD_GIC_DIST_BASE, BOARD_GIC_CPU_BASE);
    out.dma = &dma;
    gic_connect(out.irq, dma_channel_irq, &out);
    gic_enable(out.irq);
    axidma_irq_enable(&dma, AXIDMA_IRQ_IOC | AXIDMA_IRQ_ERROR, AXIDMA_S2MM);
    timer_irq_init(BOARD_TIMER_IRQ);
    timer_set_callback(on_watchdog, NULL);
    bsp_irq_enable();
}

/* WIDTH/HEIGHT from the sensors, the parameters given; 0 or BSP_EXIT_USAGE. */
static int configure_network(uint32_t width, uint32_t height)
{
    if (width > SOC_SNN_MAX_WIDTH || height > SOC_SNN_MAX_HEIGHT) {
        printf("event_stereo: the sensors' %" PRIu32 "x%" PRIu32 " exceed the network's synthesised %ux%u\n",
               width, height, (unsigned)SOC_SNN_MAX_WIDTH, (unsigned)SOC_SNN_MAX_HEIGHT);
        return BSP_EXIT_USAGE;
    }
    hls_write(&snn, SNN_WIDTH_OFFSET, width);
    hls_write(&snn, SNN_HEIGHT_OFFSET, height);
    for (unsigned i = 0; i < NUM_PARAMETERS; i++) {
        if (parameters[i].value)
            hls_write(&snn, parameters[i].offset, (uint32_t)parameters[i].value);
        parameters[i].value = hls_read(&snn, parameters[i].offset);
    }
    return 0;
}

static void print_settings(uint32_t width, uint32_t height)
{
    printf("event_stereo: dvs 0x%08" PRIx64 " %" PRIu32 "x%" PRIu32 ", %" PRIu32 " us -> snn 0x%08" PRIx64
           " (D = %u)", (uint64_t)SOC_DVS_BASE, width, height, dvs_duration_us(&dvs), (uint64_t)SOC_SNN_BASE,
           (unsigned)SOC_SNN_MAX_DISPARITY);
    for (unsigned i = 0; i < NUM_PARAMETERS; i++)
        printf(" %s %" PRIu64, parameters[i].flag, parameters[i].value);
    printf(" -> events 0x%08" PRIx64 "\n", (uint64_t)SOC_BUFFER_EVENTS_BASE);
}

/* Sleeps until the S2MM finishes or the watchdog fires; false on a timeout or DMA error. */
static bool wait_output(uint32_t duration_us)
{
    timer_oneshot_ticks(timer_us_to_ticks((uint64_t)duration_us + DRAIN_TIMEOUT_US));
    bsp_irq_disable();
    while (out.busy && !out.errors && !watchdog_fired) {
        bsp_wfi();
        bsp_irq_enable();
        bsp_irq_disable();
    }
    bsp_irq_enable();
    timer_cancel();
    if (out.errors) {
        printf("event_stereo: %s error 0x%" PRIx32, out.name, out.errors);
        /* No bus error: DMAIntErr, which a packet longer than the S2MM's length gives. */
        if (!(out.errors & (AXIDMA_ERROR_SLAVE | AXIDMA_ERROR_DECODE)))
            printf(" (the network's output is longer than the %" PRIu64 " bytes armed, --capacity)", capacity);
        printf("\n");
        return false;
    }
    if (out.busy && hls_is_idle(&snn) && hls_read(&snn, SNN_EVENTS_OFFSET) == 0) {
        printf("event_stereo: the network refused its start: a parameter is out of its range (the VP's log names it)\n");
        refused = true;
        return false;
    }
    if (out.busy) {
        printf("event_stereo: no END from the network %u us after the recording's end (%" PRIu32
               " words in DDR so far: the events buffer holds %u)\n", DRAIN_TIMEOUT_US,
               hls_read(&snn, SNN_OUTPUTS_OFFSET), (unsigned)(SOC_BUFFER_EVENTS_SIZE / 8u));
        return false;
    }
    return true;
}

struct tally {
    uint64_t words, events, mapped;
    bool end;
    uint64_t per_disparity[MAX_DISPARITIES];
};

/* Walks the words up to END, keeping each pixel's latest disparity in `map`. */
static void accumulate(const uint64_t *words, uint64_t count, uint32_t width, uint32_t height, uint8_t *map,
                       struct tally *t)
{
    memset(map, NO_DISPARITY, (size_t)width * height);
    for (uint64_t i = 0; i < count && !t->end; i++) {
        uint64_t w = words[i];
        t->words++;
        if (w & AER_CONTROL) {
            t->end = AER_KIND(w) == SNN_AER_KIND_END;
            continue;
        }
        unsigned x = AER_X(w), y = AER_Y(w), d = AER_D(w);
        t->events++;
        t->per_disparity[d]++;
        if (x < width && y < height) {
            if (map[(size_t)y * width + x] == NO_DISPARITY)
                t->mapped++;
            map[(size_t)y * width + x] = (uint8_t)d;
        }
    }
}

static void print_tally(const struct tally *t, uint32_t width, uint32_t height)
{
    printf("event_stereo: disparity events by d:");
    for (unsigned d = 0; d < MAX_DISPARITIES; d++)
        if (t->per_disparity[d])
            printf(" %u:%" PRIu64, d, t->per_disparity[d]);
    uint64_t pixels = (uint64_t)width * height;
    uint64_t permille = pixels ? t->mapped * 1000u / pixels : 0;
    printf("\nevent_stereo: map 0x%08" PRIx64 ": %" PRIu64 " of %" PRIu64 " pixels have a disparity (%" PRIu64
           ".%" PRIu64 "%%)\n", (uint64_t)SOC_BUFFER_MAP_BASE, t->mapped, pixels, permille / 10u, permille % 10u);
}

int main(int argc, char **argv)
{
    add_parameter_options();
    int parsed = options_parse(argc, argv, options, sizeof options / sizeof options[0]);
    if (parsed != 0)
        return parsed > 0 ? 0 : BSP_EXIT_USAGE;

    dvs_init(&dvs, SOC_DVS_BASE);
    hls_init(&snn, SOC_SNN_BASE, &snn_layout);
    const uint32_t width = dvs_width(&dvs), height = dvs_height(&dvs);
    if ((uint64_t)width * height > SOC_BUFFER_MAP_SIZE) {
        printf("event_stereo: a %" PRIu32 "x%" PRIu32 " map does not fit the %u-byte map buffer\n", width, height,
               (unsigned)SOC_BUFFER_MAP_SIZE);
        return BSP_EXIT_USAGE;
    }
    int rc = configure_network(width, height);
    if (rc)
        return rc;
    print_settings(width, height);

    if (axidma_init(&dma, SOC_DMA_OUT_BASE, SOC_DMA_OUT_LENGTH_WIDTH) != AXIDMA_OK) {
        printf("event_stereo: DMA reset timed out\n");
        return 1;
    }
    setup_interrupts();
    if (capacity % 8u || capacity > dma.max_length) {
        printf("event_stereo: --capacity %" PRIu64 " is not whole 64-bit words within the %" PRIu32
               "-byte length register\n", capacity, dma.max_length);
        return BSP_EXIT_USAGE;
    }
    out.busy = true;
    if (axidma_simple_transfer(&dma, SOC_BUFFER_EVENTS_BASE, (uint32_t)capacity, AXIDMA_S2MM) != AXIDMA_OK) {
        printf("event_stereo: cannot arm the S2MM\n");
        return 1;
    }
    hls_irq_enable(&snn, HLS_IRQ_DONE);
    hls_start(&snn);
    const uint64_t start = timer_ticks();
    dvs_enable(&dvs);
    if (!wait_output(dvs_duration_us(&dvs)))
        return refused ? BSP_EXIT_USAGE : 1;
    const uint64_t ticks = out.done_ticks - start;
    hls_wait_done(&snn);

    const uint32_t received = axidma_s2mm_received(&dma);
    static struct tally tally;
    accumulate((const uint64_t *)(uintptr_t)SOC_BUFFER_EVENTS_BASE, received / 8u, width, height,
               (uint8_t *)(uintptr_t)SOC_BUFFER_MAP_BASE, &tally);

    const uint32_t left = dvs_events_left(&dvs), right = dvs_events_right(&dvs);
    const uint32_t processed = hls_read(&snn, SNN_EVENTS_OFFSET), dropped = hls_read(&snn, SNN_DROPPED_OFFSET);
    const uint32_t outputs = hls_read(&snn, SNN_OUTPUTS_OFFSET);
    const uint64_t us = timer_ticks_to_us(ticks);
    printf("event_stereo: %" PRIu32 " left + %" PRIu32 " right events (%" PRIu32 " stalled) -> %" PRIu32
           " processed, %" PRIu32 " dropped, %" PRIu32 " CD spikes, %" PRIu32 " DD spikes -> %" PRIu64
           " disparity events, %" PRIu32 " bytes in DDR, in %" PRIu64 " us (%" PRIu64 " input events/s)\n",
           left, right, dvs_stalls(&dvs), processed, dropped, hls_read(&snn, SNN_CD_SPIKES_OFFSET),
           hls_read(&snn, SNN_DD_SPIKES_OFFSET), tally.events, received, us,
           us ? ((uint64_t)left + right) * 1000000u / us : 0);
    print_tally(&tally, width, height);

    bool ok = true;
    if (!tally.end) {
        printf("event_stereo: FAIL: no END word in the %" PRIu32 " bytes received\n", received);
        ok = false;
    }
    if (tally.events != outputs) {
        printf("event_stereo: FAIL: %" PRIu64 " disparity events in DDR, the network counted %" PRIu32 "\n",
               tally.events, outputs);
        ok = false;
    }
    if ((uint64_t)processed + dropped != (uint64_t)left + right) {
        printf("event_stereo: FAIL: the network took %" PRIu32 " + %" PRIu32 " dropped events, the sensors sent %"
               PRIu64 "\n", processed, dropped, (uint64_t)left + right);
        ok = false;
    }
    printf("event_stereo: %s\n", ok ? "PASS" : "FAIL");
    return ok ? 0 : 1;
}
