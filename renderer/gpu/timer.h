/* timer: how long each GPU timer slot of a frame takes, and the frame's CPU stages,
 * gathered into em_frame_timing rows (files/timing.h writes them).
 *
 * GPU slots are timed in one of two ways:
 *  - GPU clock (default): a glQueryCounter timestamp at each slot boundary, read back
 *    EM_TIMER_LATENCY frames later so that reading never stalls the pipeline. On a real
 *    GPU this is the time the GPU spent; on llvmpipe the queries only see command
 *    submission, not rasterisation, and read near zero.
 *  - CPU clock (--timings-sync): a glFinish at each boundary and the wall time between:
 *    trustworthy everywhere, but the finishes serialise CPU and GPU, so the frame gets
 *    slower.
 * CPU stages (read-back, encode, write) are always wall time. */
#ifndef EM_TIMER_H
#define EM_TIMER_H

#include <epoxy/gl.h>
#include <stdbool.h>

#include "error.h"
#include "timing.h"

#define EM_TIMER_LATENCY 3 /* frames between a timestamp and its read-back */
#define EM_TIMER_SLOTS 8   /* rows in flight: latency, frames being written, margin */

typedef struct {
    bool enabled;
    bool sync;      /* CPU clock with a glFinish per slot */
    double origin;  /* wall clock when the render began */
    em_timing_columns columns;
    GLuint queries[EM_TIMER_SLOTS][EM_MAX_GPU_SLOTS + 1];
    bool idle[EM_TIMER_SLOTS][EM_MAX_GPU_SLOTS]; /* a slot in which nothing drew: 0 ms */
    em_frame_timing pending[EM_TIMER_SLOTS];
    bool written[EM_TIMER_SLOTS]; /* its files are written (or there are none) */
    long frames_begun; /* frames whose GPU passes were recorded */
    long frames_done;  /* rows handed to the log */
    double mark_seconds;
    int current_slot;
} em_timer;

/* Needs a current context when enabled. origin: em_wall_seconds of the render's start
 * (frames' start_seconds count from it). */
void em_timer_init(em_timer *timer, const em_timing_columns *columns, bool enabled, bool sync,
                   double origin);
void em_timer_destroy(em_timer *timer);

/* Frame boundaries (a NULL or disabled timer ignores them): begin before the first GPU
 * pass of a frame; mark after each pass with its GPU slot, in slot order (a slot marked
 * twice, by two passes sharing it, ends at the second mark), and whether it drew (a slot
 * that did not is timed 0, not the time between two marks); after the GPU passes, the
 * frame's CPU work is added with em_timer_add_cpu. */
void em_timer_begin_frame(em_timer *timer, long frame, double time);
void em_timer_mark(em_timer *timer, int gpu_slot, bool drew);
void em_timer_add_cpu(em_timer *timer, em_cpu_stage stage, double seconds);

/* The row index the frame being rendered will get. */
long em_timer_next_row(const em_timer *timer);

/* Ends the frame's GPU and read-back part. */
void em_timer_end_frame(em_timer *timer, const em_frame_timing *counts);

/* CPU time of an earlier frame's row, not yet logged (asynchronous read-back). */
void em_timer_add_cpu_row(em_timer *timer, long row, em_cpu_stage stage, double seconds);

/* The writer thread has written the files of row `row`, taking these times. */
void em_timer_written(em_timer *timer, long row, double encode_seconds, double write_seconds);

/* Logs, in order, the rows that are written and whose GPU timestamps are due (all
 * written ones when final). */
int em_timer_log_ready(em_timer *timer, em_timing_log *log, bool final, em_error *err);

#endif
