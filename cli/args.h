/* args: parsing of option values shared by the subcommands; each failure prints
 * "emerald: error: --OPTION: what is wrong" and returns -1 (exit status 2). */
#ifndef EM_ARGS_H
#define EM_ARGS_H

#include <stdbool.h>

int em_arg_size(const char *option, const char *text, int *width, int *height);
int em_arg_int(const char *option, const char *text, long min, long max, int *out);
int em_arg_float(const char *option, const char *text, double min, double max, float *out);
int em_arg_on_off(const char *option, const char *text, bool *out);
int em_arg_color(const char *option, const char *text, float out[3]);
/* `count` comma-separated finite numbers of any sign, e.g. a position X,Y,Z. */
int em_arg_numbers(const char *option, const char *text, int count, float *out,
                   const char *expected);

/* Prints a usage error and returns EM_EXIT_USAGE. */
int em_usage_error(const char *command, const char *format, ...)
    __attribute__((format(printf, 2, 3)));

#endif
