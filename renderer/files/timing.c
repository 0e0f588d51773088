/* timing: timing rows and the CSV / JSON Lines / Chrome trace logs. */
#include "timing.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static const char *const CPU_STAGE_NAMES[EM_CPU_STAGE_COUNT] = {"readback", "encode", "write"};

void em_timing_columns_make(em_timing_columns *columns, const char *const *gpu_names,
                            int gpu_count)
{
    memset(columns, 0, sizeof *columns);
    columns->gpu_count = gpu_count;
    for (int i = 0; i < gpu_count; i++)
        columns->names[i] = gpu_names[i];
    for (int i = 0; i < EM_CPU_STAGE_COUNT; i++)
        columns->names[gpu_count + i] = CPU_STAGE_NAMES[i];
    columns->count = gpu_count + EM_CPU_STAGE_COUNT;
}

int em_timing_cpu_column(const em_timing_columns *columns, em_cpu_stage stage)
{
    return columns->gpu_count + (int)stage;
}

double em_wall_seconds(void)
{
    struct timespec now;
    clock_gettime(CLOCK_MONOTONIC, &now);
    return (double)now.tv_sec + now.tv_nsec * 1e-9;
}

/* ---------------------------------------------------------------- start-up stages */

static const char *const STAGE_NAMES[EM_STAGE_COUNT] = {
    "context", "parse", "import", "decode", "upload", "shaders", "first_frame", "first_write"};

const char *em_stage_name(em_stage stage)
{
    return STAGE_NAMES[stage];
}

void em_stage_add(em_stage_times *times, em_stage stage, double start, double end)
{
    if (!times->measured[stage] || start < times->start[stage])
        times->start[stage] = start;
    times->seconds[stage] += end - start;
    times->measured[stage] = true;
}

void em_stage_merge(em_stage_times *into, const em_stage_times *from)
{
    for (int s = 0; s < EM_STAGE_COUNT; s++)
        if (from->measured[s]) {
            into->start[s] = from->start[s];
            into->seconds[s] = from->seconds[s];
            into->measured[s] = true;
        }
}

double em_stage_origin(const em_stage_times *times, double fallback)
{
    double origin = fallback;
    for (int s = 0; s < EM_STAGE_COUNT; s++)
        if (times->measured[s] && times->start[s] < origin)
            origin = times->start[s];
    return origin;
}

/* ---------------------------------------------------------------- log files */


static void write_table_header(FILE *file, const em_timing_columns *columns)
{
    fputs("frame,time,clock", file);
    for (int p = 0; p < columns->count; p++)
        fprintf(file, ",%s_ms", columns->names[p]);
    fputs(",total_ms,meshes_drawn,meshes_culled,triangles_drawn,lights_shaded,resident_kb\n", file);
}

int em_timing_log_open(em_timing_log *log, const em_timing_columns *columns,
                       const char *table_path, const char *trace_path, em_error *err)
{
    memset(log, 0, sizeof *log);
    log->columns = *columns;
    if (table_path) {
        const char *dot = strrchr(table_path, '.');
        log->jsonl = dot && strcmp(dot, ".jsonl") == 0;
        if (em_atomic_open(&log->table, table_path, "w", err))
            return -1;
        if (!log->jsonl)
            write_table_header(log->table.file, &log->columns);
    }
    if (trace_path) {
        if (em_atomic_open(&log->trace, trace_path, "w", err)) {
            em_timing_log_close(log, false, err);
            return -1;
        }
        fputs("{\"displayTimeUnit\": \"ms\", \"traceEvents\": [\n", log->trace.file);
    }
    return 0;
}

static void write_csv_row(FILE *file, const em_timing_columns *columns, const em_frame_timing *row,
                          bool sync)
{
    fprintf(file, "%ld,%.6g,%s", row->frame, row->time, sync ? "cpu" : "gpu");
    for (int p = 0; p < columns->count; p++)
        fprintf(file, ",%.4f", row->pass_ms[p]);
    fprintf(file, ",%.4f,%d,%d,%ld,%d,%ld\n", row->total_ms, row->meshes_drawn,
            row->meshes_culled, row->triangles_drawn, row->lights_shaded, row->resident_kb);
}

static void write_json_row(FILE *file, const em_timing_columns *columns, const em_frame_timing *row,
                           bool sync)
{
    fprintf(file, "{\"frame\": %ld, \"time\": %.6g, \"clock\": \"%s\"", row->frame, row->time,
            sync ? "cpu" : "gpu");
    for (int p = 0; p < columns->count; p++)
        fprintf(file, ", \"%s_ms\": %.4f", columns->names[p], row->pass_ms[p]);
    fprintf(file, ", \"total_ms\": %.4f, \"meshes_drawn\": %d, \"meshes_culled\": %d, "
                  "\"triangles_drawn\": %ld, \"lights_shaded\": %d, \"resident_kb\": %ld}\n",
            row->total_ms, row->meshes_drawn, row->meshes_culled, row->triangles_drawn,
            row->lights_shaded, row->resident_kb);
}

/* Chrome trace "complete" events: one per pass, laid end to end from the frame's start
 * (GPU-clock passes are placed as if they ran back to back). */
static void write_trace_events(em_timing_log *log, const em_frame_timing *row)
{
    double at = row->start_seconds * 1e6;
    const em_timing_columns *columns = &log->columns;
    for (int p = 0; p < columns->count; p++) {
        bool gpu = p < columns->gpu_count;
        double duration = row->pass_ms[p] * 1e3;
        fprintf(log->trace.file,
                "%s{\"name\": \"%s\", \"cat\": \"%s\", \"ph\": \"X\", \"ts\": %.3f, "
                "\"dur\": %.3f, \"pid\": 1, \"tid\": %d, \"args\": {\"frame\": %ld}}",
                log->trace_has_events ? ",\n" : "", columns->names[p], gpu ? "gpu" : "cpu", at,
                duration, gpu ? 1 : 2, row->frame);
        log->trace_has_events = true;
        at += duration;
    }
}

int em_timing_log_keep_rows(em_timing_log *log, long capacity, em_error *err)
{
    log->rows = calloc((size_t)(capacity > 0 ? capacity : 1), sizeof *log->rows);
    log->row_capacity = capacity;
    log->row_count = 0;
    return log->rows ? 0 : em_error_set(err, EM_EXIT_OUTPUT, NULL, 0, 0, "out of memory for timings");
}

int em_timing_log_row(em_timing_log *log, const em_frame_timing *row, bool sync, em_error *err)
{
    if (log->rows && log->row_count < log->row_capacity)
        log->rows[log->row_count++] = *row;
    FILE *table = log->table.file, *trace = log->trace.file;
    if (table)
        (log->jsonl ? write_json_row : write_csv_row)(table, &log->columns, row, sync);
    if (trace)
        write_trace_events(log, row);
    if ((table && ferror(table)) || (trace && ferror(trace)))
        return em_error_set(err, EM_EXIT_OUTPUT, table ? log->table.path : log->trace.path,
                            0, 0, "cannot write the timing log");
    return 0;
}

static void write_startup_json(FILE *file, const em_stage_times *stages)
{
    fputs("{\"startup\": {", file);
    for (int s = 0; s < EM_STAGE_COUNT; s++) {
        fprintf(file, "%s\"%s_ms\": ", s ? ", " : "", STAGE_NAMES[s]);
        if (stages->measured[s])
            fprintf(file, "%.4f", stages->seconds[s] * 1e3);
        else
            fputs("null", file);
    }
    fputs("}}\n", file);
}

/* A row of its own per stage: decode overlaps import (worker threads) and the shaders
 * built at the first frame's passes fall inside first_frame. */
#define EM_TRACE_STARTUP_TID 10

static void write_startup_events(em_timing_log *log, const em_stage_times *stages, double origin)
{
    for (int s = 0; s < EM_STAGE_COUNT; s++) {
        if (!stages->measured[s])
            continue;
        fprintf(log->trace.file,
                "%s{\"name\": \"%s\", \"cat\": \"startup\", \"ph\": \"X\", "
                "\"ts\": %.3f, \"dur\": %.3f, \"pid\": 1, \"tid\": %d}",
                log->trace_has_events ? ",\n" : "", STAGE_NAMES[s],
                (stages->start[s] - origin) * 1e6, stages->seconds[s] * 1e6,
                EM_TRACE_STARTUP_TID + s);
        log->trace_has_events = true;
    }
}

int em_timing_log_startup(em_timing_log *log, const em_stage_times *stages, double origin,
                          em_error *err)
{
    FILE *table = log->table.file, *trace = log->trace.file;
    if (table && log->jsonl)
        write_startup_json(table, stages);
    if (trace)
        write_startup_events(log, stages, origin);
    if ((table && ferror(table)) || (trace && ferror(trace)))
        return em_error_set(err, EM_EXIT_OUTPUT, table ? log->table.path : log->trace.path,
                            0, 0, "cannot write the timing log");
    return 0;
}

int em_timing_log_close(em_timing_log *log, bool keep, em_error *err)
{
    int status = 0;
    status |= em_atomic_close(&log->table, keep, err);
    if (log->trace.file)
        fputs("\n]}\n", log->trace.file);
    status |= em_atomic_close(&log->trace, keep, err);
    free(log->rows);
    memset(log, 0, sizeof *log);
    return status ? -1 : 0;
}
