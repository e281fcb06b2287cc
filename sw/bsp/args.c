/*
 * main(argc, argv) from the debug host's command line: semihosting
 * SYS_GET_CMDLINE fills a buffer, which bsp/command_line.c splits in place.
 * A line that does not fit the buffer makes the call fail (ARM semihosting
 * spec: -1), and the firmware stops with a message instead of running with
 * a truncated command line.
 */
#include <stdint.h>
#include <stdio.h>

#include "bsp/bsp.h"
#include "bsp/command_line.h"
#include "bsp/semihost.h"

static char command_line[BSP_CMDLINE_MAX];
static char *arguments[BSP_ARGV_MAX + 1];

int main(int argc, char **argv);

int bsp_start_main(void)
{
    uint64_t block[2] = {(uint64_t)(uintptr_t)command_line, sizeof command_line};
    if (semihost_call(SEMIHOST_SYS_GET_CMDLINE, (uint64_t)(uintptr_t)block) != 0) {
        printf("bsp: cannot get the command line: semihosting SYS_GET_CMDLINE failed "
               "(longer than the firmware's %u-byte buffer, BSP_CMDLINE_MAX?)\n", (unsigned)BSP_CMDLINE_MAX);
        return BSP_EXIT_USAGE;
    }
    int argc = bsp_split_command_line(command_line, arguments, BSP_ARGV_MAX);
    if (argc < 0) {
        printf("bsp: more than %u command-line arguments (BSP_ARGV_MAX)\n", (unsigned)BSP_ARGV_MAX);
        return BSP_EXIT_USAGE;
    }
    arguments[argc] = NULL;
    return main(argc, arguments);
}
