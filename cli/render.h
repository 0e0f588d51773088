/* render.h: what other commands take from `emerald render`: rendering a prepared job on
 * the current context and measuring it (for `emerald sweep`). */
#ifndef EM_RENDER_H
#define EM_RENDER_H

#include "job.h"
#include "render_args.h"
#include "timing.h"

/* Renders the job's first frame `warmup` times untimed, then its frame list `repeat`
 * times, writing nothing, with the CPU clock (a finish after every pass). Needs a
 * current context. On success log->rows holds repeat * frame_count rows; close the log
 * with em_timing_log_close. Returns 0 or an exit status (printed). */
int em_render_measure(const em_render_request *request, em_job *job, long warmup, long repeat,
                      em_timing_log *log);

#endif
