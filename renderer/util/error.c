/* error: formatting of error records and warnings. */
#include "error.h"

#include <stdarg.h>
#include <stdio.h>

static int warnings_silenced;

int em_error_set(em_error *err, int exit_code, const char *file, int line, int col,
                 const char *format, ...)
{
    if (!err)
        return -1;
    err->exit_code = exit_code;
    size_t used = 0;
    int n = 0;
    if (file && line > 0 && col > 0)
        n = snprintf(err->message, sizeof err->message, "%s:%d:%d: ", file, line, col);
    else if (file && line > 0)
        n = snprintf(err->message, sizeof err->message, "%s:%d: ", file, line);
    else if (file)
        n = snprintf(err->message, sizeof err->message, "%s: ", file);
    if (n > 0)
        used = (size_t)n < sizeof err->message ? (size_t)n : sizeof err->message - 1;
    va_list args;
    va_start(args, format);
    vsnprintf(err->message + used, sizeof err->message - used, format, args);
    va_end(args);
    return -1;
}

void em_error_print(const em_error *err)
{
    fprintf(stderr, "emerald: error: %s\n", err->message);
}

void em_warn_silence(int silent)
{
    warnings_silenced = silent;
}

void em_warn(const char *format, ...)
{
    if (warnings_silenced)
        return;
    va_list args;
    va_start(args, format);
    fputs("emerald: warning: ", stderr);
    vfprintf(stderr, format, args);
    fputc('\n', stderr);
    va_end(args);
}
