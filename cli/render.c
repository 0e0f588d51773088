/* render: `emerald render SCENE`: the frame loop, progress and exit codes.
 * Everything up to the GL context (scene, models, textures, options) is checked first,
 * so bad input never costs GPU work. */
#include "commands.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "args.h"
#include "context.h"
#include "frame.h"
#include "frame_output.h"
#include "frame_selection.h"
#include "framespec.h"
#include "load.h"
#include "options.h"
#include "output.h"
#include "pipeline.h"
#include "progress.h"
#include "job.h"
#include "render.h"
#include "render_args.h"
#include "signals.h"
#include "size_limits.h"
#include "timing.h"

static void print_settings(const em_render_request *r, const em_context *context,
                           const em_render_options *o, const em_scene *scene,
                           long frame_count)
{
    if (!r->verbose)
        return;
    fprintf(stderr, "emerald: %s: %s, OpenGL %s\n", context->platform, context->renderer,
            context->version);
    fprintf(stderr, "emerald: %s: %d instances, %d lights; %ld frames at %dx%d; SSAO %s "
                    "(%d samples, radius %g, bias %g, blur %s)\n",
            scene->file_path, scene->instance_count, em_scene_light_count(scene), frame_count,
            o->width, o->height, o->ssao ? "on" : "off", o->ssao_samples, o->ssao_radius,
            o->ssao_bias, o->ssao_blur ? "on" : "off");
    if (o->light_limit >= 0 && o->light_limit < em_scene_light_count(scene))
        fprintf(stderr, "emerald: --lights %d: shading %d of the scene's %d lights\n",
                o->light_limit, o->light_limit, em_scene_light_count(scene));
}

/* ---------------------------------------------------------------- frame loop */

typedef struct {
    const em_render_request *request;
    const em_scene *scene;
    const em_assets *assets;
    const em_camera_source *camera;
    const em_render_options *options;
    const em_frame_spec *frames;
    em_frame_state *state;
    em_pipeline *pipeline;
    em_frame_output *output;
    em_timer *timer;
    em_timing_log *log;
} frame_loop;

static void print_summary(const frame_loop *loop, long frames, double seconds, long culled,
                          long drawn)
{
    if (loop->request->verbose && frames > 0)
        fprintf(stderr, "emerald: %ld frames in %.2f s (%.3f s per frame); per frame %.1f meshes "
                        "drawn, %.1f culled\n",
                frames, seconds, seconds / frames, (double)drawn / frames,
                (double)culled / frames);
}

/* One frame: place, render, write, and log its timings. */
static int render_one(frame_loop *loop, long frame, bool need_gbuffer, em_error *err)
{
    em_frame_evaluate(loop->state, loop->scene, loop->assets, loop->camera, loop->options, frame);
    em_timer_begin_frame(loop->timer, frame, loop->state->time);
    em_pipeline_render(loop->pipeline, loop->scene, loop->assets, loop->state, loop->options,
                       need_gbuffer, loop->timer);
    if (em_frame_output_write(loop->output, loop->pipeline, loop->state, loop->scene,
                              loop->options, frame, err))
        return -1;
    const em_frame_state *s = loop->state;
    em_frame_timing counts = {.meshes_drawn = s->lit_draw_count + s->flat_draw_count,
                              .meshes_culled = s->culled_count,
                              .triangles_drawn = s->triangles_drawn,
                              .lights_shaded = s->light_count};
    em_timer_end_frame(loop->timer, &counts);
    return em_timer_log_ready(loop->timer, loop->log, false, err);
}

/* 0, or 128 + the signal that stopped the loop once the frames begun were written. */
static int stop_status(long written)
{
    int signal_number = em_signals_caught();
    if (!signal_number)
        return 0;
    fprintf(stderr, "emerald: %s: stopped after %ld frames, each written and logged\n",
            em_signal_name(signal_number), written);
    return 128 + signal_number;
}

static int render_frames(frame_loop *loop)
{
    em_progress progress;
    em_frame_counts counts;
    em_frame_count(loop->request, loop->frames, &counts);
    em_frame_counts_print(loop->request, &counts);
    long total = counts.selected, done = 0;
    em_progress_start(&progress, total, loop->request->quiet);
    double start = em_now_seconds();
    long culled = 0, drawn = 0;
    bool need_gbuffer = em_frame_output_needs_gbuffer(loop->output);
    em_error err = {0};
    for (long i = 0, frame; i < loop->frames->frame_count && !em_signals_caught(); i++) {
        if (!em_frame_selected(loop->request, loop->frames, i, &frame))
            continue;
        if (render_one(loop, frame, need_gbuffer, &err)) {
            em_progress_finish(&progress);
            em_error_print(&err);
            em_frame_output_finish(loop->output, loop->pipeline, &err); /* nothing half-written is left */
            return err.exit_code;
        }
        culled += loop->state->culled_count;
        drawn += loop->state->lit_draw_count + loop->state->flat_draw_count;
        em_progress_update(&progress, ++done);
    }
    em_progress_finish(&progress);
    if (em_frame_output_finish(loop->output, loop->pipeline, &err) ||
        em_timer_log_ready(loop->timer, loop->log, true, &err)) {
        em_error_print(&err);
        return err.exit_code;
    }
    print_summary(loop, done, em_now_seconds() - start, culled, drawn);
    return stop_status(done);
}

/* Runs the frames with the timer and logs of --timings / --trace. */
static int render_logged(const em_render_request *r, frame_loop *loop, em_pipeline *pipeline)
{
    em_error err = {0};
    em_timer timer;
    em_timing_log log;
    bool timed = r->timings_path || r->trace_path;
    if (em_timing_log_open(&log, r->timings_path, r->trace_path, &err)) {
        em_error_print(&err);
        return err.exit_code;
    }
    em_timer_init(&timer, timed, r->timings_sync);
    em_signals_catch(); /* after this, a stop keeps the logs: nothing is left half-written */
    loop->pipeline = pipeline;
    loop->timer = &timer;
    loop->log = &log;
    loop->output->timer = &timer;
    int status = render_frames(loop);
    em_timer_destroy(&timer);
    bool stopped = status > 128;
    if (em_timing_log_close(&log, status == 0 || stopped, &err) && (status == 0 || stopped)) {
        em_error_print(&err);
        status = err.exit_code;
    }
    em_signals_release();
    return status;
}

/* Makes the context and pipeline and runs the frames; frees what it made. */
static int render_on_gpu(const em_render_request *r, frame_loop *loop)
{
    em_error err = {0};
    em_context context;
    em_context_options context_options = {r->gpu_index, 0};
    if (em_context_create(&context_options, &context, &err)) {
        em_error_print(&err);
        return err.exit_code;
    }
    em_frame_counts counts; /* -v says what this process renders, not the whole list */
    em_frame_count(r, loop->frames, &counts);
    print_settings(r, &context, loop->options, loop->scene, counts.selected);
    em_pipeline pipeline;
    memset(&pipeline, 0, sizeof pipeline);
    int status;
    if (em_limits_check_targets(loop->options, &err) ||
        em_pipeline_create(&pipeline, loop->options, loop->assets,
                           em_scene_light_count(loop->scene), &err)) {
        em_error_print(&err);
        status = err.exit_code;
    } else {
        status = render_logged(r, loop, &pipeline);
    }
    em_pipeline_destroy(&pipeline);
    em_context_destroy(&context);
    return status;
}

/* The scene, camera file, models and texture files of the job. */
static int protect_inputs(em_frame_output *output, const em_job *job, em_error *err)
{
    int count = 2 + job->assets.model_count + job->assets.image_count, n = 0;
    const char **paths = calloc((size_t)count, sizeof *paths);
    if (!paths)
        return em_error_set(err, EM_EXIT_OUTPUT, NULL, 0, 0, "out of memory");
    paths[n++] = job->scene.file_path;
    paths[n++] = job->camera_scene.file_path;
    for (int i = 0; i < job->assets.model_count; i++)
        paths[n++] = job->assets.models[i].path;
    for (int i = 0; i < job->assets.image_count; i++)
        paths[n++] = job->assets.images[i].name; /* embedded ones name no file */
    int status = em_frame_output_protect(output, paths, n, err);
    free(paths);
    return status;
}

/* Renders frames with timing on the CPU clock, writing nothing. */
static int measured_frames(frame_loop *loop, long warmup, long repeat, em_error *err)
{
    bool need_gbuffer = em_frame_output_needs_gbuffer(loop->output);
    em_timer *timer = loop->timer;
    long first = em_frame_spec_at(loop->frames, 0);
    loop->timer = loop->output->timer = NULL; /* warm-up frames are not timed */
    for (long w = 0; w < warmup; w++)
        if (render_one(loop, first, need_gbuffer, err))
            return -1;
    loop->timer = loop->output->timer = timer;
    for (long r = 0; r < repeat; r++)
        for (long i = 0; i < loop->frames->frame_count; i++)
            if (render_one(loop, em_frame_spec_at(loop->frames, i), need_gbuffer, err))
                return -1;
    if (em_frame_output_finish(loop->output, loop->pipeline, err))
        return -1;
    return em_timer_log_ready(timer, loop->log, true, err);
}

int em_render_measure(const em_render_request *request, em_job *job, long warmup, long repeat,
                      em_timing_log *log)
{
    em_error err = {0};
    em_output_request output_request = request->output;
    output_request.no_write = true;
    em_frame_output output;
    em_pipeline pipeline;
    memset(&pipeline, 0, sizeof pipeline);
    em_timer timer;
    int failed = em_timing_log_open(log, NULL, NULL, &err) ||
                 em_timing_log_keep_rows(log, repeat * job->frames.frame_count, &err) ||
                 em_limits_check_memory(&job->options, &output_request, &err) ||
                 em_limits_check_targets(&job->options, &err) ||
                 em_frame_output_init(&output, &output_request, &job->options, &err);
    if (!failed && em_pipeline_create(&pipeline, &job->options, &job->assets,
                                      em_scene_light_count(&job->scene), &err) == 0) {
        em_timer_init(&timer, true, true);
        output.timer = &timer;
        frame_loop loop = {request, &job->scene, &job->assets, &job->camera, &job->options,
                           &job->frames, &job->state, &pipeline, &output, &timer, log};
        failed = measured_frames(&loop, warmup, repeat, &err) != 0;
        em_timer_destroy(&timer);
        em_frame_output_free(&output);
    } else if (!failed) {
        failed = 1;
        em_frame_output_free(&output);
    }
    em_pipeline_destroy(&pipeline);
    if (failed) {
        em_error_print(&err);
        return err.exit_code ? err.exit_code : EM_EXIT_OUTPUT;
    }
    return 0;
}

int em_command_render(int argc, char **argv)
{
    em_render_request request;
    int status = em_render_parse_arguments("render", argc, argv, &request);
    if (status >= 0)
        return status;
    em_job job;
    if ((status = em_job_prepare(&request, &job)))
        return status;
    em_frame_warn_repeats(&request, &job.frames);
    em_error err = {0};
    em_frame_output output;
    if (em_limits_check_memory(&job.options, &request.output, &err)) {
        em_error_print(&err);
        em_job_free(&job);
        return err.exit_code;
    }
    if (em_frame_output_init(&output, &request.output, &job.options, &err) ||
        protect_inputs(&output, &job, &err)) {
        em_error_print(&err);
        em_job_free(&job);
        return err.exit_code;
    }
    frame_loop loop = {&request, &job.scene, &job.assets, &job.camera, &job.options,
                       &job.frames, &job.state, NULL, &output, NULL, NULL};
    status = render_on_gpu(&request, &loop);
    em_frame_output_free(&output);
    em_job_free(&job);
    return status;
}
