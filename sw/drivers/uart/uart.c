#include "drivers/uart/uart.h"

#include "drivers/mmio.h"
#include "soc.h"

/* Mode register field encodings (UG1087, UART MR). */
#define MR_CHRL_8BIT 0u
#define MR_PAR_NONE 4u
#define MR_NBSTOP_1 0u
#define MR_CHMODE_NORMAL 0u
#define MR_CLKS_REF 0u

/* Baud generator: baud = ref / (CD * (BDIV + 1)), CD 1..65535, BDIV 4..255. */
#define BDIV_MIN 4u
#define BDIV_MAX 255u
#define CD_MAX 65535u

#define RESET_POLL_LIMIT 100000u

struct baud_divisors {
    uint32_t cd;
    uint32_t bdiv;
    uint32_t actual;
};

static int find_divisors(uint64_t ref_hz, uint32_t baud, struct baud_divisors *best)
{
    uint64_t best_error = UINT64_MAX;
    for (uint32_t bdiv = BDIV_MIN; bdiv <= BDIV_MAX; bdiv++) {
        uint64_t per_cd = (uint64_t)baud * (bdiv + 1);
        uint64_t cd = (ref_hz + per_cd / 2) / per_cd;
        if (cd < 1 || cd > CD_MAX)
            continue;
        uint64_t actual = ref_hz / (cd * (bdiv + 1));
        uint64_t error = actual > baud ? actual - baud : baud - actual;
        if (error < best_error) {
            best_error = error;
            best->cd = (uint32_t)cd;
            best->bdiv = bdiv;
            best->actual = (uint32_t)actual;
        }
    }
    return best_error == UINT64_MAX ? -1 : 0;
}

int uart_init(uart_t *uart, uintptr_t base, uint64_t ref_clock_hz, uint32_t baud)
{
    struct baud_divisors div;
    uart->base = base;
    uart->baud = 0;
    if (find_divisors(ref_clock_hz, baud, &div) != 0)
        return -1;

    mmio_write32(base, UART_CR_OFFSET, UART_CR_TXDIS_MASK | UART_CR_RXDIS_MASK);
    mmio_write32(base, UART_MR_OFFSET,
                 MMIO_FIELD_PREP(MR_CHRL_8BIT, UART_MR_CHRL_MASK, UART_MR_CHRL_SHIFT) |
                 MMIO_FIELD_PREP(MR_PAR_NONE, UART_MR_PAR_MASK, UART_MR_PAR_SHIFT) |
                 MMIO_FIELD_PREP(MR_NBSTOP_1, UART_MR_NBSTOP_MASK, UART_MR_NBSTOP_SHIFT) |
                 MMIO_FIELD_PREP(MR_CHMODE_NORMAL, UART_MR_CHMODE_MASK, UART_MR_CHMODE_SHIFT) |
                 MMIO_FIELD_PREP(MR_CLKS_REF, UART_MR_CLKS_MASK, UART_MR_CLKS_SHIFT));
    mmio_write32(base, UART_BAUDGEN_OFFSET, MMIO_FIELD_PREP(div.cd, UART_BAUDGEN_CD_MASK, UART_BAUDGEN_CD_SHIFT));
    mmio_write32(base, UART_BAUDDIV_OFFSET, MMIO_FIELD_PREP(div.bdiv, UART_BAUDDIV_BDIV_MASK, UART_BAUDDIV_BDIV_SHIFT));

    /* The reset bits clear themselves once the FIFOs and logic are reset. */
    mmio_write32(base, UART_CR_OFFSET, UART_CR_TXRST_MASK | UART_CR_RXRST_MASK | UART_CR_TXDIS_MASK | UART_CR_RXDIS_MASK);
    for (uint32_t i = 0; i < RESET_POLL_LIMIT; i++) {
        if ((mmio_read32(base, UART_CR_OFFSET) & (UART_CR_TXRST_MASK | UART_CR_RXRST_MASK)) == 0)
            break;
    }
    mmio_write32(base, UART_CR_OFFSET, UART_CR_TXEN_MASK | UART_CR_RXEN_MASK);
    uart->baud = div.actual;
    return 0;
}

void uart_putc(const uart_t *uart, char c)
{
    while (mmio_read32(uart->base, UART_SR_OFFSET) & UART_SR_TXFULL_MASK) {
    }
    mmio_write32(uart->base, UART_FIFO_OFFSET, MMIO_FIELD_PREP((uint8_t)c, UART_FIFO_DATA_MASK, UART_FIFO_DATA_SHIFT));
}

void uart_puts(const uart_t *uart, const char *s)
{
    while (*s)
        uart_putc(uart, *s++);
}

void uart_write(const uart_t *uart, const char *data, size_t length)
{
    for (size_t i = 0; i < length; i++)
        uart_putc(uart, data[i]);
}

void uart_flush(const uart_t *uart)
{
    if (uart->base == 0)  /* not initialised yet */
        return;
    while (!(mmio_read32(uart->base, UART_SR_OFFSET) & UART_SR_TXEMPTY_MASK)) {
    }
}

int uart_trygetc(const uart_t *uart)
{
    if (mmio_read32(uart->base, UART_SR_OFFSET) & UART_SR_RXEMPTY_MASK)
        return -1;
    return (int)MMIO_FIELD_GET(mmio_read32(uart->base, UART_FIFO_OFFSET), UART_FIFO_DATA_MASK, UART_FIFO_DATA_SHIFT);
}

int uart_getc(const uart_t *uart)
{
    int c;
    while ((c = uart_trygetc(uart)) < 0) {
    }
    return c;
}
