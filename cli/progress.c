/* progress: a one-line progress bar redrawn in place with '\r', never wider than the
 * terminal (a line that wraps would scroll instead of being redrawn). */
#include "progress.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <time.h>
#include <unistd.h>

#define BAR_WIDTH 30
#define MIN_BAR_WIDTH 5

double em_now_seconds(void)
{
    struct timespec now;
    clock_gettime(CLOCK_MONOTONIC, &now);
    return (double)now.tv_sec + now.tv_nsec * 1e-9;
}

void em_progress_start(em_progress *progress, long total, bool quiet)
{
    progress->enabled = !quiet && isatty(STDERR_FILENO);
    progress->total = total;
    progress->start_seconds = em_now_seconds();
}

/* The terminal's width: TIOCGWINSZ, else COLUMNS, else 80. */
static int terminal_columns(void)
{
    struct winsize size;
    if (ioctl(STDERR_FILENO, TIOCGWINSZ, &size) == 0 && size.ws_col > 0)
        return size.ws_col;
    const char *columns = getenv("COLUMNS");
    int value = columns ? atoi(columns) : 0;
    return value > 0 ? value : 80;
}

static void format_duration(double seconds, char *out, size_t size)
{
    long s = (long)(seconds + 0.5);
    snprintf(out, size, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
}

void em_progress_update(em_progress *progress, long done)
{
    if (!progress->enabled)
        return;
    double elapsed = em_now_seconds() - progress->start_seconds;
    double rate = elapsed > 0 ? done / elapsed : 0;
    char left[32] = "?";
    if (rate > 0)
        format_duration((progress->total - done) / rate, left, sizeof left);
    char text[160];
    snprintf(text, sizeof text, "%ld/%ld frames  %.2f frames/s  %s left", done,
             progress->total, rate, left);
    /* the last column is left free: writing into it wraps on some terminals */
    int room = terminal_columns() - 1, length = (int)strlen(text);
    int width = room - length - 3 < BAR_WIDTH ? room - length - 3 : BAR_WIDTH;
    char bar[BAR_WIDTH + 4] = "";
    if (width >= MIN_BAR_WIDTH) {
        int filled = progress->total ? (int)(width * done / progress->total) : width;
        bar[0] = '[';
        for (int i = 0; i < width; i++)
            bar[1 + i] = i < filled ? '#' : '.';
        memcpy(bar + 1 + width, "] ", 3);
    }
    if (length > room)
        text[room > 0 ? room : 0] = '\0';
    fprintf(stderr, "\r%s%s\033[K", bar, text);
    fflush(stderr);
}

void em_progress_finish(em_progress *progress)
{
    if (progress->enabled)
        fputc('\n', stderr);
}
