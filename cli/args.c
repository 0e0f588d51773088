/* args: option value parsing with messages that name the option. */
#include "args.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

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

static int fail(const char *name, const char *text, const char *expected, em_error *err)
{
    return em_error_set(err, EM_EXIT_USAGE, NULL, 0, 0, "%s: expected %s, found \"%s\"", name,
                        expected, text);
}

int em_arg_int(const char *name, const char *text, long min, long max, int *out, em_error *err)
{
    char *end;
    errno = 0;
    long value = strtol(text, &end, 10);
    if (errno || end == text || *end || value < min || value > max) {
        char expected[96];
        snprintf(expected, sizeof expected, "a whole number from %ld to %ld", min, max);
        return fail(name, text, expected, err);
    }
    *out = (int)value;
    return 0;
}

int em_arg_float(const char *name, const char *text, double min, double max, float *out,
                 em_error *err)
{
    char *end;
    errno = 0;
    double value = strtod(text, &end);
    if (errno || end == text || *end || !isfinite(value) || value < min || value > max) {
        char expected[96];
        snprintf(expected, sizeof expected, "a number from %g to %g", min, max);
        return fail(name, text, expected, err);
    }
    *out = (float)value;
    return 0;
}

int em_arg_size(const char *name, const char *text, int *width, int *height, em_error *err)
{
    static const char usage[] = "WIDTHxHEIGHT, e.g. 1280x720";
    if (!isdigit((unsigned char)text[0]) || !strpbrk(text, "xX") ||
        !isdigit((unsigned char)strpbrk(text, "xX")[1]))
        return fail(name, text, usage, err);
    char *end;
    errno = 0;
    long w = strtol(text, &end, 10);
    if (errno || end == text || (*end != 'x' && *end != 'X'))
        return fail(name, text, usage, err);
    const char *rest = end + 1;
    long h = strtol(rest, &end, 10);
    if (errno || end == rest || *end)
        return fail(name, text, usage, err);
    if (w < 1 || h < 1 || w > EM_MAX_IMAGE_SIDE || h > EM_MAX_IMAGE_SIDE) {
        char expected[96];
        snprintf(expected, sizeof expected, "each side from 1 to %d", EM_MAX_IMAGE_SIDE);
        return fail(name, text, expected, err);
    }
    *width = (int)w;
    *height = (int)h;
    return 0;
}

int em_arg_on_off(const char *name, const char *text, bool *out, em_error *err)
{
    if (strcmp(text, "on") == 0)
        *out = true;
    else if (strcmp(text, "off") == 0)
        *out = false;
    else
        return fail(name, text, "on or off", err);
    return 0;
}

int em_arg_color(const char *name, const char *text, float out[3], em_error *err)
{
    char *end;
    const char *c = text;
    for (int i = 0; i < 3; i++) {
        errno = 0;
        double value = strtod(c, &end);
        if (errno || end == c || !isfinite(value) || value < 0 || (i < 2 && *end != ',') ||
            (i == 2 && *end))
            return fail(name, text, "three numbers >= 0 as R,G,B (linear)", err);
        out[i] = (float)value;
        c = end + 1;
    }
    return 0;
}

int em_arg_numbers(const char *name, const char *text, int count, float *out,
                   const char *expected, em_error *err)
{
    const char *c = text;
    for (int i = 0; i < count; i++) {
        char *end;
        errno = 0;
        double value = strtod(c, &end);
        bool separator_ok = i < count - 1 ? *end == ',' : *end == '\0';
        if (errno || end == c || !isfinite(value) || !separator_ok)
            return fail(name, text, expected, err);
        out[i] = (float)value;
        c = end + 1;
    }
    return 0;
}

int em_arg_choice(const char *name, const char *text, const char *const *choices, int count,
                  int *index, em_error *err)
{
    for (int i = 0; i < count; i++)
        if (strcmp(text, choices[i]) == 0) {
            *index = i;
            return 0;
        }
    char expected[160] = "one of";
    for (int i = 0; i < count; i++)
        snprintf(expected + strlen(expected), sizeof expected - strlen(expected), "%s %s",
                 i ? "," : "", choices[i]);
    return fail(name, text, expected, err);
}
