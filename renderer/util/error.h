/* error: the error record every module fills, the exit codes of the CLI contract, and
 * the one place that formats messages and warnings for stderr. */
#ifndef EM_ERROR_H
#define EM_ERROR_H

/* Exit codes (DESIGN.md, man/emerald.1). */
enum {
    EM_EXIT_OK = 0,
    EM_EXIT_COMPARE_FAILED = 1,
    EM_EXIT_USAGE = 2,
    EM_EXIT_INPUT = 3,   /* bad scene, model or image */
    EM_EXIT_OUTPUT = 4,  /* output I/O error */
    EM_EXIT_CONTEXT = 5, /* no usable GL/EGL context */
};

typedef struct {
    int exit_code;
    char message[1024]; /* already formatted: "FILE:LINE:COL: what is wrong" or plain */
} em_error;

/* Fills err with a message prefixed by "FILE:LINE:COL: " (line/col 0 are left out,
 * file NULL leaves out the location). Always returns -1, so callers can
 * `return em_error_set(...)`. */
int em_error_set(em_error *err, int exit_code, const char *file, int line, int col,
                 const char *format, ...) __attribute__((format(printf, 6, 7)));

/* Prints "emerald: error: MESSAGE" to stderr. */
void em_error_print(const em_error *err);

/* Prints "emerald: warning: ..." to stderr unless warnings are silenced. */
void em_warn(const char *format, ...) __attribute__((format(printf, 1, 2)));
void em_warn_silence(int silent);

#endif
