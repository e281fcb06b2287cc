/* Command-line splitting for main(argc, argv); see bsp/command_line.h. */
#include "bsp/command_line.h"

#include <stdbool.h>

static bool is_blank(char c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

int bsp_split_command_line(char *line, char **argv, int max_args)
{
    char *in = line, *out = line;
    int argc = 0;
    for (;;) {
        while (is_blank(*in))
            in++;
        if (*in == '\0')
            return argc;
        if (argc == max_args)
            return -1;
        argv[argc++] = out;
        bool quoted = false;
        while (*in != '\0' && (quoted || !is_blank(*in))) {
            if (*in == '"') {
                quoted = !quoted;
                in++;
                continue;
            }
            if (quoted && *in == '\\' && (in[1] == '"' || in[1] == '\\'))
                in++;
            *out++ = *in++;
        }
        /* out never passes in, so the terminator may overwrite the blank just read. */
        bool more = *in != '\0';
        *out++ = '\0';
        if (more)
            in++;
    }
}
