/* args: parsing of option values. Each parser fills err (exit status 2) with
 * "NAME: expected ..., found "TEXT"", NAME being the option ("--size") or the scene
 * key ("ssao_samples") being read, and returns -1; the caller prints it. */
#ifndef EM_ARGS_H
#define EM_ARGS_H

#include <stdbool.h>

#include "emerald.h"

int em_arg_size(const char *name, const char *text, int *width, int *height, em_error *err);
int em_arg_int(const char *name, const char *text, long min, long max, int *out, em_error *err);
int em_arg_float(const char *name, const char *text, double min, double max, float *out,
                 em_error *err);
int em_arg_on_off(const char *name, const char *text, bool *out, em_error *err);
int em_arg_color(const char *name, const char *text, float out[3], em_error *err);
/* `count` comma-separated finite numbers of any sign, e.g. a position X,Y,Z. */
int em_arg_numbers(const char *name, const char *text, int count, float *out,
                   const char *expected, em_error *err);
/* One of choices (count of them); *index is its position. */
int em_arg_choice(const char *name, const char *text, const char *const *choices, int count,
                  int *index, em_error *err);

/* Prints a usage error with the hint to the command's --help; returns EM_EXIT_USAGE. */
int em_usage_error(const char *command, const char *format, ...)
    __attribute__((format(printf, 2, 3)));

#endif
