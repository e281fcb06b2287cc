/* Splits a command line into argv in place (bsp/command_line.c). No other
 * BSP dependency, so the host's tests compile it too. */
#ifndef STEREOVP_BSP_COMMAND_LINE_H
#define STEREOVP_BSP_COMMAND_LINE_H

#ifdef __cplusplus
extern "C" {
#endif

/* Splits `line` in place into at most max_args arguments; returns argc, or
 * -1 if there are more. Arguments are separated by blanks; inside double
 * quotes blanks are kept and a backslash escapes `"` or `\`; outside quotes
 * every character but a blank or `"` is literal, so a plain QEMU-style line
 * (arguments joined by spaces) splits the same way. This mirrors how
 * stereovp joins `run ... -- ARG...` (models/cpu/semihosting.cpp). */
int bsp_split_command_line(char *line, char **argv, int max_args);

#ifdef __cplusplus
}
#endif

#endif
