/* progress: the progress bar of `emerald render` on stderr (only when it is a terminal):
 * frames done, frames per second and time left. */
#ifndef EM_PROGRESS_H
#define EM_PROGRESS_H

#include <stdbool.h>

typedef struct {
    bool enabled;
    long total;
    double start_seconds;
} em_progress;

double em_now_seconds(void);

void em_progress_start(em_progress *progress, long total, bool quiet);
void em_progress_update(em_progress *progress, long done);
void em_progress_finish(em_progress *progress);

#endif
