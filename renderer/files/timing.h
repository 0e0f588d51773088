/* timing: the per-frame timing rows and the logs they go to: a CSV or JSON Lines table
 * (--timings) and a Chrome trace-event file (--trace), each written under a temporary
 * name and renamed into place when the render ends well.
 *
 * Columns: one per GPU timer slot of the pipeline's pass table (their names come from
 * it, in its order), then the CPU stages of writing a frame (read-back, encode, write).
 * No GL here: gpu/timer.h fills the rows. */
#ifndef EM_TIMING_H
#define EM_TIMING_H

#include <stdbool.h>

#include "error.h"
#include "util.h"

#define EM_MAX_GPU_SLOTS 16

typedef enum { EM_CPU_READBACK, EM_CPU_ENCODE, EM_CPU_WRITE, EM_CPU_STAGE_COUNT } em_cpu_stage;

#define EM_MAX_TIMING_COLUMNS (EM_MAX_GPU_SLOTS + EM_CPU_STAGE_COUNT)

/* The columns of a row: gpu_count GPU slots, then the CPU stages. */
typedef struct {
    int gpu_count;
    int count; /* gpu_count + EM_CPU_STAGE_COUNT */
    const char *names[EM_MAX_TIMING_COLUMNS];
} em_timing_columns;

/* GPU slot names (from the pass table) followed by "readback", "encode", "write". */
void em_timing_columns_make(em_timing_columns *columns, const char *const *gpu_names,
                            int gpu_count);

/* The column index of a CPU stage. */
int em_timing_cpu_column(const em_timing_columns *columns, em_cpu_stage stage);

/* One frame's row of the log. */
typedef struct {
    long frame;
    double time;          /* path time */
    double start_seconds; /* wall clock at the frame's start, since the render began */
    double pass_ms[EM_MAX_TIMING_COLUMNS];
    double total_ms;      /* wall time of the whole frame */
    int meshes_drawn, meshes_culled;
    long triangles_drawn;
    int lights_shaded;
    long resident_kb;     /* the process's resident memory after the frame */
} em_frame_timing;

/* Where the rows go: a CSV or JSON Lines file and/or a Chrome trace-event file. */
typedef struct {
    em_timing_columns columns;
    em_atomic_file table;
    bool jsonl;
    em_atomic_file trace;
    bool trace_has_events;
    em_frame_timing *rows; /* rows kept in memory (em_timing_log_keep_rows), or NULL */
    long row_count, row_capacity;
} em_timing_log;

double em_wall_seconds(void);

/* Opens the files (either path may be NULL); the table's format follows its extension
 * (.csv or .jsonl). Files are written under temporary names and renamed by close. */
int em_timing_log_open(em_timing_log *log, const em_timing_columns *columns,
                       const char *table_path, const char *trace_path, em_error *err);
/* Also keeps up to capacity rows in log->rows (freed by close). */
int em_timing_log_keep_rows(em_timing_log *log, long capacity, em_error *err);
int em_timing_log_row(em_timing_log *log, const em_frame_timing *row, bool sync, em_error *err);
int em_timing_log_close(em_timing_log *log, bool keep, em_error *err);

#endif
