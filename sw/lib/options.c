/* Command-line options of the apps; see lib/options.h. */
#include "lib/options.h"

#include <inttypes.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>

static const char *base_name(const char *path)
{
    const char *slash = strrchr(path, '/');
    return slash ? slash + 1 : path;
}

static bool parse_number(const char *text, uint64_t *out)
{
    unsigned base = 10;
    if (text[0] == '0' && (text[1] == 'x' || text[1] == 'X')) {
        base = 16;
        text += 2;
    }
    if (*text == '\0')
        return false;
    uint64_t v = 0;
    for (; *text; text++) {
        unsigned digit;
        if (*text >= '0' && *text <= '9')
            digit = (unsigned)(*text - '0');
        else if (base == 16 && *text >= 'a' && *text <= 'f')
            digit = (unsigned)(*text - 'a' + 10);
        else if (base == 16 && *text >= 'A' && *text <= 'F')
            digit = (unsigned)(*text - 'A' + 10);
        else
            return false;
        if (v > (UINT64_MAX - digit) / base)
            return false;
        v = v * base + digit;
    }
    *out = v;
    return true;
}

void options_usage(const char *program, const option_t *options, size_t count)
{
    printf("usage: %s", base_name(program));
    for (size_t i = 0; i < count; i++)
        printf(" [%s N]", options[i].name);
    printf("\n");
    for (size_t i = 0; i < count; i++)
        printf("  %-16s %s (%" PRIu64 "..%" PRIu64 ", default %" PRIu64 ")\n", options[i].name, options[i].help,
               options[i].min, options[i].max, *options[i].value);
}

/* One `--name N` or `--name=N` at argv[*i] (advanced past its value); false
 * after printing the problem. */
static bool parse_one(int argc, char **argv, int *i, const option_t *options, size_t count,
                      const option_t **found, uint64_t *value)
{
    const char *program = base_name(argv[0]);
    const char *arg = argv[*i];
    const char *eq = strchr(arg, '=');
    size_t name_length = eq ? (size_t)(eq - arg) : strlen(arg);
    const option_t *opt = NULL;
    for (size_t k = 0; k < count && !opt; k++)
        if (strlen(options[k].name) == name_length && strncmp(options[k].name, arg, name_length) == 0)
            opt = &options[k];
    if (!opt) {
        printf("%s: unknown argument '%s'\n", program, arg);
        return false;
    }
    const char *text = eq ? eq + 1 : (*i + 1 < argc ? argv[++*i] : NULL);
    if (!text || !parse_number(text, value)) {
        printf("%s: %s needs a number, got '%s'\n", program, opt->name, text ? text : "nothing");
        return false;
    }
    if (*value < opt->min || *value > opt->max) {
        printf("%s: %s %" PRIu64 " is out of range %" PRIu64 "..%" PRIu64 "\n", program, opt->name, *value,
               opt->min, opt->max);
        return false;
    }
    *found = opt;
    return true;
}

int options_parse(int argc, char **argv, const option_t *options, size_t count)
{
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--help") == 0) {
            options_usage(argv[0], options, count);
            return 1;
        }
    }
    /* Check everything first, so a usage message shows the defaults, not half-parsed values. */
    for (int pass = 0; pass < 2; pass++) {
        for (int i = 1; i < argc; i++) {
            const option_t *opt;
            uint64_t v;
            if (!parse_one(argc, argv, &i, options, count, &opt, &v)) {
                options_usage(argv[0], options, count);
                return -1;
            }
            if (pass == 1)
                *opt->value = v;
        }
    }
    return 0;
}
