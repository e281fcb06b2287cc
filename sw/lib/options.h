/* Command-line options of the apps: `--name N` or `--name=N`, N an unsigned
 * decimal or 0x-prefixed hexadecimal number within the option's range. */
#ifndef STEREOVP_LIB_OPTIONS_H
#define STEREOVP_LIB_OPTIONS_H

#include <stddef.h>
#include <stdint.h>

typedef struct {
    const char *name;  /* "--width" */
    uint64_t *value;   /* holds the default on entry */
    uint64_t min, max;
    const char *help;  /* "frame width in pixels" */
} option_t;

/* Parses argv[1..]. Returns 0; 1 after printing the usage for --help; -1
 * after printing what is wrong and the usage (the app then exits with
 * BSP_EXIT_USAGE). Messages go to stdout, prefixed with argv[0]'s base name. */
int options_parse(int argc, char **argv, const option_t *options, size_t count);

/* "usage: NAME [--width N] ..." and one line per option with range and default. */
void options_usage(const char *program, const option_t *options, size_t count);

#endif
