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

/* Start-up stages, each measured once per process (man/emerald.1, TIMING): where each
 * first began (em_wall_seconds) and the seconds it took in all. Texture decoding runs on
 * worker threads beside the import: its time overlaps import's. */
typedef enum {
    EM_STAGE_CONTEXT, EM_STAGE_PARSE, EM_STAGE_IMPORT, EM_STAGE_DECODE, EM_STAGE_UPLOAD,
    EM_STAGE_SHADERS, EM_STAGE_FIRST_FRAME, EM_STAGE_FIRST_WRITE, EM_STAGE_COUNT
} em_stage;

typedef struct {
    double start[EM_STAGE_COUNT];
    double seconds[EM_STAGE_COUNT];
    bool measured[EM_STAGE_COUNT];
} em_stage_times;

/* "context", "parse", "import", "decode", "upload", "shaders", "first_frame",
 * "first_write": the names in -v, the JSON Lines record and the trace. */
const char *em_stage_name(em_stage stage);
/* Adds end - start to the stage (start: its first beginning). */
void em_stage_add(em_stage_times *times, em_stage stage, double start, double end);
/* The measured stages of from into into. */
void em_stage_merge(em_stage_times *into, const em_stage_times *from);
/* The earliest start of a measured stage, or fallback when none is. */
double em_stage_origin(const em_stage_times *times, double fallback);

/* Opens the files (either path may be NULL); the table's format follows its extension
 * (.csv or .jsonl). Files are written under temporary names and renamed by close. */
int em_timing_log_open(em_timing_log *log, const em_timing_columns *columns,
                       const char *table_path, const char *trace_path, em_error *err);
/* Also keeps up to capacity rows in log->rows (freed by close). */
int em_timing_log_keep_rows(em_timing_log *log, long capacity, em_error *err);
int em_timing_log_row(em_timing_log *log, const em_frame_timing *row, bool sync, em_error *err);
/* The start-up record: a JSON Lines line {"startup": {"context_ms": ..., ...}} (the CSV's
 * header and rows stay as they are) and one trace event per stage (category "startup",
 * tid 10 + the stage, at the stage's start since origin). Unmeasured stages: null, and no
 * event. */
int em_timing_log_startup(em_timing_log *log, const em_stage_times *stages, double origin,
                          em_error *err);
int em_timing_log_close(em_timing_log *log, bool keep, em_error *err);

#endif
