/* timer: GPU timestamps or CPU-clock slot times, and the rows they make. */
#include "timer.h"

#include <stdio.h>
#include <string.h>
#include <unistd.h>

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

/* Every slot's boundary of every row in flight. */
#define QUERY_COUNT (EM_TIMER_SLOTS * (EM_MAX_GPU_SLOTS + 1))

void em_timer_init(em_timer *timer, const em_timing_columns *columns, bool enabled, bool sync,
                   double origin)
{
    memset(timer, 0, sizeof *timer);
    timer->enabled = enabled;
    timer->sync = sync;
    timer->columns = *columns;
    timer->origin = origin;
    if (enabled && !sync)
        glGenQueries(QUERY_COUNT, &timer->queries[0][0]);
}

void em_timer_destroy(em_timer *timer)
{
    if (timer->enabled && !timer->sync)
        glDeleteQueries(QUERY_COUNT, &timer->queries[0][0]);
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
    memset(timer->idle[timer->current_slot], 0, sizeof timer->idle[timer->current_slot]);
    row->frame = frame;
    row->time = time;
    if (timer->sync)
        glFinish(); /* nothing of the frame before may count towards its first pass */
    timer->mark_seconds = em_wall_seconds();
    row->start_seconds = timer->mark_seconds - timer->origin;
    if (!timer->sync)
        glQueryCounter(timer->queries[timer->current_slot][0], GL_TIMESTAMP);
}

void em_timer_mark(em_timer *timer, int gpu_slot, bool drew)
{
    if (!timer || !timer->enabled)
        return;
    timer->idle[timer->current_slot][gpu_slot] = !drew;
    if (!timer->sync) {
        glQueryCounter(timer->queries[timer->current_slot][gpu_slot + 1], GL_TIMESTAMP);
        return;
    }
    glFinish();
    double now = em_wall_seconds();
    if (drew)
        timer->pending[timer->current_slot].pass_ms[gpu_slot] += (now - timer->mark_seconds) * 1e3;
    timer->mark_seconds = now;
}

void em_timer_add_cpu(em_timer *timer, em_cpu_stage stage, double seconds)
{
    if (timer && timer->enabled)
        timer->pending[timer->current_slot].pass_ms[em_timing_cpu_column(&timer->columns, stage)] +=
            seconds * 1e3;
}

/* Fills the GPU slot times of a row from its timestamps (waiting if need be). */
static void read_gpu_times(em_timer *timer, int slot)
{
    GLuint64 stamps[EM_MAX_GPU_SLOTS + 1];
    int count = timer->columns.gpu_count;
    for (int i = 0; i <= count; i++)
        glGetQueryObjectui64v(timer->queries[slot][i], GL_QUERY_RESULT, &stamps[i]);
    for (int p = 0; p < count; p++)
        timer->pending[slot].pass_ms[p] =
            timer->idle[slot][p] ? 0.0 : (double)(stamps[p + 1] - stamps[p]) * 1e-6;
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

void em_timer_add_cpu_row(em_timer *timer, long row, em_cpu_stage stage, double seconds)
{
    if (timer && timer->enabled && row >= timer->frames_done && row <= timer->frames_begun)
        timer->pending[row % EM_TIMER_SLOTS].pass_ms[em_timing_cpu_column(&timer->columns, stage)] +=
            seconds * 1e3;
}

void em_timer_written(em_timer *timer, long row, double encode_seconds, double write_seconds)
{
    if (!timer || !timer->enabled || row < timer->frames_done || row >= timer->frames_begun)
        return;
    int slot = (int)(row % EM_TIMER_SLOTS);
    double *ms = timer->pending[slot].pass_ms;
    ms[em_timing_cpu_column(&timer->columns, EM_CPU_ENCODE)] += encode_seconds * 1e3;
    ms[em_timing_cpu_column(&timer->columns, EM_CPU_WRITE)] += write_seconds * 1e3;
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
