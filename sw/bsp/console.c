/* picolibc tinystdio on the console UART: printf and friends work after bsp_init(). */
#include <stdio.h>

#include "bsp/board.h"
#include "bsp/bsp.h"

uart_t bsp_console;

static int console_put(char c, FILE *file)
{
    (void)file;
    uart_putc(&bsp_console, c);
    return (unsigned char)c;
}

static int console_get(FILE *file)
{
    (void)file;
    return uart_getc(&bsp_console);
}

static int console_flush(FILE *file)
{
    (void)file;
    uart_flush(&bsp_console);
    return 0;
}

static FILE console_stream = FDEV_SETUP_STREAM(console_put, console_get, console_flush, _FDEV_SETUP_RW);

FILE *const stdin = &console_stream;
FILE *const stdout = &console_stream;
FILE *const stderr = &console_stream;

void bsp_console_puts(const char *s)
{
    uart_puts(&bsp_console, s);
}

void bsp_console_puthex(uint64_t value, unsigned digits)
{
    static const char hex[] = "0123456789abcdef";
    char text[2 + 16 + 1] = "0x";
    if (digits == 0 || digits > 16)
        digits = 16;
    for (unsigned i = 0; i < digits; i++)
        text[2 + i] = hex[(value >> (4 * (digits - 1 - i))) & 0xF];
    text[2 + digits] = '\0';
    uart_puts(&bsp_console, text);
}

void bsp_init(void)
{
    uart_init(&bsp_console, BOARD_CONSOLE_UART_BASE, BOARD_CONSOLE_UART_REF_HZ, BOARD_CONSOLE_BAUD);
}
