/* signals: SIGTERM, SIGINT and SIGHUP recorded for the frame loop (signals.h). */
#include "signals.h"

#include <signal.h>
#include <stdbool.h>
#include <stdio.h>

static const int CAUGHT[] = {SIGTERM, SIGINT, SIGHUP};
#define CAUGHT_COUNT (int)(sizeof CAUGHT / sizeof CAUGHT[0])

static volatile sig_atomic_t caught_signal;
static struct sigaction previous[CAUGHT_COUNT];
static bool installed[CAUGHT_COUNT];

static void on_signal(int signal_number)
{
    if (caught_signal) {
        /* asked twice: the user does not want to wait for the frame in flight */
        struct sigaction fallback = {.sa_handler = SIG_DFL};
        sigemptyset(&fallback.sa_mask);
        sigaction(signal_number, &fallback, NULL);
        raise(signal_number);
        return;
    }
    caught_signal = signal_number;
}

void em_signals_catch(void)
{
    caught_signal = 0;
    struct sigaction action = {.sa_handler = on_signal, .sa_flags = SA_RESTART};
    sigemptyset(&action.sa_mask);
    for (int i = 0; i < CAUGHT_COUNT; i++)
        sigaddset(&action.sa_mask, CAUGHT[i]);
    for (int i = 0; i < CAUGHT_COUNT; i++) {
        installed[i] = false;
        if (sigaction(CAUGHT[i], NULL, &previous[i]) != 0 || previous[i].sa_handler == SIG_IGN)
            continue;
        installed[i] = sigaction(CAUGHT[i], &action, NULL) == 0;
    }
}

void em_signals_release(void)
{
    for (int i = 0; i < CAUGHT_COUNT; i++)
        if (installed[i])
            sigaction(CAUGHT[i], &previous[i], NULL);
}

int em_signals_caught(void)
{
    return caught_signal;
}

const char *em_signal_name(int signal_number)
{
    static char other[32];
    switch (signal_number) {
    case SIGTERM: return "SIGTERM";
    case SIGINT: return "SIGINT";
    case SIGHUP: return "SIGHUP";
    default: snprintf(other, sizeof other, "signal %d", signal_number); return other;
    }
}
