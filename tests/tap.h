/* tap: a minimal Test Anything Protocol emitter for the C unit tests; `prove` runs the
 * binaries and reads their plans. */
#ifndef EM_TAP_H
#define EM_TAP_H

#include <math.h>
#include <stdio.h>

static int tap_count, tap_failed;

#define TAP_OK(cond, ...)                                                                 \
    do {                                                                                  \
        int tap_pass_ = (cond) ? 1 : 0;                                                   \
        tap_count++;                                                                      \
        if (!tap_pass_)                                                                   \
            tap_failed++;                                                                 \
        printf("%s %d - ", tap_pass_ ? "ok" : "not ok", tap_count);                       \
        printf(__VA_ARGS__);                                                              \
        printf("\n");                                                                     \
        if (!tap_pass_)                                                                   \
            printf("#   failed at %s:%d: %s\n", __FILE__, __LINE__, #cond);               \
    } while (0)

#define TAP_NEAR(a, b, tol, ...)                                                          \
    do {                                                                                  \
        double tap_a_ = (a), tap_b_ = (b);                                                \
        TAP_OK(fabs(tap_a_ - tap_b_) <= (tol), __VA_ARGS__);                              \
        if (!(fabs(tap_a_ - tap_b_) <= (tol)))                                            \
            printf("#   got %.9g, expected %.9g (tolerance %g)\n", tap_a_, tap_b_,          \
                   (double)(tol));                                                        \
    } while (0)

/* A check of a target not met yet: reported as TODO, which prove counts as passing but
 * lists (and lists as "unexpectedly succeeded" once it passes). */
#define TAP_TODO(cond, reason, ...)                                                       \
    do {                                                                                  \
        int tap_pass_ = (cond) ? 1 : 0;                                                   \
        tap_count++;                                                                      \
        printf("%s %d - ", tap_pass_ ? "ok" : "not ok", tap_count);                       \
        printf(__VA_ARGS__);                                                              \
        printf(" # TODO %s\n", reason);                                                   \
    } while (0)

/* Prints the plan last and returns the exit status for main. */
static inline int tap_done(void)
{
    printf("1..%d\n", tap_count);
    return tap_failed ? 1 : 0;
}

#endif
