/* render: `emerald render SCENE`: option parsing, the frame loop, progress and exit codes.
 * Everything up to the GL context (scene, models, textures, options) is checked first,
 * so bad input never costs GPU work. */
#include "commands.h"

#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "args.h"
#include "context.h"
#include "frame.h"
#include "framespec.h"
#include "load.h"
#include "options.h"
#include "output.h"
#include "pipeline.h"
#include "progress.h"

static const char RENDER_HELP[] =
    "Usage: emerald render SCENE [options]\n"
    "\n"
    "Renders frames of an Emerald scene file through the deferred + SSAO pipeline.\n"
    "\n"
    "Output:\n"
    "  -o, --output PATTERN    frame files; each run of '#' becomes the zero-padded frame\n"
    "                          number (default frame_####.png); folders are created\n"
    "  -f, --frames SPEC       frames to render: 7, 0-99, 0-99:2, 1,5,9-12 (default 0)\n"
    "  -s, --size WxH          image size in pixels (default 1280x720)\n"
    "\n"
    "Shading (defaults are the original engine's, then the scene's [render] section):\n"
    "      --ssao on|off       screen-space ambient occlusion (default on)\n"
    "      --ssao-samples N    hemisphere samples, 1-256 (default 16)\n"
    "      --ssao-radius R     sample radius in world units (default 5)\n"
    "      --ssao-bias B       depth bias in world units (default 0.025)\n"
    "      --ssao-blur on|off  the 4x4 blur of the SSAO term (default on)\n"
    "      --ambient K         ambient factor (default 0.05)\n"
    "      --background R,G,B  linear background colour (default 0,0,0)\n"
    "\n"
    "Camera and time:\n"
    "      --camera-path FILE  take the camera from FILE's [animations] and\n"
    "                          [camera_animation] (or [camera]) sections\n"
    "      --fov DEGREES       vertical field of view (default 58.31)\n"
    "      --time-step T       path time per frame (default 0.1)\n"
    "      --no-cull           draw every mesh, skipping frustum culling\n"
    "\n"
    "Input and device:\n"
    "      --asset-root DIR    another folder to look for model files in (repeatable)\n"
    "      --gpu N             use EGL device N (EGL_EXT_platform_device); also EMERALD_GPU\n"
    "\n"
    "  -q, --quiet             no progress bar and no warnings\n"
    "  -v, --verbose           print the GL renderer, the settings and timings\n"
    "  -h, --help              show this help\n"
    "\n"
    "Exit status: 0 done, 2 usage error, 3 bad scene/model, 4 cannot write output,\n"
    "5 no usable OpenGL context. See emerald(1) and emerald-scene(5).\n";

enum {
    OPT_SSAO = 256, OPT_SSAO_SAMPLES, OPT_SSAO_RADIUS, OPT_SSAO_BIAS, OPT_SSAO_BLUR,
    OPT_AMBIENT, OPT_BACKGROUND, OPT_CAMERA_PATH, OPT_FOV, OPT_TIME_STEP, OPT_NO_CULL,
    OPT_ASSET_ROOT, OPT_GPU,
};

static const struct option RENDER_OPTIONS[] = {
    {"output", required_argument, 0, 'o'},
    {"frames", required_argument, 0, 'f'},
    {"size", required_argument, 0, 's'},
    {"ssao", required_argument, 0, OPT_SSAO},
    {"ssao-samples", required_argument, 0, OPT_SSAO_SAMPLES},
    {"ssao-radius", required_argument, 0, OPT_SSAO_RADIUS},
    {"ssao-bias", required_argument, 0, OPT_SSAO_BIAS},
    {"ssao-blur", required_argument, 0, OPT_SSAO_BLUR},
    {"ambient", required_argument, 0, OPT_AMBIENT},
    {"background", required_argument, 0, OPT_BACKGROUND},
    {"camera-path", required_argument, 0, OPT_CAMERA_PATH},
    {"fov", required_argument, 0, OPT_FOV},
    {"time-step", required_argument, 0, OPT_TIME_STEP},
    {"no-cull", no_argument, 0, OPT_NO_CULL},
    {"asset-root", required_argument, 0, OPT_ASSET_ROOT},
    {"gpu", required_argument, 0, OPT_GPU},
    {"quiet", no_argument, 0, 'q'},
    {"verbose", no_argument, 0, 'v'},
    {"help", no_argument, 0, 'h'},
    {0, 0, 0, 0},
};

/* Command-line settings; has_ flags mark the ones that override the scene. */
typedef struct {
    const char *scene_path;
    const char *output_pattern;
    const char *frames;
    const char *camera_path;
    em_load_options load;
    int gpu_index;
    bool quiet, verbose;
    em_render_options overrides;
    bool has_size, has_ssao, has_ssao_samples, has_ssao_radius, has_ssao_bias, has_ssao_blur,
        has_ambient, has_background, has_fov, has_time_step, has_no_cull;
} render_request;

/* ---------------------------------------------------------------- arguments */

static int parse_gpu_environment(render_request *request)
{
    const char *value = getenv("EMERALD_GPU");
    if (!value || !*value)
        return 0;
    return em_arg_int("EMERALD_GPU", value, 0, 15, &request->gpu_index);
}

static int parse_value_option(int code, const char *value, render_request *r)
{
    em_render_options *o = &r->overrides;
    switch (code) {
    case 'o': r->output_pattern = value; return 0;
    case 'f': r->frames = value; return 0;
    case 's': r->has_size = true; return em_arg_size("--size", value, &o->width, &o->height);
    case OPT_SSAO: r->has_ssao = true; return em_arg_on_off("--ssao", value, &o->ssao);
    case OPT_SSAO_SAMPLES:
        r->has_ssao_samples = true;
        return em_arg_int("--ssao-samples", value, 1, EM_MAX_SSAO_SAMPLES, &o->ssao_samples);
    case OPT_SSAO_RADIUS:
        r->has_ssao_radius = true;
        return em_arg_float("--ssao-radius", value, 1e-6, 1e6, &o->ssao_radius);
    case OPT_SSAO_BIAS:
        r->has_ssao_bias = true;
        return em_arg_float("--ssao-bias", value, 0, 1e6, &o->ssao_bias);
    case OPT_SSAO_BLUR: r->has_ssao_blur = true; return em_arg_on_off("--ssao-blur", value, &o->ssao_blur);
    case OPT_AMBIENT: r->has_ambient = true; return em_arg_float("--ambient", value, 0, 1e6, &o->ambient);
    case OPT_BACKGROUND: r->has_background = true; return em_arg_color("--background", value, o->background);
    case OPT_CAMERA_PATH: r->camera_path = value; return 0;
    case OPT_FOV: r->has_fov = true; return em_arg_float("--fov", value, 1, 179, &o->fov_degrees);
    case OPT_TIME_STEP:
        r->has_time_step = true;
        return em_arg_float("--time-step", value, 1e-9, 1e9, &o->time_step);
    case OPT_ASSET_ROOT:
        if (r->load.asset_root_count == (int)(sizeof r->load.asset_roots / sizeof r->load.asset_roots[0])) {
            fprintf(stderr, "emerald: error: --asset-root: at most 64 folders\n");
            return -1;
        }
        r->load.asset_roots[r->load.asset_root_count++] = value;
        return 0;
    case OPT_GPU: return em_arg_int("--gpu", value, 0, 15, &r->gpu_index);
    default: return -1;
    }
}

/* Returns -1 to continue, or an exit status (0 after --help). */
static int parse_render_arguments(int argc, char **argv, render_request *r)
{
    memset(r, 0, sizeof *r);
    r->output_pattern = "frame_####.png";
    r->frames = "0";
    r->gpu_index = -1;
    em_render_options_defaults(&r->overrides);
    optind = 1;
    opterr = 0;
    int code;
    while ((code = getopt_long(argc, argv, ":o:f:s:qvh", RENDER_OPTIONS, NULL)) != -1) {
        if (code == 'h') {
            fputs(RENDER_HELP, stdout);
            return 0;
        }
        if (code == 'q' || code == 'v' || code == OPT_NO_CULL) {
            r->quiet |= code == 'q';
            r->verbose |= code == 'v';
            r->has_no_cull |= code == OPT_NO_CULL;
            continue;
        }
        if (code == '?')
            return em_usage_error("render", "unknown option %s", argv[optind - 1]);
        if (code == ':')
            return em_usage_error("render", "option %s needs a value", argv[optind - 1]);
        if (parse_value_option(code, optarg, r))
            return EM_EXIT_USAGE;
    }
    if (r->gpu_index < 0 && parse_gpu_environment(r))
        return EM_EXIT_USAGE;
    if (optind >= argc)
        return em_usage_error("render", "no scene file given");
    if (optind + 1 < argc)
        return em_usage_error("render", "unexpected argument \"%s\"", argv[optind + 1]);
    r->scene_path = argv[optind];
    return -1;
}

static int check_output_pattern(const render_request *r, long frame_count)
{
    const char *dot = strrchr(r->output_pattern, '.');
    if (!dot || strcmp(dot, ".png") != 0)
        return em_usage_error("render", "--output %s: the name must end in .png",
                              r->output_pattern);
    if (frame_count > 1 && !em_output_pattern_has_number(r->output_pattern))
        return em_usage_error("render",
                              "--output %s has no '#' for the frame number, but %ld frames "
                              "are asked for",
                              r->output_pattern, frame_count);
    return 0;
}

/* ---------------------------------------------------------------- settings */

static void apply_overrides(const render_request *r, em_render_options *o)
{
    const em_render_options *c = &r->overrides;
    if (r->has_size) {
        o->width = c->width;
        o->height = c->height;
    }
    if (r->has_ssao) o->ssao = c->ssao;
    if (r->has_ssao_samples) o->ssao_samples = c->ssao_samples;
    if (r->has_ssao_radius) o->ssao_radius = c->ssao_radius;
    if (r->has_ssao_bias) o->ssao_bias = c->ssao_bias;
    if (r->has_ssao_blur) o->ssao_blur = c->ssao_blur;
    if (r->has_ambient) o->ambient = c->ambient;
    if (r->has_background) memcpy(o->background, c->background, sizeof o->background);
    if (r->has_fov) o->fov_degrees = c->fov_degrees;
    if (r->has_time_step) o->time_step = c->time_step;
    if (r->has_no_cull) o->cull = false;
}

/* --camera-path FILE: a file in the scene grammar whose camera replaces the scene's. */
static int load_camera_path(const render_request *r, em_scene *camera_scene,
                            em_camera_source *source)
{
    em_error err = {0};
    if (em_scene_load(r->camera_path, camera_scene, &err)) {
        em_error_print(&err);
        em_scene_free(camera_scene);
        return err.exit_code;
    }
    if (!camera_scene->camera_anim.present && !camera_scene->camera.has_position) {
        fprintf(stderr, "emerald: error: %s: no [camera_animation] line and no [camera] "
                        "position: nothing to take the camera from\n", r->camera_path);
        em_scene_free(camera_scene);
        return EM_EXIT_INPUT;
    }
    em_camera_source_from_scene(camera_scene, source);
    return 0;
}

static void print_settings(const render_request *r, const em_context *context,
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
}

/* ---------------------------------------------------------------- frame loop */

typedef struct {
    const render_request *request;
    const em_scene *scene;
    const em_assets *assets;
    const em_camera_source *camera;
    const em_render_options *options;
    const em_frame_spec *frames;
    em_frame_state *state;
    em_pipeline *pipeline;
    unsigned char *pixels;
} frame_loop;

static int render_frames(frame_loop *loop)
{
    em_progress progress;
    em_progress_start(&progress, loop->frames->frame_count, loop->request->quiet);
    double start = em_now_seconds();
    long culled = 0;
    for (long i = 0; i < loop->frames->frame_count; i++) {
        long frame = em_frame_spec_at(loop->frames, i);
        em_frame_evaluate(loop->state, loop->scene, loop->assets, loop->camera, loop->options,
                          frame);
        culled += loop->state->culled_count;
        em_pipeline_render(loop->pipeline, loop->scene, loop->assets, loop->state, loop->options);
        em_pipeline_read_rgba8(loop->pipeline, loop->pixels);
        char path[4096];
        em_error err = {0};
        if (em_output_path(loop->request->output_pattern, frame, path, sizeof path)) {
            em_progress_finish(&progress);
            fprintf(stderr, "emerald: error: --output: the file name is too long\n");
            return EM_EXIT_USAGE;
        }
        em_png_text text = {"emerald " EM_VERSION, loop->scene->file_path, frame, loop->state->time};
        if (em_output_make_parent_folders(path, &err) ||
            em_output_write_png_rgb8(path, loop->pixels, loop->options->width,
                                     loop->options->height, &text, &err)) {
            em_progress_finish(&progress);
            em_error_print(&err);
            return err.exit_code;
        }
        em_progress_update(&progress, i + 1);
    }
    em_progress_finish(&progress);
    double seconds = em_now_seconds() - start;
    if (loop->request->verbose)
        fprintf(stderr, "emerald: %ld frames in %.2f s (%.3f s per frame); %.1f meshes culled "
                        "per frame\n",
                loop->frames->frame_count, seconds, seconds / loop->frames->frame_count,
                (double)culled / loop->frames->frame_count);
    return 0;
}

/* Runs everything after the scene and assets are loaded; frees what it made. */
static int render_loaded(const render_request *r, const em_scene *scene,
                         const em_assets *assets, const em_camera_source *camera,
                         const em_render_options *options, const em_frame_spec *frames)
{
    em_error err = {0};
    em_frame_state state;
    if (em_frame_state_init(&state, scene, assets, &err)) {
        em_error_print(&err);
        return err.exit_code;
    }
    unsigned char *pixels = malloc((size_t)options->width * (size_t)options->height * 4);
    em_context context;
    em_context_options context_options = {r->gpu_index, 0};
    int status = 0;
    if (!pixels) {
        fprintf(stderr, "emerald: error: out of memory for a %dx%d frame\n", options->width,
                options->height);
        status = EM_EXIT_USAGE;
    } else if (em_context_create(&context_options, &context, &err)) {
        em_error_print(&err);
        status = err.exit_code;
    } else {
        print_settings(r, &context, options, scene, frames->frame_count);
        em_pipeline pipeline;
        if (em_pipeline_create(&pipeline, options, assets, em_scene_light_count(scene), &err)) {
            em_error_print(&err);
            status = err.exit_code;
        } else {
            frame_loop loop = {r, scene, assets, camera, options, frames, &state, &pipeline, pixels};
            status = render_frames(&loop);
        }
        em_pipeline_destroy(&pipeline);
        em_context_destroy(&context);
    }
    free(pixels);
    em_frame_state_free(&state);
    return status;
}

int em_command_render(int argc, char **argv)
{
    render_request request;
    int status = parse_render_arguments(argc, argv, &request);
    if (status >= 0)
        return status;
    em_frame_spec frames;
    char message[256];
    if (em_frame_spec_parse(request.frames, &frames, message, sizeof message))
        return em_usage_error("render", "--frames %s: %s", request.frames, message);
    if ((status = check_output_pattern(&request, frames.frame_count))) {
        em_frame_spec_free(&frames);
        return status;
    }
    em_warn_silence(request.quiet);

    em_scene scene, camera_scene;
    em_assets assets;
    memset(&camera_scene, 0, sizeof camera_scene);
    if ((status = em_load_scene_and_assets(request.scene_path, &request.load, &scene, &assets))) {
        em_frame_spec_free(&frames);
        return status;
    }
    em_camera_source camera;
    em_camera_source_from_scene(&scene, &camera);
    if (request.camera_path)
        status = load_camera_path(&request, &camera_scene, &camera);
    if (status == 0) {
        em_render_options options;
        em_render_options_defaults(&options);
        em_render_options_apply_scene(&options, &scene);
        apply_overrides(&request, &options);
        status = render_loaded(&request, &scene, &assets, &camera, &options, &frames);
    }
    em_scene_free(&camera_scene);
    em_assets_free(&assets);
    em_scene_free(&scene);
    em_frame_spec_free(&frames);
    return status;
}
