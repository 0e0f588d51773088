/* timing: pass timers and the CSV / JSON Lines / Chrome trace logs. */
#include "timing.h"

#include "output.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

static const char *const PASS_NAMES[EM_PASS_COUNT] = {
    "geometry", "ssao", "blur", "lighting", "flat", "resolve", "readback", "encode", "write",
};

const char *em_pass_name(em_pass pass)
{
    return PASS_NAMES[pass];
}

double em_wall_seconds(void)
{
    struct timespec now;
    clock_gettime(CLOCK_MONOTONIC, &now);
    return (double)now.tv_sec + now.tv_nsec * 1e-9;
}

/* ---------------------------------------------------------------- timer */

/* Resident set size from /proc (Linux); 0 where it cannot be read. */
static long resident_kb(void)
{
    FILE *file = fopen("/proc/self/statm", "r");
    long pages = 0, resident = 0;
    if (!file)
        return 0;
    if (fscanf(file, "%ld %ld", &pages, &resident) != 2)
        resident = 0;
    fclose(file);
    return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

void em_timer_init(em_timer *timer, bool enabled, bool sync)
{
    memset(timer, 0, sizeof *timer);
    timer->enabled = enabled;
    timer->sync = sync;
    timer->origin = em_wall_seconds();
    if (enabled && !sync)
        glGenQueries(EM_TIMER_SLOTS * (EM_GPU_PASS_COUNT + 1), &timer->queries[0][0]);
}

void em_timer_destroy(em_timer *timer)
{
    if (timer->enabled && !timer->sync)
        glDeleteQueries(EM_TIMER_SLOTS * (EM_GPU_PASS_COUNT + 1), &timer->queries[0][0]);
    memset(timer, 0, sizeof *timer);
}

void em_timer_begin_frame(em_timer *timer, long frame, double time)
{
    if (!timer || !timer->enabled)
        return;
    timer->current_slot = (int)(timer->frames_begun % EM_TIMER_SLOTS);
    timer->written[timer->current_slot] = false;
    em_frame_timing *row = &timer->pending[timer->current_slot];
    memset(row, 0, sizeof *row);
    row->frame = frame;
    row->time = time;
    if (timer->sync)
        glFinish(); /* nothing of the frame before may count towards its first pass */
    timer->mark_seconds = em_wall_seconds();
    row->start_seconds = timer->mark_seconds - timer->origin;
    if (!timer->sync)
        glQueryCounter(timer->queries[timer->current_slot][0], GL_TIMESTAMP);
}

void em_timer_mark(em_timer *timer, em_pass pass)
{
    if (!timer || !timer->enabled)
        return;
    if (!timer->sync) {
        glQueryCounter(timer->queries[timer->current_slot][pass + 1], GL_TIMESTAMP);
        return;
    }
    glFinish();
    double now = em_wall_seconds();
    timer->pending[timer->current_slot].pass_ms[pass] = (now - timer->mark_seconds) * 1e3;
    timer->mark_seconds = now;
}

void em_timer_add_cpu(em_timer *timer, em_pass pass, double seconds)
{
    if (timer && timer->enabled)
        timer->pending[timer->current_slot].pass_ms[pass] += seconds * 1e3;
}

/* Fills the GPU pass times of a slot from its timestamps (waiting if need be). */
static void read_gpu_times(em_timer *timer, int slot)
{
    GLuint64 stamps[EM_GPU_PASS_COUNT + 1];
    for (int i = 0; i <= EM_GPU_PASS_COUNT; i++)
        glGetQueryObjectui64v(timer->queries[slot][i], GL_QUERY_RESULT, &stamps[i]);
    for (int p = 0; p < EM_GPU_PASS_COUNT; p++)
        timer->pending[slot].pass_ms[p] = (double)(stamps[p + 1] - stamps[p]) * 1e-6;
}

static int log_slot(em_timer *timer, int slot, em_timing_log *log, em_error *err)
{
    if (!timer->sync)
        read_gpu_times(timer, slot);
    timer->frames_done++;
    return em_timing_log_row(log, &timer->pending[slot], timer->sync, err);
}

long em_timer_next_row(const em_timer *timer)
{
    return timer->frames_begun;
}

void em_timer_end_frame(em_timer *timer, const em_frame_timing *counts)
{
    if (!timer || !timer->enabled)
        return;
    em_frame_timing *row = &timer->pending[timer->current_slot];
    row->total_ms = (em_wall_seconds() - timer->origin - row->start_seconds) * 1e3;
    row->meshes_drawn = counts->meshes_drawn;
    row->meshes_culled = counts->meshes_culled;
    row->triangles_drawn = counts->triangles_drawn;
    row->lights_shaded = counts->lights_shaded;
    row->resident_kb = resident_kb();
    timer->frames_begun++;
}

void em_timer_add_cpu_row(em_timer *timer, long row, em_pass pass, double seconds)
{
    if (timer && timer->enabled && row >= timer->frames_done && row <= timer->frames_begun)
        timer->pending[row % EM_TIMER_SLOTS].pass_ms[pass] += seconds * 1e3;
}

void em_timer_written(em_timer *timer, long row, double encode_seconds, double write_seconds)
{
    if (!timer || !timer->enabled || row < timer->frames_done || row >= timer->frames_begun)
        return;
    int slot = (int)(row % EM_TIMER_SLOTS);
    timer->pending[slot].pass_ms[EM_PASS_ENCODE] += encode_seconds * 1e3;
    timer->pending[slot].pass_ms[EM_PASS_WRITE] += write_seconds * 1e3;
    timer->written[slot] = true;
}

int em_timer_log_ready(em_timer *timer, em_timing_log *log, bool final, em_error *err)
{
    while (timer && timer->enabled && timer->frames_done < timer->frames_begun) {
        int slot = (int)(timer->frames_done % EM_TIMER_SLOTS);
        bool gpu_due = timer->sync || final ||
                       timer->frames_done < timer->frames_begun - EM_TIMER_LATENCY;
        if (!timer->written[slot] || !gpu_due)
            break;
        if (log_slot(timer, slot, log, err))
            return -1;
    }
    return 0;
}

/* ---------------------------------------------------------------- log files */

static FILE *open_temporary(const char *path, char *path_copy, char *temporary, em_error *err)
{
    snprintf(path_copy, 4096, "%s", path);
    snprintf(temporary, 4200, "%s.tmp%ld", path, (long)getpid());
    if (em_output_make_parent_folders(path, err))
        return NULL;
    FILE *file = fopen(temporary, "w");
    if (!file)
        em_error_set(err, EM_EXIT_OUTPUT, path, 0, 0, "cannot write: %s", strerror(errno));
    return file;
}

static void write_table_header(FILE *file)
{
    fputs("frame,time,clock", file);
    for (int p = 0; p < EM_PASS_COUNT; p++)
        fprintf(file, ",%s_ms", PASS_NAMES[p]);
    fputs(",total_ms,meshes_drawn,meshes_culled,triangles_drawn,lights_shaded,resident_kb\n", file);
}

int em_timing_log_open(em_timing_log *log, const char *table_path, const char *trace_path,
                       em_error *err)
{
    memset(log, 0, sizeof *log);
    if (table_path) {
        const char *dot = strrchr(table_path, '.');
        log->jsonl = dot && strcmp(dot, ".jsonl") == 0;
        if (!(log->table = open_temporary(table_path, log->table_path, log->table_temporary, err)))
            return -1;
        if (!log->jsonl)
            write_table_header(log->table);
    }
    if (trace_path) {
        if (!(log->trace = open_temporary(trace_path, log->trace_path, log->trace_temporary, err))) {
            em_timing_log_close(log, false, err);
            return -1;
        }
        fputs("{\"displayTimeUnit\": \"ms\", \"traceEvents\": [\n", log->trace);
    }
    return 0;
}

static void write_csv_row(FILE *file, const em_frame_timing *row, bool sync)
{
    fprintf(file, "%ld,%.6g,%s", row->frame, row->time, sync ? "cpu" : "gpu");
    for (int p = 0; p < EM_PASS_COUNT; p++)
        fprintf(file, ",%.4f", row->pass_ms[p]);
    fprintf(file, ",%.4f,%d,%d,%ld,%d,%ld\n", row->total_ms, row->meshes_drawn,
            row->meshes_culled, row->triangles_drawn, row->lights_shaded, row->resident_kb);
}

static void write_json_row(FILE *file, const em_frame_timing *row, bool sync)
{
    fprintf(file, "{\"frame\": %ld, \"time\": %.6g, \"clock\": \"%s\"", row->frame, row->time,
            sync ? "cpu" : "gpu");
    for (int p = 0; p < EM_PASS_COUNT; p++)
        fprintf(file, ", \"%s_ms\": %.4f", PASS_NAMES[p], row->pass_ms[p]);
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
    for (int p = 0; p < EM_PASS_COUNT; p++) {
        double duration = row->pass_ms[p] * 1e3;
        fprintf(log->trace,
                "%s{\"name\": \"%s\", \"cat\": \"%s\", \"ph\": \"X\", \"ts\": %.3f, "
                "\"dur\": %.3f, \"pid\": 1, \"tid\": %d, \"args\": {\"frame\": %ld}}",
                log->trace_has_events ? ",\n" : "", PASS_NAMES[p],
                p < EM_GPU_PASS_COUNT ? "gpu" : "cpu", at, duration,
                p < EM_GPU_PASS_COUNT ? 1 : 2, row->frame);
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
    if (log->table)
        (log->jsonl ? write_json_row : write_csv_row)(log->table, row, sync);
    if (log->trace)
        write_trace_events(log, row);
    if ((log->table && ferror(log->table)) || (log->trace && ferror(log->trace)))
        return em_error_set(err, EM_EXIT_OUTPUT, log->table ? log->table_path : log->trace_path,
                            0, 0, "cannot write the timing log");
    return 0;
}

static int finish_file(FILE *file, const char *temporary, const char *path, bool keep,
                       em_error *err)
{
    bool failed = ferror(file) != 0;
    failed |= fclose(file) != 0;
    if (!keep || failed || rename(temporary, path) != 0) {
        remove(temporary);
        if (keep)
            return em_error_set(err, EM_EXIT_OUTPUT, path, 0, 0, "cannot write: %s", strerror(errno));
    }
    return 0;
}

int em_timing_log_close(em_timing_log *log, bool keep, em_error *err)
{
    int status = 0;
    if (log->table)
        status |= finish_file(log->table, log->table_temporary, log->table_path, keep, err);
    if (log->trace) {
        fputs("\n]}\n", log->trace);
        status |= finish_file(log->trace, log->trace_temporary, log->trace_path, keep, err);
    }
    free(log->rows);
    memset(log, 0, sizeof *log);
    return status ? -1 : 0;
}
