/* options: the option table of `emerald render`, `path` and `sweep` (and `info`'s one),
 * the code that applies a row, and the help printed from it. */
#include "option_table.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "args.h"
#include "request.h"

#define RENDER EM_CMD_RENDER
#define PATH EM_CMD_PATH
#define SWEEP EM_CMD_SWEEP
#define INFO EM_CMD_INFO
#define RENDERS (RENDER | SWEEP)          /* render, and sweep passes it on */
#define CAMERA (RENDER | PATH | SWEEP)    /* what placing the camera needs */
#define R(field) EM_IN_REQUEST, offsetof(em_request, field)
#define O(field) EM_IN_OPTIONS, offsetof(em_render_options, field)

static const char OUTPUT[] = "Output";
static const char SHADING[] =
    "Shading (defaults are the original engine's, then the scene's [render] section)";
static const char CAMERA_SECTION[] = "Camera, lights and time";
static const char INPUT[] = "Input and device";
static const char TIMINGS[] = "Timings";
static const char SWEEPING[] = "Sweep";
static const char GENERAL[] = "";

static const char *const MODES[] = {"deferred", "forward", "position", "normal", "albedo",
                                    "specular", "ssao", "floor", NULL};
static const char *const BIT_DEPTHS[] = {"8", "16", NULL};
static const int BIT_DEPTH_VALUES[] = {8, 16};
static const char *const TRANSFERS[] = {"srgb", "linear", NULL};
static const int TRANSFER_IS_SRGB[] = {1, 0};
static const char *const TONEMAPS[] = {"none", "reinhard", "aces", NULL}; /* EM_TONEMAP_* */
static const char *const COMPRESSIONS[] = {"zip", "piz", "none", "dwaa", "dwab", NULL}; /* em_exr_compression */
static const char *const UP_AXES[] = {"y", "z", NULL};
static const int UP_IS_Z[] = {0, 1};
/* em_png_filter */
static const char *const PNG_FILTERS[] = {"sub", "none", "up", "average", "paeth", "adaptive", NULL};
static const char *const PATH_PARAMS[] = {"uniform", "centripetal", "chordal", NULL};
static const char *const LIGHTING_PATHS[] = {"auto", "fragment", "tiled", NULL}; /* em_lighting */
static const char *const AO_METHODS[] = {"hemisphere", "gtao", "off", NULL}; /* em_ao_method, off */
static const char *const AO_RESOLUTIONS[] = {"full", "half", NULL}; /* em_ao_resolution */
_Static_assert(sizeof(em_ao_resolution) == sizeof(int), "a CHOICE row stores an int");

static int choice_count(const char *const *choices)
{
    int count = 0;
    while (choices[count])
        count++;
    return count;
}

/* ---------------------------------------------------------------- custom rows */

static int parse_mode(const em_option *o, const char *name, const char *value, void *field,
                      em_request *r, em_error *err)
{
    (void)r;
    em_frame_params *params = field;
    int choice;
    if (em_arg_choice(name, value, o->choices, choice_count(o->choices), &choice, err))
        return -1;
    params->mode = choice == 0   ? EM_MODE_DEFERRED
                   : choice == 1 ? EM_MODE_FORWARD
                   : choice == 7 ? EM_MODE_FLOOR
                                 : EM_MODE_VIEW;
    if (params->mode == EM_MODE_VIEW)
        params->view_aov = em_aov_for_mode_name(value);
    return 0;
}

static int parse_depth_range(const em_option *o, const char *name, const char *value,
                             void *field, em_request *r, em_error *err)
{
    (void)o, (void)r;
    em_frame_params *params = field;
    char *comma, *end = NULL;
    double low = strtod(value, &comma), high = *comma == ',' ? strtod(comma + 1, &end) : 0;
    if (comma == value || *comma != ',' || end == comma + 1 || *end || !(low >= 0) ||
        !(high > low) || !isfinite(high))
        return em_error_set(err, EM_EXIT_USAGE, NULL, 0, 0,
                            "%s: expected NEAR,FAR with 0 <= NEAR < FAR, found \"%s\"", name,
                            value);
    params->has_depth_range = true;
    params->depth_range[0] = (float)low;
    params->depth_range[1] = (float)high;
    return 0;
}

/* --ao off is --ssao off; a method turns it on. */
static int parse_ao(const em_option *o, const char *name, const char *value, void *field,
                    em_request *r, em_error *err)
{
    (void)r;
    em_frame_params *params = field;
    int choice;
    if (em_arg_choice(name, value, o->choices, choice_count(o->choices), &choice, err))
        return -1;
    params->ssao = choice != 2;
    if (params->ssao)
        params->ao_method = choice == 1 ? EM_AO_GTAO : EM_AO_HEMISPHERE;
    return 0;
}

static int parse_attenuation(const em_option *o, const char *name, const char *value,
                             void *field, em_request *r, em_error *err)
{
    (void)o, (void)r;
    float *terms = field, parsed[3];
    if (em_arg_numbers(name, value, 3, parsed, "C,L,Q: three numbers >= 0, not all 0", err))
        return -1;
    /* all zero would divide by zero in 1 / (c + l d + q d^2) */
    if (parsed[0] < 0 || parsed[1] < 0 || parsed[2] < 0 ||
        (parsed[0] == 0 && parsed[1] == 0 && parsed[2] == 0))
        return em_error_set(err, EM_EXIT_USAGE, NULL, 0, 0,
                            "%s: expected C,L,Q: three numbers >= 0, not all 0, found \"%s\"",
                            name, value);
    memcpy(terms, parsed, sizeof parsed);
    return 0;
}

static int parse_aov(const em_option *o, const char *name, const char *value, void *field,
                     em_request *r, em_error *err)
{
    (void)o, (void)r;
    char message[256];
    if (em_aov_parse_list(value, field, message, sizeof message))
        return em_error_set(err, EM_EXIT_USAGE, NULL, 0, 0, "%s: %s", name, message);
    return 0;
}

static int parse_shard(const em_option *o, const char *name, const char *value, void *field,
                       em_request *r, em_error *err)
{
    (void)o, (void)field;
    char *slash, *end = NULL;
    long k = strtol(value, &slash, 10), n = *slash == '/' ? strtol(slash + 1, &end, 10) : 0;
    if (slash == value || *slash != '/' || end == slash + 1 || *end || n < 1 || n > 100000 ||
        k < 1 || k > n)
        return em_error_set(err, EM_EXIT_USAGE, NULL, 0, 0,
                            "%s: expected K/N with 1 <= K <= N <= 100000, found \"%s\"", name,
                            value);
    r->shard_index = (int)k;
    r->shard_count = (int)n;
    return 0;
}

static int parse_timings(const em_option *o, const char *name, const char *value, void *field,
                         em_request *r, em_error *err)
{
    (void)o, (void)r;
    const char *dot = strrchr(value, '.');
    if (!dot || (strcmp(dot, ".csv") != 0 && strcmp(dot, ".jsonl") != 0))
        return em_error_set(err, EM_EXIT_USAGE, NULL, 0, 0,
                            "%s: the name must end in .csv or .jsonl, found \"%s\"", name, value);
    *(const char **)field = value;
    return 0;
}

static int parse_camera_position(const em_option *o, const char *name, const char *value,
                                 void *field, em_request *r, em_error *err)
{
    (void)o, (void)field;
    r->world.has_camera_position = true;
    return em_arg_numbers(name, value, 3, r->world.camera_position, "X,Y,Z", err);
}

static int parse_look_at(const em_option *o, const char *name, const char *value, void *field,
                         em_request *r, em_error *err)
{
    (void)o, (void)field;
    r->world.has_look_at = true;
    return em_arg_numbers(name, value, 3, r->world.look_at, "X,Y,Z", err);
}

static int parse_light(const em_option *o, const char *name, const char *value, void *field,
                       em_request *r, em_error *err)
{
    (void)o, (void)field;
    float numbers[6];
    if (em_arg_numbers(name, value, 6, numbers, "X,Y,Z,R,G,B (a position and a linear colour)",
                       err))
        return -1;
    if (numbers[3] < 0 || numbers[4] < 0 || numbers[5] < 0)
        return em_error_set(err, EM_EXIT_USAGE, NULL, 0, 0,
                            "%s: colours must be >= 0, found \"%s\"", name, value);
    if (r->world.light_count == EM_MAX_COMMAND_LIGHTS)
        return em_error_set(err, EM_EXIT_USAGE, NULL, 0, 0, "%s: at most %d lights", name,
                            EM_MAX_COMMAND_LIGHTS);
    em_light_def *light = &r->world.lights[r->world.light_count++];
    memcpy(light->position, numbers, sizeof light->position);
    memcpy(light->color, numbers + 3, sizeof light->color);
    light->line = 0;
    return 0;
}

static int parse_asset_root(const em_option *o, const char *name, const char *value,
                            void *field, em_request *r, em_error *err)
{
    (void)o, (void)field;
    if (r->world.asset_root_count == EM_MAX_ASSET_ROOTS)
        return em_error_set(err, EM_EXIT_USAGE, NULL, 0, 0, "%s: at most %d folders", name,
                            EM_MAX_ASSET_ROOTS);
    r->world.asset_roots[r->world.asset_root_count++] = value;
    return 0;
}

static int parse_gpu(const em_option *o, const char *name, const char *value, void *field,
                     em_request *r, em_error *err)
{
    (void)o, (void)field;
    r->choose_gpu = true;
    return em_arg_int(name, value, 0, 15, &r->gpu_index, err);
}

/* --set NAME=V1,V2,...: NAME an option of render that takes a value; each value is
 * checked as that option would check it. */
static int parse_set(const em_option *o, const char *name, const char *text, void *field,
                     em_request *r, em_error *err)
{
    (void)o, (void)field;
    const char *equals = strchr(text, '=');
    if (!equals || equals == text || !equals[1] || equals - text >= 60)
        return em_error_set(err, EM_EXIT_USAGE, NULL, 0, 0, "%s %s: expected NAME=V1,V2,...",
                            name, text);
    if (r->set_count == EM_SWEEP_MAX_SETS)
        return em_error_set(err, EM_EXIT_USAGE, NULL, 0, 0, "at most %d %s options",
                            EM_SWEEP_MAX_SETS, name);
    em_sweep_set *set = &r->sets[r->set_count++];
    snprintf(set->name, sizeof set->name, "%.*s", (int)(equals - text), text);
    set->option = em_option_find(set->name);
    if (!set->option || !(set->option->commands & EM_CMD_RENDER) ||
        !em_option_takes_value(set->option))
        return em_error_set(err, EM_EXIT_USAGE, NULL, 0, 0,
                            "%s %s: \"%s\" is not an option of 'emerald render' that takes a "
                            "value", name, text, set->name);
    if (!(set->storage = strdup(equals + 1)))
        return em_error_set(err, EM_EXIT_USAGE, NULL, 0, 0, "out of memory");
    /* values that hold commas themselves (background=0,0,0;1,1,1) are split at ';' */
    const char *separator = strchr(set->storage, ';') ? ";" : ",";
    for (char *value = strtok(set->storage, separator); value; value = strtok(NULL, separator)) {
        if (set->value_count == EM_SWEEP_MAX_VALUES)
            return em_error_set(err, EM_EXIT_USAGE, NULL, 0, 0, "%s %s: at most %d values",
                                name, set->name, EM_SWEEP_MAX_VALUES);
        set->values[set->value_count++] = value;
    }
    if (set->value_count == 0)
        return em_error_set(err, EM_EXIT_USAGE, NULL, 0, 0, "%s %s: no values", name, text);
    return 0;
}

/* A CHOICE or SWITCH row's word: values[i] (or i) as an int, or values[i] != 0 as a bool. */
static int set_choice(const em_option *o, const char *name, const char *value, void *field,
                      bool as_bool, em_error *err)
{
    int choice;
    if (em_arg_choice(name, value, o->choices, choice_count(o->choices), &choice, err))
        return -1;
    int stored = o->values ? o->values[choice] : choice;
    if (as_bool)
        *(bool *)field = stored != 0;
    else
        *(int *)field = stored;
    return 0;
}

static int parse_up(const em_option *o, const char *name, const char *value, void *field,
                    em_request *r, em_error *err)
{
    r->up_given = true; /* only for a model file: checked once the input is known */
    return set_choice(o, name, value, field, true, err);
}

/* ---------------------------------------------------------------- the table */

const em_option em_options[] = {
    /* Output */
    {"output", 'o', EM_OPT_STRING, RENDER, R(batch.pattern), .value_name = "PATTERN",
     .section = OUTPUT, .show_default = true,
     .help = "frame files, .png or .exr; each run of '#' becomes the\n"
             "zero-padded frame number; folders are created"},
    {"dump", 0, EM_OPT_STRING, PATH, R(dump_path), .value_name = "FILE", .section = OUTPUT,
     .help = "the CSV file to write ('-' is standard output)"},
    {"frames", 'f', EM_OPT_STRING, CAMERA, R(frames), .value_name = "SPEC", .section = OUTPUT,
     .help = "frames to render: 7, 0-99, 0-99:2, 1,5,9-12 (default 0,\n"
             "or every frame of an --orbit); a frame listed twice is\n"
             "rendered once"},
    {"size", 's', EM_OPT_SIZE, CAMERA, O(renderer.width), .value_name = "WxH",
     .section = OUTPUT, .show_default = true,
     .help = "image size in pixels, refused (exit 2) over the GL limits\n"
             "or the memory available"},
    {"mode", 0, EM_OPT_CUSTOM, RENDERS, O(frame), .choices = MODES, .value_name = "MODE",
     .section = OUTPUT, .parse = parse_mode,
     .help = "deferred (default), forward (no G-buffer, no SSAO), or one\n"
             "buffer as the frame: position, normal, albedo, specular, ssao;\n"
             "or floor: one trivial full-screen pass (benchmark reference)"},
    {"aov", 0, EM_OPT_CUSTOM, RENDERS, R(batch.aovs), .value_name = "LIST", .section = OUTPUT,
     .parse = parse_aov,
     .help = "also write G-buffer AOVs: position, normal, albedo, specular,\n"
             "shininess, depth, ssao, ssao-raw, instance, mesh, material\n"
             "(ids), motion (pixels to the next frame), cryptomatte (EXR\n"
             "only), or all (all but cryptomatte); PNG output writes\n"
             "frame_0007.normal.png beside the frame (and the id manifest\n"
             "frame_0007.ids.json), EXR output adds channels to the frame's\n"
             "file"},
    {"depth-range", 0, EM_OPT_CUSTOM, RENDERS, O(frame), .value_name = "N,F",
     .section = OUTPUT, .parse = parse_depth_range,
     .help = "depth AOV pictures show N..F as black..white (default the\n"
             "near and far planes)"},
    {"contact-sheet", 0, EM_OPT_STRING, RENDER, R(batch.contact_sheet), .value_name = "FILE",
     .section = OUTPUT,
     .help = "a PNG with the beauty image and every AOV of a frame,\n"
             "labelled; '#' in FILE makes one per frame, else the first"},
    {"bit-depth", 0, EM_OPT_CHOICE, RENDERS, O(renderer.bit_depth), .choices = BIT_DEPTHS,
     .values = BIT_DEPTH_VALUES, .value_name = "8|16", .section = OUTPUT, .show_default = true,
     .help = "PNG samples"},
    {"transfer", 0, EM_OPT_SWITCH, RENDERS, O(frame.srgb), .choices = TRANSFERS,
     .values = TRANSFER_IS_SRGB, .value_name = "srgb|linear", .section = OUTPUT,
     .show_default = true, .help = "PNG values sRGB-encoded or linear"},
    {"tonemap", 0, EM_OPT_CHOICE, RENDERS, O(frame.tonemap), .choices = TONEMAPS,
     .value_name = "none|reinhard|aces", .section = OUTPUT,
     .help = "HDR to the PNG range (default none: clamp; aces for a\n"
             "model file)"},
    {"exposure", 0, EM_OPT_FLOAT, RENDERS, O(frame.exposure), -64, 64, .value_name = "EV",
     .section = OUTPUT, .show_default = true,
     .help = "scale the HDR image by 2^EV before tone mapping"},
    {"transparent", 0, EM_OPT_FLAG, RENDERS, O(frame.transparent), .section = OUTPUT,
     .help = "no background: RGBA PNG files with alpha = coverage, EXR\n"
             "colour premultiplied (RGB 0 where A = 0); --background is\n"
             "then not drawn"},
    {"exr-float", 0, EM_OPT_FLAG, RENDER, R(batch.exr_float), .section = OUTPUT,
     .help = "every EXR channel 32-bit float (default: data channels P, Z\n"
             "and motion float, colour and the other channels 16-bit half)"},
    {"exr-half", 0, EM_OPT_FLAG, RENDER, R(batch.exr_half), .section = OUTPUT,
     .help = "every float EXR channel 16-bit half (id channels stay UINT)"},
    {"exr-compression", 0, EM_OPT_CHOICE, RENDER, R(batch.exr_compression),
     .choices = COMPRESSIONS, .value_name = "zip|piz|none|dwaa|dwab", .section = OUTPUT,
     .show_default = true, .help = ""},
    {"png-level", 0, EM_OPT_INT, RENDER, R(batch.png_level), 0, 9, .value_name = "N",
     .section = OUTPUT, .show_default = true,
     .help = "PNG zlib level 0-9 (frames are many: fast by default)"},
    {"png-filter", 0, EM_OPT_CHOICE, RENDER, R(batch.png_filter), .choices = PNG_FILTERS,
     .value_name = "FILTER", .section = OUTPUT, .show_default = true,
     .help = "PNG row filter: sub, none, up, average, paeth or adaptive\n"
             "(libpng's choice per row: smallest, slowest)"},
    {"no-write", 0, EM_OPT_FLAG, RENDER, R(batch.no_write), .section = OUTPUT,
     .help = "render and read back, write no file (for benchmarks)"},
    {"skip-existing", 0, EM_OPT_FLAG, RENDER, R(skip_existing), .section = OUTPUT,
     .help = "render only the frames whose file does not exist yet"},
    {"shard", 0, EM_OPT_CUSTOM, RENDER, R(shard_index), .value_name = "K/N", .section = OUTPUT,
     .parse = parse_shard,
     .help = "render only the K-th of N shares of the frame list: the\n"
             "frames at list positions K-1, K-1+N, K-1+2N, ..."},

    /* Shading: settings, most of them [render] keys too */
    {"ssao", 0, EM_OPT_ON_OFF, RENDERS, O(frame.ssao), .value_name = "on|off",
     .section = SHADING, .show_default = true, .help = "screen-space ambient occlusion"},
    {"ao", 0, EM_OPT_CUSTOM, RENDERS, O(frame), .choices = AO_METHODS,
     .value_name = "hemisphere|gtao|off", .section = SHADING, .scene_key = true,
     .parse = parse_ao,
     .help = "the AO method: the original hemisphere kernel (default\n"
             "for scenes) or horizon-based GTAO (default for models);\n"
             "off is --ssao off"},
    {"ssao-resolution", 0, EM_OPT_CHOICE, RENDERS, O(frame.ao_resolution),
     .choices = AO_RESOLUTIONS, .value_name = "full|half", .section = SHADING,
     .scene_key = true,
     .help = "AO at every pixel, or at half size\n"
             "per axis and brought back by a depth-aware upsample\n"
             "(default full for scenes, half for models)"},
    {"ssao-samples", 0, EM_OPT_INT, RENDERS, O(renderer.ssao_samples), 1, EM_MAX_SSAO_SAMPLES,
     .value_name = "N", .section = SHADING, .show_default = true, .scene_key = true,
     .help = "hemisphere samples, 1-256"},
    {"ssao-radius", 0, EM_OPT_FLOAT, RENDERS, O(frame.ssao_radius), 1e-6, 1e6,
     .value_name = "R", .section = SHADING, .show_default = true, .scene_key = true,
     .help = "sample radius in world units"},
    {"ssao-bias", 0, EM_OPT_FLOAT, RENDERS, O(frame.ssao_bias), 0, 1e6, .value_name = "B",
     .section = SHADING, .show_default = true, .scene_key = true,
     .help = "depth bias in world units"},
    {"ssao-blur", 0, EM_OPT_ON_OFF, RENDERS, O(frame.ssao_blur), .value_name = "on|off",
     .section = SHADING, .show_default = true, .help = "the 4x4 blur of the SSAO term"},
    {"ssaa", 0, EM_OPT_INT, RENDERS, O(renderer.ssaa), 1, EM_MAX_SSAA, .value_name = "N",
     .section = SHADING, .show_default = true, .scene_key = true,
     .help = "anti-aliasing: N x N samples per pixel (1-4), box-filtered\n"
             "in linear light"},
    {"ambient", 0, EM_OPT_FLOAT, RENDERS, O(frame.ambient), 0, 1e6, .value_name = "K",
     .section = SHADING, .show_default = true, .scene_key = true, .help = "ambient factor"},
    {"attenuation", 0, EM_OPT_CUSTOM, RENDERS, O(frame.attenuation), .value_name = "C,L,Q",
     .section = SHADING, .scene_key = true, .parse = parse_attenuation, .parts = 3,
     .help = "light falloff 1 / (C + L d + Q d^2) (default 1,0.001,0.0008)"},
    {"background", 0, EM_OPT_COLOR, RENDERS, O(frame.background), .value_name = "R,G,B",
     .section = SHADING, .scene_key = true, .help = "linear background colour (default 0,0,0)"},
    {"light-cutoff", 0, EM_OPT_FLOAT, RENDERS, O(frame.light_cutoff), 1e-9, 1,
     .value_name = "C", .section = SHADING,
     .help = "a light stops where it adds less than C (linear) to a pixel\n"
             "(default 7.6e-5, which changes no 8-bit pixel); larger is\n"
             "faster with many lights"},
    {"lighting", 0, EM_OPT_CHOICE, RENDERS, O(frame.lighting), .choices = LIGHTING_PATHS,
     .value_name = "auto|fragment|tiled", .section = SHADING, .show_default = true,
     .scene_key = true,
     .help = "the deferred lighting pass: fragment (full screen, every\n"
             "light at every pixel) while the lights in view are few, tiled\n"
             "(per-tile light lists) when many; the same image"},
    {"lights", 0, EM_OPT_INT, RENDERS, O(frame.light_limit), 0, 100000000, .value_name = "N",
     .section = SHADING,
     .help = "shade only the scene's first N lights (free lights first,\n"
             "then attached ones in file order), for benchmarks"},

    /* Camera, lights and time */
    {"camera-path", 0, EM_OPT_STRING, CAMERA, R(world.camera_path), .value_name = "FILE",
     .section = CAMERA_SECTION,
     .help = "take the camera from FILE's [animations] and\n"
             "[camera_animation] (or [camera]) sections"},
    {"orbit", 0, EM_OPT_INT, CAMERA, R(world.orbit_frames), 1, 1000000, .value_name = "N",
     .section = CAMERA_SECTION,
     .help = "N frames of a full orbit around the bounding sphere's\n"
             "centre (frames 0 to N-1 unless -f says otherwise)"},
    {"elevation", 0, EM_OPT_FLOAT, CAMERA, R(world.orbit_elevation_degrees), -89, 89,
     .value_name = "DEG", .section = CAMERA_SECTION, .show_default = true,
     .help = "orbit height above the centre, in degrees"},
    {"turns", 0, EM_OPT_FLOAT, CAMERA, R(world.orbit_turns), 1e-3, 1000, .value_name = "T",
     .section = CAMERA_SECTION, .show_default = true, .help = "orbits in the N frames"},
    {"camera-position", 0, EM_OPT_CUSTOM, CAMERA, R(world.camera_position),
     .value_name = "X,Y,Z", .section = CAMERA_SECTION, .parse = parse_camera_position,
     .help = "a fixed camera position"},
    {"look-at", 0, EM_OPT_CUSTOM, CAMERA, R(world.look_at), .value_name = "X,Y,Z",
     .section = CAMERA_SECTION, .parse = parse_look_at, .help = "a fixed point to look at"},
    {"fov", 0, EM_OPT_FLOAT, CAMERA, O(frame.fov_degrees), 1, 179, .value_name = "DEGREES",
     .section = CAMERA_SECTION, .show_default = true, .help = "vertical field of view"},
    {"up", 0, EM_OPT_CUSTOM, CAMERA, R(world.z_up), .choices = UP_AXES, .values = UP_IS_Z,
     .value_name = "y|z", .section = CAMERA_SECTION, .show_default = true, .parse = parse_up,
     .help = "a model file's up axis (z turns +Z to +Y);\n"
             "not for scene files, which place their models themselves"},
    {"light", 0, EM_OPT_CUSTOM, CAMERA, R(world.lights), .value_name = "X,Y,Z,R,G,B",
     .section = CAMERA_SECTION, .parse = parse_light,
     .help = "a point light (repeatable; for a model, instead of the rig)"},
    {"path-param", 0, EM_OPT_CHOICE, CAMERA, R(world.path_options.param),
     .choices = PATH_PARAMS, .value_name = "uniform|centripetal|chordal",
     .section = CAMERA_SECTION,
     .help = "Catmull-Rom knot spacing (default\n"
             "uniform, as the original scenes were made with)"},
    {"constant-speed", 0, EM_OPT_FLAG, CAMERA, R(world.path_options.constant_speed),
     .section = CAMERA_SECTION, .help = "time the paths by arc length, for an even speed"},
    {"time-step", 0, EM_OPT_FLOAT, CAMERA, O(frame.time_step), 1e-9, 1e9, .value_name = "T",
     .section = CAMERA_SECTION, .show_default = true, .scene_key = true,
     .help = "path time per frame"},
    {"no-cull", 0, EM_OPT_UNFLAG, RENDERS, O(frame.cull), .section = CAMERA_SECTION,
     .help = "draw every mesh, skipping frustum culling"},

    /* Input and device */
    {"asset-root", 0, EM_OPT_CUSTOM, CAMERA | INFO, R(world.asset_roots), .value_name = "DIR",
     .section = INPUT, .parse = parse_asset_root,
     .help = "another folder to look for model files in (repeatable)"},
    {"gpu", 0, EM_OPT_CUSTOM, RENDERS, R(gpu_index), .value_name = "N", .section = INPUT,
     .parse = parse_gpu, .help = "use EGL device N (EGL_EXT_platform_device); also EMERALD_GPU"},

    /* Timings */
    {"timings", 0, EM_OPT_CUSTOM, RENDER, R(batch.timings_path), .value_name = "FILE",
     .section = TIMINGS, .parse = parse_timings,
     .help = "one row per frame (.csv or .jsonl): ms per pass, total,\n"
             "meshes drawn and culled, triangles, lights"},
    {"timings-sync", 0, EM_OPT_FLAG, RENDER, R(batch.timings_sync), .section = TIMINGS,
     .help = "time GPU passes by the CPU clock with a finish between\n"
             "them (trust this on llvmpipe) instead of GPU timestamps"},
    {"trace", 0, EM_OPT_STRING, RENDER, R(batch.trace_path), .value_name = "FILE",
     .section = TIMINGS, .help = "Chrome trace-event JSON of the passes (opens in Perfetto)"},

    /* Sweep */
    {"set", 0, EM_OPT_CUSTOM, SWEEP, R(sets), .value_name = "NAME=V1,V2", .section = SWEEPING,
     .parse = parse_set,
     .help = "the values of one option (repeatable, up to 8); values\n"
             "that hold commas are split at ';' instead:\n"
             "--set 'background=0,0,0;1,1,1'"},
    {"repeat", 0, EM_OPT_INT, SWEEP, R(repeat), 1, 10000, .value_name = "N",
     .section = SWEEPING, .show_default = true,
     .help = "times each combination's frames are timed"},
    {"warmup", 0, EM_OPT_INT, SWEEP, R(warmup), 0, 10000, .value_name = "N",
     .section = SWEEPING, .show_default = true,
     .help = "untimed renders of its first frame before"},
    {"csv", 0, EM_OPT_STRING, SWEEP, R(csv_path), .value_name = "FILE", .section = SWEEPING,
     .help = "write the table to FILE instead of standard output\n"
             "(folders created; renamed into place when complete)"},

    {"quiet", 'q', EM_OPT_FLAG, CAMERA, R(quiet), .section = GENERAL,
     .help = "no progress bar and no warnings"},
    {"verbose", 'v', EM_OPT_FLAG, RENDER, R(verbose), .section = GENERAL,
     .help = "print the GL renderer, the settings and timings"},
    {"help", 'h', EM_OPT_FLAG, CAMERA | INFO, R(help), .section = GENERAL,
     .help = "show this help"},
    {NULL, 0, 0, 0, 0, 0, .section = NULL},
};

/* ---------------------------------------------------------------- lookup, applying */

const em_option *em_option_find(const char *long_name)
{
    for (const em_option *o = em_options; o->name; o++)
        if (strcmp(o->name, long_name) == 0)
            return o;
    return NULL;
}

int em_option_parts(const em_option *option)
{
    if (option->parts)
        return option->parts;
    return option->kind == EM_OPT_COLOR ? 3 : 1;
}

bool em_option_takes_value(const em_option *option)
{
    return option->kind != EM_OPT_FLAG && option->kind != EM_OPT_UNFLAG;
}

int em_option_apply(const em_option *o, const char *name, const char *value, em_request *r,
                    em_render_options *options, em_error *err)
{
    void *field = (char *)(o->target == EM_IN_OPTIONS ? (void *)options : (void *)r) + o->offset;
    switch (o->kind) {
    case EM_OPT_FLAG: *(bool *)field = true; return 0;
    case EM_OPT_UNFLAG: *(bool *)field = false; return 0;
    case EM_OPT_STRING: *(const char **)field = value; return 0;
    case EM_OPT_INT: return em_arg_int(name, value, (long)o->min, (long)o->max, field, err);
    case EM_OPT_FLOAT: return em_arg_float(name, value, o->min, o->max, field, err);
    case EM_OPT_ON_OFF: return em_arg_on_off(name, value, field, err);
    case EM_OPT_SIZE: return em_arg_size(name, value, (int *)field, (int *)field + 1, err);
    case EM_OPT_COLOR: return em_arg_color(name, value, field, err);
    case EM_OPT_CHOICE: return set_choice(o, name, value, field, false, err);
    case EM_OPT_SWITCH: return set_choice(o, name, value, field, true, err);
    case EM_OPT_CUSTOM: return o->parse(o, name, value, field, r, err);
    }
    return 0;
}

/* ---------------------------------------------------------------- help */

/* The word of a CHOICE or SWITCH row whose value the field holds. */
static int stored_choice(const em_option *o, const void *field)
{
    bool as_bool = o->kind != EM_OPT_CHOICE; /* a SWITCH, or a custom row over one */
    int stored = as_bool ? *(const bool *)field : *(const int *)field;
    for (int i = 0; o->values && o->choices[i]; i++)
        if ((as_bool ? o->values[i] != 0 : o->values[i]) == stored)
            return i;
    return o->values ? 0 : stored;
}

/* The value of a row's field in the default request, as the help shows it. */
static void default_text(const em_option *o, const em_request *defaults, char *out, size_t size)
{
    const void *field = (const char *)(o->target == EM_IN_OPTIONS ? (const void *)&defaults->shown_defaults
                                                                  : (const void *)defaults) +
                        o->offset;
    switch (o->kind) {
    case EM_OPT_STRING: snprintf(out, size, "%s", *(const char *const *)field); break;
    case EM_OPT_INT: snprintf(out, size, "%d", *(const int *)field); break;
    case EM_OPT_FLOAT: snprintf(out, size, "%g", *(const float *)field); break;
    case EM_OPT_ON_OFF: snprintf(out, size, "%s", *(const bool *)field ? "on" : "off"); break;
    case EM_OPT_CHOICE:
    case EM_OPT_SWITCH: snprintf(out, size, "%s", o->choices[stored_choice(o, field)]); break;
    case EM_OPT_SIZE:
        snprintf(out, size, "%dx%d", ((const int *)field)[0], ((const int *)field)[1]);
        break;
    default:
        snprintf(out, size, "%s", o->choices && o->values ? o->choices[stored_choice(o, field)] : "?");
        break;
    }
}

static void print_row(const em_option *o, const em_request *defaults)
{
    char left[96], help[512];
    if (o->short_name)
        snprintf(left, sizeof left, "  -%c, --%s%s%s", o->short_name, o->name,
                 o->value_name ? " " : "", o->value_name ? o->value_name : "");
    else
        snprintf(left, sizeof left, "      --%s%s%s", o->name, o->value_name ? " " : "",
                 o->value_name ? o->value_name : "");
    snprintf(help, sizeof help, "%s", o->help);
    if (o->show_default) {
        char value[64];
        default_text(o, defaults, value, sizeof value);
        const char *last = strrchr(help, '\n');
        size_t last_length = strlen(last ? last + 1 : help);
        /* past the width of the help column the default goes on a line of its own */
        const char *gap = !help[0] ? "" : last_length + strlen(value) + 11 > 56 ? "\n" : " ";
        snprintf(help + strlen(help), sizeof help - strlen(help), "%s(default %s)", gap, value);
    }
    const char *line = help;
    const char *newline = strchr(line, '\n');
    int first = newline ? (int)(newline - line) : (int)strlen(line);
    if (strlen(left) <= 24)
        printf("%-26s%.*s\n", left, first, line);
    else
        printf("%s  %.*s\n", left, first, line);
    while (newline) {
        line = newline + 1;
        newline = strchr(line, '\n');
        int length = newline ? (int)(newline - line) : (int)strlen(line);
        printf("%26s%.*s\n", "", length, line);
    }
}

void em_options_print_help(unsigned command, const em_request *defaults)
{
    const char *section = NULL;
    for (const em_option *o = em_options; o->name; o++) {
        if (!(o->commands & command))
            continue;
        if (!section || strcmp(section, o->section) != 0) {
            section = o->section;
            printf("\n%s%s", section, section[0] ? ":\n" : "");
        }
        print_row(o, defaults);
    }
}

void em_options_scene_keys(char *out, size_t size)
{
    out[0] = '\0';
    for (const em_option *o = em_options; o->name; o++) {
        if (!o->scene_key)
            continue;
        size_t used = strlen(out);
        snprintf(out + used, size - used, "%s", used ? ", " : "");
        for (const char *c = o->name; *c && strlen(out) + 1 < size; c++) {
            size_t at = strlen(out);
            out[at] = *c == '-' ? '_' : *c;
            out[at + 1] = '\0';
        }
    }
}
