/* timing: how long each pass of each frame takes, and the per-frame log of it.
 *
 * GPU passes are timed in one of two ways:
 *  - GPU clock (default): a glQueryCounter timestamp at each pass boundary, read back
 *    EM_TIMER_LATENCY frames later so that reading never stalls the pipeline. On a real
 *    GPU this is the time the GPU spent; on llvmpipe the queries only see command
 *    submission, not rasterisation, and read near zero.
 *  - CPU clock (--timings-sync): a glFinish at each boundary and the wall time between:
 *    trustworthy everywhere, but the finishes serialise CPU and GPU, so the frame gets
 *    slower.
 * CPU work (read-back, encode, write) is always wall time. */
#ifndef EM_TIMING_H
#define EM_TIMING_H

#include <epoxy/gl.h>
#include <stdbool.h>
#include <stdio.h>

#include "error.h"

typedef enum {
    EM_PASS_GEOMETRY,
    EM_PASS_SSAO,
    EM_PASS_BLUR,
    EM_PASS_LIGHTING, /* the forward pass in --mode forward */
    EM_PASS_FLAT,
    EM_PASS_RESOLVE,  /* tone map and transfer, or a buffer view */
    EM_GPU_PASS_COUNT,
    EM_PASS_READBACK = EM_GPU_PASS_COUNT,
    EM_PASS_ENCODE,
    EM_PASS_WRITE,
    EM_PASS_COUNT
} em_pass;

#define EM_TIMER_LATENCY 3 /* frames between a timestamp and its read-back */
#define EM_TIMER_SLOTS 8   /* rows in flight: latency, frames being written, margin */

/* One frame's row of the log. */
typedef struct {
    long frame;
    double time;          /* path time */
    double start_seconds; /* wall clock at the frame's start, since the render began */
    double pass_ms[EM_PASS_COUNT];
    double total_ms;      /* wall time of the whole frame */
    int meshes_drawn, meshes_culled;
    long triangles_drawn;
    int lights_shaded;
    long resident_kb;     /* the process's resident memory after the frame */
} em_frame_timing;

typedef struct {
    bool enabled;
    bool sync;      /* CPU clock with a glFinish per pass */
    double origin;  /* wall clock when the render began */
    GLuint queries[EM_TIMER_SLOTS][EM_GPU_PASS_COUNT + 1];
    em_frame_timing pending[EM_TIMER_SLOTS];
    bool written[EM_TIMER_SLOTS]; /* its files are written (or there are none) */
    long frames_begun; /* frames whose GPU passes were recorded */
    long frames_done;  /* rows handed to the log */
    double mark_seconds;
    int current_slot;
} em_timer;

/* Where the rows go: a CSV or JSON Lines file and/or a Chrome trace-event file. */
typedef struct {
    FILE *table;
    bool jsonl;
    FILE *trace;
    bool trace_has_events;
    char table_path[4096], table_temporary[4200];
    char trace_path[4096], trace_temporary[4200];
    em_frame_timing *rows; /* rows kept in memory (em_timing_log_keep_rows), or NULL */
    long row_count, row_capacity;
} em_timing_log;

double em_wall_seconds(void);

/* Needs a current context when enabled. */
void em_timer_init(em_timer *timer, bool enabled, bool sync);
void em_timer_destroy(em_timer *timer);

/* Frame boundaries (a NULL or disabled timer ignores them): begin before the first GPU pass of a frame; mark after each GPU pass
 * (in pass order); after the GPU passes, the frame's CPU work is added with
 * em_timer_add_cpu. */
void em_timer_begin_frame(em_timer *timer, long frame, double time);
void em_timer_mark(em_timer *timer, em_pass pass);
void em_timer_add_cpu(em_timer *timer, em_pass pass, double seconds);

/* The row index the frame being rendered will get. */
long em_timer_next_row(const em_timer *timer);

/* Ends the frame's GPU and read-back part. */
void em_timer_end_frame(em_timer *timer, const em_frame_timing *counts);

/* CPU time of an earlier frame's row, not yet logged (asynchronous read-back). */
void em_timer_add_cpu_row(em_timer *timer, long row, em_pass pass, double seconds);

/* The writer thread has written the files of row `row`, taking these times. */
void em_timer_written(em_timer *timer, long row, double encode_seconds, double write_seconds);

/* Logs, in order, the rows that are written and whose GPU timestamps are due (all
 * written ones when final). */
int em_timer_log_ready(em_timer *timer, em_timing_log *log, bool final, em_error *err);

/* Opens the files (either path may be NULL); the table's format follows its extension
 * (.csv or .jsonl). Files are written under temporary names and renamed by close. */
int em_timing_log_open(em_timing_log *log, const char *table_path, const char *trace_path,
                       em_error *err);
/* Also keeps up to capacity rows in log->rows (freed by close). */
int em_timing_log_keep_rows(em_timing_log *log, long capacity, em_error *err);
int em_timing_log_row(em_timing_log *log, const em_frame_timing *row, bool sync, em_error *err);
int em_timing_log_close(em_timing_log *log, bool keep, em_error *err);

const char *em_pass_name(em_pass pass);

#endif
