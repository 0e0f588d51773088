/* batch: the frame loop's body (evaluate, render, write, log) and its handles. */
#include "batch.h"

#include <stdlib.h>
#include <string.h>

#include "job.h"

/* ---------------------------------------------------------------- set-up */

static em_output_request output_request(const em_batch_desc *desc)
{
    const char *dot = strrchr(desc->pattern, '.');
    return (em_output_request){
        .pattern = desc->pattern,
        .exr = dot && strcmp(dot, ".exr") == 0,
        .aovs = desc->aovs,
        .exr_precision = desc->exr_float  ? EM_EXR_ALL_FLOAT
                         : desc->exr_half ? EM_EXR_ALL_HALF
                                          : EM_EXR_MIXED,
        .exr_compression = desc->exr_compression,
        .contact_sheet = desc->contact_sheet,
        .png_level = desc->png_level,
        .png_filter = desc->png_filter,
        .no_write = desc->no_write,
    };
}

/* The scene, camera file, models and texture files of the world. */
static int protect_inputs(em_frame_output *output, const em_world *world, em_error *err)
{
    const em_assets *assets = &world->assets;
    int count = 2 + assets->model_count + assets->image_count, n = 0;
    const char **paths = calloc((size_t)count, sizeof *paths);
    if (!paths)
        return em_error_set(err, EM_EXIT_OUTPUT, NULL, 0, 0, "out of memory");
    paths[n++] = world->scene.file_path;
    paths[n++] = world->camera_scene.file_path;
    for (int i = 0; i < assets->model_count; i++)
        paths[n++] = assets->models[i].path;
    for (int i = 0; i < assets->image_count; i++)
        paths[n++] = assets->images[i].name; /* embedded ones name no file */
    int status = em_frame_output_protect(output, paths, n, err);
    free(paths);
    return status;
}

static void make_columns(em_timing_columns *columns)
{
    const char *names[EM_MAX_GPU_SLOTS];
    int count = em_pass_slot_count();
    for (int i = 0; i < count; i++)
        names[i] = em_pass_slot_name(i);
    em_timing_columns_make(columns, names, count);
}

static int open_logs(em_batch *b, em_error *err)
{
    const em_batch_desc *d = &b->desc;
    make_columns(&b->columns);
    if (em_timing_log_open(&b->log, &b->columns, d->timings_path, d->trace_path, err))
        return -1;
    b->log_open = true;
    if (d->keep_rows > 0 && em_timing_log_keep_rows(&b->log, d->keep_rows, err))
        return -1;
    bool timed = d->timings_path || d->trace_path || d->keep_rows > 0;
    em_timer_init(&b->timer, &b->columns, timed, d->timings_sync, b->origin);
    b->timer_ready = true;
    b->output.timer = &b->timer;
    return 0;
}

int em_batch_create(em_renderer *renderer, const em_world *world, const em_batch_desc *desc,
                    em_batch **out, em_error *err)
{
    *out = NULL;
    em_batch *b = calloc(1, sizeof *b);
    if (!b)
        return em_error_set(err, EM_EXIT_OUTPUT, NULL, 0, 0, "out of memory");
    b->renderer = renderer;
    b->options = world->options;
    em_stage_merge(&b->stages, &world->stages);
    em_stage_merge(&b->stages, &renderer->stages);
    b->origin = em_stage_origin(&b->stages, em_wall_seconds());
    b->desc = *desc;
    em_output_request request = output_request(desc);
    if (request.exr && !em_exr_can_compress(desc->exr_compression)) {
        free(b);
        return em_error_set(err, EM_EXIT_USAGE, NULL, 0, 0,
                            "--exr-compression: the OpenEXRCore library here cannot write "
                            "DWAA/DWAB files (OpenEXR 3.1 lacks them); use zip or piz");
    }
    if (em_frame_output_init(&b->output, &request, &b->options, err)) {
        free(b);
        return -1;
    }
    b->output_ready = true;
    b->need_gbuffer = em_frame_output_needs_gbuffer(&b->output);
    b->need_ids = em_frame_output_needs_ids(&b->output);
    if (em_frame_output_writes_ids(&b->output)) {
        b->id_manifest = em_id_manifest_json(&world->state.ids, &world->scene, &world->assets);
        if (!b->id_manifest) {
            em_batch_destroy(b);
            return em_error_set(err, EM_EXIT_OUTPUT, NULL, 0, 0, "out of memory for the id manifest");
        }
        b->output.id_manifest = b->id_manifest;
    }
    if ((desc->aovs >> EM_AOV_CRYPTOMATTE & 1u) && request.exr) {
        if (em_cryptomatte_init(&b->crypto, &world->state.ids, &world->scene, &world->assets, err)) {
            em_batch_destroy(b);
            return -1;
        }
        b->output.crypto = &b->crypto;
    }
    if (protect_inputs(&b->output, world, err) || open_logs(b, err)) {
        em_batch_destroy(b);
        return -1;
    }
    *out = b;
    return 0;
}

/* ---------------------------------------------------------------- frames */

int em_batch_render(em_batch *b, em_world *world, long frame, em_frame_info *info,
                    em_error *err)
{
    /* warm-up frames are not timed */
    bool first = b->frames_rendered == 0;
    const em_program_book *book = &b->renderer->pipeline.programs.book;
    double start = em_wall_seconds(), compiled = book->seconds;
    em_timer *timer = b->frames_rendered++ < b->desc.untimed_frames ? NULL : &b->timer;
    b->output.timer = timer;
    em_frame_info shown;
    em_world_evaluate(world, frame, &shown);
    if (info)
        *info = shown;
    em_timer_begin_frame(timer, frame, world->state.time);
    em_pass_inputs inputs = {&world->scene, &world->assets, &world->state, &b->options.frame,
                             b->need_gbuffer, b->need_ids, b->output.request.exr};
    em_pipeline_render(&b->renderer->pipeline, &inputs, timer);
    if (info) {
        info->lighting = b->renderer->pipeline.lit_by;
        info->lights_unrolled = b->renderer->pipeline.lights_unrolled;
    }
    if (em_frame_output_write(&b->output, &b->renderer->pipeline, &world->state, &world->scene,
                              &b->options, frame, err))
        return -1;
    if (book->failed) { /* a program its passes needed for the first time */
        *err = book->err;
        return -1;
    }
    if (first) {
        /* the GL works asynchronously: the first frame is done when its read-back is,
         * and nothing would overlap with it yet anyway; its programs' building is the
         * shaders stage's */
        glFinish();
        em_stage_add(&b->stages, EM_STAGE_FIRST_FRAME, start,
                     em_wall_seconds() - (book->seconds - compiled));
    }
    em_frame_timing counts = {.meshes_drawn = shown.meshes_drawn,
                              .meshes_culled = shown.meshes_culled,
                              .triangles_drawn = shown.triangles_drawn,
                              .lights_shaded = shown.lights_shaded};
    em_timer_end_frame(timer, &counts);
    return em_timer_log_ready(timer, &b->log, false, err);
}

static em_stage_times stages_now(const em_batch *b);

/* The writer's time for the first frame's files, once they are written. */
static void note_first_write(em_batch *b)
{
    em_writer *writer = &b->output.writer;
    pthread_mutex_lock(&writer->lock);
    if (writer->first_written && !b->stages.measured[EM_STAGE_FIRST_WRITE])
        em_stage_add(&b->stages, EM_STAGE_FIRST_WRITE, writer->first_start,
                     writer->first_start + writer->first_seconds);
    pthread_mutex_unlock(&writer->lock);
}

int em_batch_finish(em_batch *b, bool keep_logs, em_error *err)
{
    b->output.timer = &b->timer;
    int status = em_frame_output_finish(&b->output, &b->renderer->pipeline, err);
    note_first_write(b);
    if (status == 0 && keep_logs)
        status = em_timer_log_ready(&b->timer, &b->log, true, err);
    em_stage_times stages = stages_now(b);
    if (status == 0 && keep_logs && b->log_open)
        status = em_timing_log_startup(&b->log, &stages, b->origin, err);
    b->rows = b->log.rows; /* kept past the log's closing */
    b->row_count = b->log.row_count;
    b->log.rows = NULL;
    em_error close_err = {0};
    if (b->log_open && em_timing_log_close(&b->log, keep_logs && status == 0, &close_err) &&
        status == 0) {
        *err = close_err;
        status = -1;
    }
    b->log_open = false;
    return status;
}

int em_batch_column_count(const em_batch *b)
{
    return b->columns.count;
}

const char *em_batch_column_name(const em_batch *b, int column)
{
    return b->columns.names[column];
}

long em_batch_row_count(const em_batch *b)
{
    return b->rows ? b->row_count : 0;
}

double em_batch_row_ms(const em_batch *b, long row, int column)
{
    const em_frame_timing *timing = &b->rows[row];
    return column < 0 ? timing->total_ms : timing->pass_ms[column];
}

int em_batch_stage_count(void)
{
    return EM_STAGE_COUNT;
}

const char *em_batch_stage_name(int stage)
{
    return em_stage_name((em_stage)stage);
}

/* The stages with the shaders' time so far (programs are built as frames need them). */
static em_stage_times stages_now(const em_batch *b)
{
    em_stage_times stages = b->stages;
    const em_program_book *book = &b->renderer->pipeline.programs.book;
    if (book->built > 0)
        em_stage_add(&stages, EM_STAGE_SHADERS, book->first_start,
                     book->first_start + book->seconds);
    return stages;
}

double em_batch_stage_seconds(const em_batch *b, int stage)
{
    em_stage_times stages = stages_now(b);
    return stages.measured[stage] ? stages.seconds[stage] : -1.0;
}

int em_batch_programs_built(const em_batch *b)
{
    return b->renderer->pipeline.programs.book.built;
}

void em_batch_destroy(em_batch *b)
{
    if (!b)
        return;
    if (b->log_open) {
        em_error ignored = {0};
        em_timing_log_close(&b->log, false, &ignored);
    }
    if (b->timer_ready)
        em_timer_destroy(&b->timer);
    if (b->output_ready)
        em_frame_output_free(&b->output);
    free(b->rows);
    free(b->id_manifest);
    em_cryptomatte_free(&b->crypto);
    free(b);
}
