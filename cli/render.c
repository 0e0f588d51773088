/* render: `emerald render SCENE`: the frame loop, progress and exit codes, over the
 * public API (emerald.h). Everything up to the GL context (scene, models, textures,
 * options) is checked first, so bad input never costs GPU work. */
#include "commands.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "emerald.h"
#include "frame_selection.h"
#include "framespec.h"
#include "progress.h"
#include "request.h"
#include "signals.h"
#include "size_limits.h"

static const char RENDER_HELP[] =
    "Usage: emerald render SCENE|MODEL [options]\n"
    "\n"
    "Renders frames of an Emerald scene file through the deferred + SSAO pipeline. A model\n"
    "file that Assimp imports (obj, gltf, glb, dae, fbx, ply, stl, 3ds, ...) is rendered on\n"
    "its own: centred at the origin, lit by a key, a fill and a rim light scaled to its\n"
    "size, framed by the camera, SSAO radius scaled to it.\n";

static const char RENDER_FOOTER[] =
    "\n"
    "Exit status: 0 done, 2 usage error, 3 bad scene/model, 4 cannot write output,\n"
    "5 no usable OpenGL context, 128+N stopped by signal N (SIGTERM 143, SIGINT 130,\n"
    "SIGHUP 129) once the frame in flight is written and logged. See emerald(1).\n";

typedef struct {
    const em_request *request;
    const em_frame_spec *frames;
    const em_render_options *options;
    em_world *world;
    em_batch *batch;
} frame_loop;

static void print_settings(const frame_loop *loop, const em_device *device, long frame_count)
{
    if (!loop->request->verbose)
        return;
    em_device_info info = em_device_describe(device);
    const em_render_options *o = loop->options;
    em_world_summary world;
    em_world_summarise(loop->world, &world);
    fprintf(stderr, "emerald: %s: %s, OpenGL %s\n", info.platform, info.renderer, info.version);
    fprintf(stderr, "emerald: %s: %d instances, %d lights; %ld frames at %dx%d; SSAO %s "
                    "(%d samples, radius %g, bias %g, blur %s)\n",
            em_world_scene(loop->world)->file_path, world.instance_count, world.light_count,
            frame_count, o->renderer.width, o->renderer.height,
            o->frame.ssao ? "on" : "off", o->renderer.ssao_samples, o->frame.ssao_radius,
            o->frame.ssao_bias, o->frame.ssao_blur ? "on" : "off");
    if (o->frame.light_limit >= 0 && o->frame.light_limit < world.light_count)
        fprintf(stderr, "emerald: --lights %d: shading %d of the scene's %d lights\n",
                o->frame.light_limit, o->frame.light_limit, world.light_count);
}

/* What -v sums over the frames rendered. */
typedef struct {
    long culled, drawn;
    long fragment_lit, tiled_lit; /* frames by lighting pass */
    long unrolled_lit;            /* of the fragment pass's, with the lights unrolled */
} frame_totals;

static void add_frame(frame_totals *t, const em_frame_info *info)
{
    t->culled += info->meshes_culled;
    t->drawn += info->meshes_drawn;
    t->fragment_lit += info->lighting == EM_LIGHTING_FRAGMENT;
    t->tiled_lit += info->lighting == EM_LIGHTING_TILED;
    t->unrolled_lit += info->lights_unrolled;
}

static void print_summary(const frame_loop *loop, long frames, double seconds,
                          const frame_totals *t)
{
    if (!loop->request->verbose || frames <= 0)
        return;
    fprintf(stderr, "emerald: %ld frames in %.2f s (%.3f s per frame); per frame %.1f meshes "
                    "drawn, %.1f culled\n",
            frames, seconds, seconds / frames, (double)t->drawn / frames,
            (double)t->culled / frames);
    if (t->fragment_lit + t->tiled_lit == 0) /* --lighting auto decides by the lights in view */
        return;
    fprintf(stderr, "emerald: lighting pass: fragment in %ld frames", t->fragment_lit);
    if (t->unrolled_lit > 0)
        fprintf(stderr, " (%ld with the lights unrolled)", t->unrolled_lit);
    fprintf(stderr, ", tiled in %ld\n", t->tiled_lit);
}

/* One line: each start-up stage's seconds, "-" where it was not measured (no texture to
 * decode, no file written). */
static void print_startup(const frame_loop *loop)
{
    if (!loop->request->verbose)
        return;
    fprintf(stderr, "emerald: start-up:");
    for (int s = 0; s < em_batch_stage_count(); s++) {
        double seconds = em_batch_stage_seconds(loop->batch, s);
        fprintf(stderr, "%s %s ", s ? "," : "", em_batch_stage_name(s));
        if (seconds < 0)
            fprintf(stderr, "-");
        else
            fprintf(stderr, "%.3f s", seconds);
    }
    fprintf(stderr, "; %d shader programs built\n", em_batch_programs_built(loop->batch));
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
    frame_totals totals = {0};
    em_error err = {0};
    for (long i = 0, frame; i < loop->frames->frame_count && !em_signals_caught(); i++) {
        if (!em_frame_selected(loop->request, loop->frames, i, &frame))
            continue;
        em_frame_info info;
        if (em_batch_render(loop->batch, loop->world, frame, &info, &err)) {
            em_progress_finish(&progress);
            em_error_print(&err);
            em_error ignored = {0};
            em_batch_finish(loop->batch, false, &ignored); /* nothing half-written is left */
            return err.exit_code;
        }
        add_frame(&totals, &info);
        em_progress_update(&progress, ++done);
    }
    em_progress_finish(&progress);
    if (em_batch_finish(loop->batch, true, &err)) {
        em_error_print(&err);
        return err.exit_code;
    }
    print_summary(loop, done, em_now_seconds() - start, &totals);
    print_startup(loop);
    return stop_status(done);
}

static em_device_desc device_desc_of(const em_request *r)
{
    return (em_device_desc){.choose_gpu = r->choose_gpu, .gpu_index = r->gpu_index};
}

/* The device, made on a thread of its own while the world loads when a thread can be
 * made (NULL start: here). */
static int finish_device(const em_request *r, em_device_start *start, em_device **device,
                         em_error *err)
{
    em_device_desc device_desc = device_desc_of(r);
    return start ? em_device_finish(start, device, err)
                 : em_device_create(&device_desc, device, err);
}

/* Makes the renderer and batch on the device, runs the frames, and frees what it made. */
static int render_on_gpu(frame_loop *loop, em_device_start *start)
{
    const em_request *r = loop->request;
    em_error err = {0};
    em_device *device = NULL;
    em_renderer *renderer = NULL;
    int status = 0;
    if (finish_device(r, start, &device, &err) == 0) {
        em_frame_counts counts; /* -v says what this process renders, not the whole list */
        em_frame_count(r, loop->frames, &counts);
        print_settings(loop, device, counts.selected);
        /* from the logs' opening on, a stop keeps them: nothing is left half-written */
        em_signals_catch();
        if (em_renderer_create(device, loop->world, &loop->options->renderer, &renderer, &err) == 0 &&
            em_batch_create(renderer, loop->world, &r->batch, &loop->batch, &err) == 0)
            status = render_frames(loop);
        else
            status = -1;
    } else {
        status = -1;
    }
    if (status < 0) {
        em_error_print(&err);
        status = err.exit_code;
    }
    em_batch_destroy(loop->batch);
    em_renderer_destroy(renderer);
    em_device_destroy(device);
    em_signals_release();
    return status;
}

/* A device started for a render that stops before it (a bad scene): made, then freed. */
static void abandon_device(em_device_start *start)
{
    em_device *device = NULL;
    em_error ignored = {0};
    if (start && em_device_finish(start, &device, &ignored) == 0)
        em_device_destroy(device);
}

int em_command_render(int argc, char **argv)
{
    em_request request;
    int status = em_request_parse("render", RENDER_HELP, RENDER_FOOTER, argc, argv, &request);
    if (status >= 0)
        return status;
    em_frame_spec frames;
    em_world *world;
    em_render_options options;
    /* the context is made beside the loading (emerald.h, em_device_start_create) */
    em_device_start *start = NULL;
    em_device_desc device_desc = device_desc_of(&request);
    em_device_start_create(&device_desc, &start);
    if ((status = em_request_load(&request, &frames, &world, &options))) {
        abandon_device(start);
        return status;
    }
    em_frame_warn_repeats(&request, &frames);
    if ((status = em_limits_check_memory(&options, &request.batch))) {
        abandon_device(start);
        em_world_destroy(world);
        em_frame_spec_free(&frames);
        return status;
    }
    frame_loop loop = {&request, &frames, &options, world, NULL};
    status = render_on_gpu(&loop, start);
    em_world_destroy(world);
    em_frame_spec_free(&frames);
    return status;
}
