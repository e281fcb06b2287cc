/* Cadence UART (Zynq UltraScale+ UART0/1), polled transmit and receive. */
#ifndef STEREOVP_DRIVERS_UART_H
#define STEREOVP_DRIVERS_UART_H

#include <stddef.h>
#include <stdint.h>

typedef struct {
    uintptr_t base;
    uint32_t baud;  /* achieved baud rate after uart_init */
} uart_t;

/* Reset both FIFOs, 8N1 normal mode, program the baud generator from the
 * reference clock, enable TX and RX. Returns 0, or -1 if no divisor fits. */
int uart_init(uart_t *uart, uintptr_t base, uint64_t ref_clock_hz, uint32_t baud);

/* Blocking: wait while the TX FIFO is full, then push one byte. */
void uart_putc(const uart_t *uart, char c);
void uart_puts(const uart_t *uart, const char *s);
void uart_write(const uart_t *uart, const char *data, size_t length);

/* Wait until the TX FIFO has drained. */
void uart_flush(const uart_t *uart);

/* Blocking read of one byte; uart_trygetc returns -1 if the RX FIFO is empty. */
int uart_getc(const uart_t *uart);
int uart_trygetc(const uart_t *uart);

#endif
