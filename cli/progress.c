/* progress: a one-line progress bar redrawn in place with '\r'. */
#include "progress.h"

#include <stdio.h>
#include <time.h>
#include <unistd.h>

#define BAR_WIDTH 30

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
    int filled = progress->total ? (int)(BAR_WIDTH * done / progress->total) : BAR_WIDTH;
    char bar[BAR_WIDTH + 1];
    for (int i = 0; i < BAR_WIDTH; i++)
        bar[i] = i < filled ? '#' : '.';
    bar[BAR_WIDTH] = '\0';
    fprintf(stderr, "\r[%s] %ld/%ld frames  %.2f frames/s  %s left \033[K", bar, done,
            progress->total, rate, left);
    fflush(stderr);
}

void em_progress_finish(em_progress *progress)
{
    if (progress->enabled)
        fputc('\n', stderr);
}
