/* args: option value parsing with messages that name the option. */
#include "args.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"

#define EM_MAX_IMAGE_SIDE 16384

int em_usage_error(const char *command, const char *format, ...)
{
    va_list args;
    va_start(args, format);
    fputs("emerald: error: ", stderr);
    vfprintf(stderr, format, args);
    fprintf(stderr, "\n(see 'emerald %s --help')\n", command);
    va_end(args);
    return EM_EXIT_USAGE;
}

static int fail(const char *option, const char *text, const char *expected)
{
    fprintf(stderr, "emerald: error: %s: expected %s, found \"%s\"\n", option, expected, text);
    return -1;
}

int em_arg_int(const char *option, const char *text, long min, long max, int *out)
{
    char *end;
    errno = 0;
    long value = strtol(text, &end, 10);
    if (errno || end == text || *end || value < min || value > max) {
        char expected[96];
        snprintf(expected, sizeof expected, "a whole number from %ld to %ld", min, max);
        return fail(option, text, expected);
    }
    *out = (int)value;
    return 0;
}

int em_arg_float(const char *option, const char *text, double min, double max, float *out)
{
    char *end;
    errno = 0;
    double value = strtod(text, &end);
    if (errno || end == text || *end || !isfinite(value) || value < min || value > max) {
        char expected[96];
        snprintf(expected, sizeof expected, "a number from %g to %g", min, max);
        return fail(option, text, expected);
    }
    *out = (float)value;
    return 0;
}

int em_arg_size(const char *option, const char *text, int *width, int *height)
{
    if (!isdigit((unsigned char)text[0]) || !strpbrk(text, "xX") ||
        !isdigit((unsigned char)strpbrk(text, "xX")[1]))
        return fail(option, text, "WIDTHxHEIGHT, e.g. 1280x720");
    char *end;
    errno = 0;
    long w = strtol(text, &end, 10);
    if (errno || end == text || (*end != 'x' && *end != 'X'))
        return fail(option, text, "WIDTHxHEIGHT, e.g. 1280x720");
    const char *rest = end + 1;
    long h = strtol(rest, &end, 10);
    if (errno || end == rest || *end)
        return fail(option, text, "WIDTHxHEIGHT, e.g. 1280x720");
    if (w < 1 || h < 1 || w > EM_MAX_IMAGE_SIDE || h > EM_MAX_IMAGE_SIDE) {
        char expected[96];
        snprintf(expected, sizeof expected, "each side from 1 to %d", EM_MAX_IMAGE_SIDE);
        return fail(option, text, expected);
    }
    *width = (int)w;
    *height = (int)h;
    return 0;
}

int em_arg_on_off(const char *option, const char *text, bool *out)
{
    if (strcmp(text, "on") == 0)
        *out = true;
    else if (strcmp(text, "off") == 0)
        *out = false;
    else
        return fail(option, text, "on or off");
    return 0;
}

int em_arg_color(const char *option, const char *text, float out[3])
{
    char *end;
    const char *c = text;
    for (int i = 0; i < 3; i++) {
        errno = 0;
        double value = strtod(c, &end);
        if (errno || end == c || !isfinite(value) || value < 0 || (i < 2 && *end != ',') ||
            (i == 2 && *end))
            return fail(option, text, "three numbers >= 0 as R,G,B (linear)");
        out[i] = (float)value;
        c = end + 1;
    }
    return 0;
}

int em_arg_numbers(const char *option, const char *text, int count, float *out,
                   const char *expected)
{
    const char *c = text;
    for (int i = 0; i < count; i++) {
        char *end;
        errno = 0;
        double value = strtod(c, &end);
        bool separator_ok = i < count - 1 ? *end == ',' : *end == '\0';
        if (errno || end == c || !isfinite(value) || !separator_ok)
            return fail(option, text, expected);
        out[i] = (float)value;
        c = end + 1;
    }
    return 0;
}
