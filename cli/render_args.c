/* render_args: option parsing of `emerald render`. */
#include "render_args.h"

#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "args.h"
#include "output.h"

#define CAMERA_HELP \
    "Camera, lights and time:\n" \
    "      --camera-path FILE  take the camera from FILE's [animations] and\n" \
    "                          [camera_animation] (or [camera]) sections\n" \
    "      --orbit N           N frames of a full orbit around the bounding sphere's\n" \
    "                          centre (frames 0 to N-1 unless -f says otherwise)\n" \
    "      --elevation DEG     orbit height above the centre, in degrees (default 20)\n" \
    "      --turns T           orbits in the N frames (default 1)\n" \
    "      --camera-position X,Y,Z  a fixed camera position\n" \
    "      --look-at X,Y,Z     a fixed point to look at\n" \
    "      --fov DEGREES       vertical field of view (default 58.31)\n" \
    "      --up y|z            the model's up axis (default y; z turns +Z to +Y)\n" \
    "      --light X,Y,Z,R,G,B  a point light (repeatable; for a model, instead of the rig)\n" \
    "      --path-param uniform|centripetal|chordal  Catmull-Rom knot spacing (default\n" \
    "                          uniform, as the original scenes were made with)\n" \
    "      --constant-speed    time the paths by arc length, for an even speed\n" \
    "      --time-step T       path time per frame (default 0.1)\n"

static const char PATH_HELP[] =
    "Usage: emerald path SCENE|MODEL --dump FILE.csv [options]\n"
    "\n"
    "Writes the camera position and target of every frame as CSV (frame, time, position\n"
    "x, y, z, target x, y, z), so a path can be plotted or checked before rendering.\n"
    "Takes the camera options of 'emerald render'. FILE '-' is standard output.\n"
    "\n"
    "      --dump FILE         the CSV file to write\n"
    "  -f, --frames SPEC       frames (default 0, or every frame of an --orbit)\n"
    "  -s, --size WxH          image size, for the aspect ratio (default 1280x720)\n"
    CAMERA_HELP
    "      --asset-root DIR    another folder to look for model files in (repeatable)\n"
    "  -q, --quiet             no warnings\n"
    "  -h, --help              show this help\n"
    "\n"
    "Exit status: 0 done, 2 usage error, 3 bad scene/model, 4 cannot write the file.\n";

static const char RENDER_HELP[] =
    "Usage: emerald render SCENE|MODEL [options]\n"
    "\n"
    "Renders frames of an Emerald scene file through the deferred + SSAO pipeline. A model\n"
    "file that Assimp imports (obj, gltf, glb, dae, fbx, ply, stl, 3ds, ...) is rendered on\n"
    "its own: centred at the origin, lit by a key, a fill and a rim light scaled to its\n"
    "size, framed by the camera, SSAO radius scaled to it.\n"
    "\n"
    "Output:\n"
    "  -o, --output PATTERN    frame files, .png or .exr; each run of '#' becomes the\n"
    "                          zero-padded frame number (default frame_####.png);\n"
    "                          folders are created\n"
    "  -f, --frames SPEC       frames to render: 7, 0-99, 0-99:2, 1,5,9-12 (default 0)\n"
    "  -s, --size WxH          image size in pixels (default 1280x720)\n"
    "      --mode MODE         deferred (default), forward (no G-buffer, no SSAO), or one\n"
    "                          buffer as the frame: position, normal, albedo, specular, ssao;\n"
    "                          or floor: one trivial full-screen pass (benchmark reference)\n"
    "      --aov LIST          also write G-buffer AOVs: position, normal, albedo, specular,\n"
    "                          shininess, depth, ssao, ssao-raw, or all; PNG output writes\n"
    "                          frame_0007.normal.png beside the frame, EXR output adds\n"
    "                          channels to the frame's file\n"
    "      --depth-range N,F   depth AOV pictures show N..F as black..white (default the\n"
    "                          near and far planes)\n"
    "      --contact-sheet FILE  a PNG with the beauty image and every AOV of a frame,\n"
    "                          labelled; '#' in FILE makes one per frame, else the first\n"
    "      --bit-depth 8|16    PNG samples (default 8)\n"
    "      --transfer srgb|linear  PNG values sRGB-encoded (default) or linear\n"
    "      --tonemap none|reinhard|aces  HDR to the PNG range (default none: clamp)\n"
    "      --exposure EV       scale the HDR image by 2^EV before tone mapping (default 0)\n"
    "      --exr-float         32-bit float EXR channels (default 16-bit half)\n"
    "      --exr-compression zip|piz|none  (default zip)\n"
    "      --png-level N       PNG zlib level 0-9 (default 1: fast, frames are many)\n"
    "      --no-write          render and read back, write no file (for benchmarks)\n"
    "      --skip-existing     render only the frames whose file does not exist yet\n"
    "      --shard K/N         render only the K-th of N shares of the frame list: the\n"
    "                          frames at list positions K-1, K-1+N, K-1+2N, ...\n"
    "\n"
    "Shading (defaults are the original engine's, then the scene's [render] section):\n"
    "      --ssao on|off       screen-space ambient occlusion (default on)\n"
    "      --ao hemisphere|gtao|off  the AO method: the original hemisphere kernel\n"
    "                          (default for scenes) or horizon-based GTAO (default for\n"
    "                          models); off is --ssao off\n"
    "      --ssao-samples N    hemisphere samples, 1-256 (default 16)\n"
    "      --ssao-radius R     sample radius in world units (default 5)\n"
    "      --ssao-bias B       depth bias in world units (default 0.025)\n"
    "      --ssao-blur on|off  the 4x4 blur of the SSAO term (default on)\n"
    "      --ambient K         ambient factor (default 0.05)\n"
    "      --background R,G,B  linear background colour (default 0,0,0)\n"
    "      --light-cutoff C    a light stops where it adds less than C (linear) to a pixel\n"
    "                          (default 7.6e-5, which changes no 8-bit pixel); larger is\n"
    "                          faster with many lights\n"
    "      --lights N          shade only the scene's first N lights (free lights first,\n"
    "                          then attached ones in file order), for benchmarks\n"
    "\n"
    CAMERA_HELP
    "      --no-cull           draw every mesh, skipping frustum culling\n"
    "\n"
    "Input and device:\n"
    "      --asset-root DIR    another folder to look for model files in (repeatable)\n"
    "      --gpu N             use EGL device N (EGL_EXT_platform_device); also EMERALD_GPU\n"
    "\n"
    "Timings:\n"
    "      --timings FILE      one row per frame (.csv or .jsonl): ms per pass, total,\n"
    "                          meshes drawn and culled, triangles, lights\n"
    "      --timings-sync      time GPU passes by the CPU clock with a finish between\n"
    "                          them (trust this on llvmpipe) instead of GPU timestamps\n"
    "      --trace FILE        Chrome trace-event JSON of the passes (opens in Perfetto)\n"
    "\n"
    "  -q, --quiet             no progress bar and no warnings\n"
    "  -v, --verbose           print the GL renderer, the settings and timings\n"
    "  -h, --help              show this help\n"
    "\n"
    "Exit status: 0 done, 2 usage error, 3 bad scene/model, 4 cannot write output,\n"
    "5 no usable OpenGL context. See emerald(1) and emerald-scene(5).\n";

enum {
    OPT_SSAO = 256, OPT_AO, OPT_SSAO_SAMPLES, OPT_SSAO_RADIUS, OPT_SSAO_BIAS, OPT_SSAO_BLUR,
    OPT_AMBIENT, OPT_BACKGROUND, OPT_CAMERA_PATH, OPT_FOV, OPT_TIME_STEP, OPT_NO_CULL,
    OPT_ASSET_ROOT, OPT_GPU, OPT_MODE, OPT_AOV, OPT_DEPTH_RANGE, OPT_CONTACT_SHEET,
    OPT_BIT_DEPTH, OPT_TRANSFER, OPT_TONEMAP, OPT_EXPOSURE, OPT_EXR_FLOAT,
    OPT_EXR_COMPRESSION, OPT_ORBIT, OPT_ELEVATION, OPT_TURNS, OPT_CAMERA_POSITION,
    OPT_LOOK_AT, OPT_UP, OPT_LIGHT, OPT_PATH_PARAM, OPT_CONSTANT_SPEED, OPT_DUMP,
    OPT_SHARD, OPT_SKIP_EXISTING, OPT_TIMINGS, OPT_TIMINGS_SYNC, OPT_TRACE, OPT_PNG_LEVEL,
    OPT_NO_WRITE, OPT_LIGHT_CUTOFF, OPT_LIGHTS,
};

static const struct option RENDER_OPTIONS[] = {
    {"output", required_argument, 0, 'o'},
    {"frames", required_argument, 0, 'f'},
    {"size", required_argument, 0, 's'},
    {"mode", required_argument, 0, OPT_MODE},
    {"aov", required_argument, 0, OPT_AOV},
    {"depth-range", required_argument, 0, OPT_DEPTH_RANGE},
    {"contact-sheet", required_argument, 0, OPT_CONTACT_SHEET},
    {"bit-depth", required_argument, 0, OPT_BIT_DEPTH},
    {"transfer", required_argument, 0, OPT_TRANSFER},
    {"tonemap", required_argument, 0, OPT_TONEMAP},
    {"exposure", required_argument, 0, OPT_EXPOSURE},
    {"exr-float", no_argument, 0, OPT_EXR_FLOAT},
    {"exr-compression", required_argument, 0, OPT_EXR_COMPRESSION},
    {"ssao", required_argument, 0, OPT_SSAO},
    {"ao", required_argument, 0, OPT_AO},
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
    {"orbit", required_argument, 0, OPT_ORBIT},
    {"elevation", required_argument, 0, OPT_ELEVATION},
    {"turns", required_argument, 0, OPT_TURNS},
    {"camera-position", required_argument, 0, OPT_CAMERA_POSITION},
    {"look-at", required_argument, 0, OPT_LOOK_AT},
    {"up", required_argument, 0, OPT_UP},
    {"light", required_argument, 0, OPT_LIGHT},
    {"path-param", required_argument, 0, OPT_PATH_PARAM},
    {"constant-speed", no_argument, 0, OPT_CONSTANT_SPEED},
    {"dump", required_argument, 0, OPT_DUMP},
    {"shard", required_argument, 0, OPT_SHARD},
    {"skip-existing", no_argument, 0, OPT_SKIP_EXISTING},
    {"timings", required_argument, 0, OPT_TIMINGS},
    {"timings-sync", no_argument, 0, OPT_TIMINGS_SYNC},
    {"trace", required_argument, 0, OPT_TRACE},
    {"png-level", required_argument, 0, OPT_PNG_LEVEL},
    {"no-write", no_argument, 0, OPT_NO_WRITE},
    {"light-cutoff", required_argument, 0, OPT_LIGHT_CUTOFF},
    {"lights", required_argument, 0, OPT_LIGHTS},
    {"asset-root", required_argument, 0, OPT_ASSET_ROOT},
    {"gpu", required_argument, 0, OPT_GPU},
    {"quiet", no_argument, 0, 'q'},
    {"verbose", no_argument, 0, 'v'},
    {"help", no_argument, 0, 'h'},
    {0, 0, 0, 0},
};

/* ---------------------------------------------------------------- render settings */

static int parse_choice(const char *option, const char *value, const char *const *names,
                        int count, int *out)
{
    for (int i = 0; i < count; i++)
        if (strcmp(value, names[i]) == 0) {
            *out = i;
            return 0;
        }
    char expected[160] = "one of";
    for (int i = 0; i < count; i++)
        snprintf(expected + strlen(expected), sizeof expected - strlen(expected), "%s %s",
                 i ? "," : "", names[i]);
    fprintf(stderr, "emerald: error: %s: expected %s, found \"%s\"\n", option, expected, value);
    return -1;
}

static int parse_mode(const char *value, em_render_options *o)
{
    static const char *const names[] = {"deferred", "forward", "position", "normal",
                                        "albedo", "specular", "ssao", "floor"};
    int choice;
    if (parse_choice("--mode", value, names, 8, &choice))
        return -1;
    o->mode = choice == 0   ? EM_MODE_DEFERRED
              : choice == 1 ? EM_MODE_FORWARD
              : choice == 7 ? EM_MODE_FLOOR
                            : EM_MODE_VIEW;
    if (o->mode == EM_MODE_VIEW)
        o->view_aov = em_aov_for_mode_name(value);
    return 0;
}

/* --ao off is --ssao off; a method turns it on. */
static int parse_ao(const char *value, em_render_options *o)
{
    static const char *const names[] = {"hemisphere", "gtao", "off"};
    int choice;
    if (parse_choice("--ao", value, names, 3, &choice))
        return -1;
    o->ssao = choice != 2;
    if (o->ssao)
        o->ao_method = choice == 1 ? EM_AO_GTAO : EM_AO_HEMISPHERE;
    return 0;
}

static int parse_depth_range(const char *value, em_render_options *o)
{
    char *comma, *end;
    double low = strtod(value, &comma), high = *comma == ',' ? strtod(comma + 1, &end) : 0;
    if (comma == value || *comma != ',' || end == comma + 1 || *end || !(low >= 0) ||
        !(high > low) || !isfinite(high)) {
        fprintf(stderr, "emerald: error: --depth-range: expected NEAR,FAR with 0 <= NEAR < FAR, "
                        "found \"%s\"\n", value);
        return -1;
    }
    o->has_depth_range = true;
    o->depth_range[0] = (float)low;
    o->depth_range[1] = (float)high;
    return 0;
}

static int parse_output_setting(int code, const char *value, em_render_options *o)
{
    static const char *const depths[] = {"8", "16"};
    static const char *const transfers[] = {"srgb", "linear"};
    static const char *const tonemaps[] = {"none", "reinhard", "aces"};
    int choice;
    switch (code) {
    case OPT_MODE: return parse_mode(value, o);
    case OPT_DEPTH_RANGE: return parse_depth_range(value, o);
    case OPT_BIT_DEPTH:
        if (parse_choice("--bit-depth", value, depths, 2, &choice))
            return -1;
        o->bit_depth = choice ? 16 : 8;
        return 0;
    case OPT_TRANSFER:
        if (parse_choice("--transfer", value, transfers, 2, &choice))
            return -1;
        o->srgb = choice == 0;
        return 0;
    case OPT_TONEMAP:
        if (parse_choice("--tonemap", value, tonemaps, 3, &choice))
            return -1;
        o->tonemap = (em_tonemap)choice;
        return 0;
    case OPT_EXPOSURE: return em_arg_float("--exposure", value, -64, 64, &o->exposure);
    default: return 1; /* not an output setting */
    }
}

/* Sets one render setting on options; 1 when code is not a render setting. */
static int apply_setting(int code, const char *value, em_render_options *o)
{
    switch (code) {
    case 's': return em_arg_size("--size", value, &o->width, &o->height);
    case OPT_SSAO: return em_arg_on_off("--ssao", value, &o->ssao);
    case OPT_AO: return parse_ao(value, o);
    case OPT_SSAO_SAMPLES:
        return em_arg_int("--ssao-samples", value, 1, EM_MAX_SSAO_SAMPLES, &o->ssao_samples);
    case OPT_SSAO_RADIUS: return em_arg_float("--ssao-radius", value, 1e-6, 1e6, &o->ssao_radius);
    case OPT_SSAO_BIAS: return em_arg_float("--ssao-bias", value, 0, 1e6, &o->ssao_bias);
    case OPT_SSAO_BLUR: return em_arg_on_off("--ssao-blur", value, &o->ssao_blur);
    case OPT_AMBIENT: return em_arg_float("--ambient", value, 0, 1e6, &o->ambient);
    case OPT_BACKGROUND: return em_arg_color("--background", value, o->background);
    case OPT_FOV: return em_arg_float("--fov", value, 1, 179, &o->fov_degrees);
    case OPT_TIME_STEP: return em_arg_float("--time-step", value, 1e-9, 1e9, &o->time_step);
    case OPT_NO_CULL: o->cull = false; return 0;
    case OPT_LIGHT_CUTOFF: return em_arg_float("--light-cutoff", value, 1e-9, 1, &o->light_cutoff);
    case OPT_LIGHTS: return em_arg_int("--lights", value, 0, 100000000, &o->light_limit);
    default: return parse_output_setting(code, value, o);
    }
}

void em_render_apply_settings(const em_render_request *request, em_render_options *options)
{
    for (int i = 0; i < request->setting_count; i++)
        apply_setting(request->settings[i].code, request->settings[i].value, options);
}

/* ---------------------------------------------------------------- camera options */

static int parse_light(const char *value, em_render_request *r)
{
    float numbers[6];
    if (em_arg_numbers("--light", value, 6, numbers, "X,Y,Z,R,G,B (a position and a linear colour)"))
        return -1;
    if (numbers[3] < 0 || numbers[4] < 0 || numbers[5] < 0) {
        fprintf(stderr, "emerald: error: --light: colours must be >= 0, found \"%s\"\n", value);
        return -1;
    }
    if (r->light_count == EM_MAX_COMMAND_LIGHTS) {
        fprintf(stderr, "emerald: error: --light: at most %d lights\n", EM_MAX_COMMAND_LIGHTS);
        return -1;
    }
    em_light_def *light = &r->lights[r->light_count++];
    memcpy(light->position, numbers, sizeof light->position);
    memcpy(light->color, numbers + 3, sizeof light->color);
    light->line = 0;
    return 0;
}

static int parse_camera_option(int code, const char *value, em_render_request *r)
{
    static const char *const params[] = {"uniform", "centripetal", "chordal"};
    static const char *const ups[] = {"y", "z"};
    int choice;
    switch (code) {
    case OPT_ORBIT: return em_arg_int("--orbit", value, 1, 1000000, &r->orbit_frames);
    case OPT_ELEVATION:
        return em_arg_float("--elevation", value, -89, 89, &r->orbit_elevation_degrees);
    case OPT_TURNS: return em_arg_float("--turns", value, 1e-3, 1000, &r->orbit_turns);
    case OPT_CAMERA_POSITION:
        r->has_camera_position = true;
        return em_arg_numbers("--camera-position", value, 3, r->camera_position, "X,Y,Z");
    case OPT_LOOK_AT:
        r->has_look_at = true;
        return em_arg_numbers("--look-at", value, 3, r->look_at, "X,Y,Z");
    case OPT_UP:
        if (parse_choice("--up", value, ups, 2, &choice))
            return -1;
        r->z_up = choice == 1;
        return 0;
    case OPT_LIGHT: return parse_light(value, r);
    case OPT_PATH_PARAM:
        if (parse_choice("--path-param", value, params, 3, &choice))
            return -1;
        r->path_options.param = (em_path_param)choice;
        return 0;
    case OPT_CONSTANT_SPEED: r->path_options.constant_speed = true; return 0;
    default: return 1;
    }
}

/* ---------------------------------------------------------------- other options */

static int parse_timings_path(const char *value, em_render_request *r)
{
    const char *dot = strrchr(value, '.');
    if (!dot || (strcmp(dot, ".csv") != 0 && strcmp(dot, ".jsonl") != 0)) {
        fprintf(stderr, "emerald: error: --timings: the name must end in .csv or .jsonl, "
                        "found \"%s\"\n", value);
        return -1;
    }
    r->timings_path = value;
    return 0;
}

static int parse_shard(const char *value, em_render_request *r)
{
    char *slash, *end;
    long k = strtol(value, &slash, 10), n = *slash == '/' ? strtol(slash + 1, &end, 10) : 0;
    if (slash == value || *slash != '/' || end == slash + 1 || *end || n < 1 || n > 100000 ||
        k < 1 || k > n) {
        fprintf(stderr, "emerald: error: --shard: expected K/N with 1 <= K <= N <= 100000, "
                        "found \"%s\"\n", value);
        return -1;
    }
    r->shard_index = (int)k;
    r->shard_count = (int)n;
    return 0;
}

static int parse_request_option(int code, const char *value, em_render_request *r)
{
    static const char *const compressions[] = {"zip", "piz", "none"};
    static const em_exr_compression compression_codes[] = {EM_EXR_ZIP, EM_EXR_PIZ, EM_EXR_NONE};
    char message[256];
    int choice;
    switch (code) {
    case 'o': r->output.pattern = value; return 0;
    case 'f': r->frames = value; return 0;
    case OPT_CAMERA_PATH: r->camera_path = value; return 0;
    case OPT_CONTACT_SHEET: r->output.contact_sheet = value; return 0;
    case OPT_EXR_FLOAT: r->output.exr_half = false; return 0;
    case OPT_EXR_COMPRESSION:
        if (parse_choice("--exr-compression", value, compressions, 3, &choice))
            return -1;
        r->output.exr_compression = compression_codes[choice];
        return 0;
    case OPT_AOV:
        if (em_aov_parse_list(value, &r->output.aovs, message, sizeof message) == 0)
            return 0;
        fprintf(stderr, "emerald: error: --aov: %s\n", message);
        return -1;
    case OPT_ASSET_ROOT:
        if (r->load.asset_root_count == (int)(sizeof r->load.asset_roots / sizeof r->load.asset_roots[0])) {
            fprintf(stderr, "emerald: error: --asset-root: at most 64 folders\n");
            return -1;
        }
        r->load.asset_roots[r->load.asset_root_count++] = value;
        return 0;
    case OPT_GPU: return em_arg_int("--gpu", value, 0, 15, &r->gpu_index);
    case 'q': r->quiet = true; return 0;
    case 'v': r->verbose = true; return 0;
    case OPT_DUMP: r->dump_path = value; return 0;
    case OPT_SHARD: return parse_shard(value, r);
    case OPT_SKIP_EXISTING: r->skip_existing = true; return 0;
    case OPT_TIMINGS: return parse_timings_path(value, r);
    case OPT_TIMINGS_SYNC: r->timings_sync = true; return 0;
    case OPT_TRACE: r->trace_path = value; return 0;
    case OPT_PNG_LEVEL: return em_arg_int("--png-level", value, 0, 9, &r->output.png_level);
    case OPT_NO_WRITE: r->output.no_write = true; return 0;
    default: return parse_camera_option(code, value, r);
    }
}

/* A render setting is checked on a scratch copy now and replayed over the scene later. */
static int keep_setting(int code, const char *value, em_render_request *r)
{
    em_render_options scratch;
    em_render_options_defaults(&scratch);
    if (apply_setting(code, value, &scratch))
        return -1;
    if (r->setting_count == EM_MAX_RENDER_SETTINGS) {
        fprintf(stderr, "emerald: error: more than %d render settings\n", EM_MAX_RENDER_SETTINGS);
        return -1;
    }
    r->settings[r->setting_count++] = (em_render_setting){code, value};
    return 0;
}

static int parse_gpu_environment(em_render_request *request)
{
    const char *value = getenv("EMERALD_GPU");
    if (!value || !*value)
        return 0;
    return em_arg_int("EMERALD_GPU", value, 0, 15, &request->gpu_index);
}

static void set_defaults(const char *command, em_render_request *r)
{
    memset(r, 0, sizeof *r);
    r->command = command;
    r->output.pattern = "frame_####.png";
    r->output.exr_half = true;
    r->output.exr_compression = EM_EXR_ZIP;
    r->output.png_level = EM_PNG_DEFAULT_LEVEL;
    r->gpu_index = -1;
    r->orbit_elevation_degrees = 20.0f;
    r->orbit_turns = 1.0f;
}

/* Options of `render` that `path` has no use for, and the reverse. */
static bool option_belongs(const char *command, int code)
{
    static const int render_only[] = {'o', OPT_MODE, OPT_AOV, OPT_DEPTH_RANGE,
                                      OPT_CONTACT_SHEET, OPT_BIT_DEPTH, OPT_TRANSFER,
                                      OPT_TONEMAP, OPT_EXPOSURE, OPT_EXR_FLOAT,
                                      OPT_EXR_COMPRESSION, OPT_SSAO, OPT_SSAO_SAMPLES,
                                      OPT_SSAO_RADIUS, OPT_SSAO_BIAS, OPT_SSAO_BLUR,
                                      OPT_AMBIENT, OPT_BACKGROUND, OPT_NO_CULL, OPT_GPU, 'v',
                                      OPT_LIGHT_CUTOFF, OPT_LIGHTS,
                                      OPT_SHARD, OPT_SKIP_EXISTING, OPT_TIMINGS,
                                      OPT_TIMINGS_SYNC, OPT_TRACE, OPT_PNG_LEVEL, OPT_NO_WRITE};
    bool path = strcmp(command, "path") == 0;
    if (code == OPT_DUMP)
        return path;
    for (size_t i = 0; path && i < sizeof render_only / sizeof render_only[0]; i++)
        if (render_only[i] == code)
            return false;
    return true;
}

int em_render_parse_arguments(const char *command, int argc, char **argv,
                              em_render_request *r)
{
    set_defaults(command, r);
    optind = 1;
    opterr = 0;
    int code, index = -1;
    while ((code = getopt_long(argc, argv, ":o:f:s:qvh", RENDER_OPTIONS, &index)) != -1) {
        if (code == 'h') {
            fputs(strcmp(command, "path") == 0 ? PATH_HELP : RENDER_HELP, stdout);
            return 0;
        }
        if (code == '?')
            return em_usage_error(command, "unknown option %s", argv[optind - 1]);
        if (code != ':' && !option_belongs(command, code)) {
            if (index >= 0)
                return em_usage_error(command, "unknown option --%s", RENDER_OPTIONS[index].name);
            return em_usage_error(command, "unknown option -%c", code);
        }
        index = -1;
        if (code == ':')
            return em_usage_error(command, "option %s needs a value", argv[optind - 1]);
        int handled = parse_request_option(code, optarg, r);
        if (handled == 1)
            handled = keep_setting(code, optarg, r);
        if (handled)
            return EM_EXIT_USAGE;
    }
    if (r->gpu_index < 0 && parse_gpu_environment(r))
        return EM_EXIT_USAGE;
    if (optind >= argc)
        return em_usage_error(command, "no scene file given");
    if (optind + 1 < argc)
        return em_usage_error(command, "unexpected argument \"%s\"", argv[optind + 1]);
    if (strcmp(command, "path") == 0 && !r->dump_path)
        return em_usage_error(command, "--dump FILE.csv is required");
    r->scene_path = argv[optind];
    const char *dot = strrchr(r->output.pattern, '.');
    r->output.exr = dot && strcmp(dot, ".exr") == 0;
    return -1;
}

int em_render_check_output(const em_render_request *r, long frame_count)
{
    if (strcmp(r->command, "path") == 0)
        return 0;
    const char *pattern = r->output.pattern;
    const char *dot = strrchr(pattern, '.');
    if (!dot || (strcmp(dot, ".png") != 0 && strcmp(dot, ".exr") != 0))
        return em_usage_error("render", "--output %s: the name must end in .png or .exr", pattern);
    if (frame_count > 1 && !em_output_pattern_has_number(pattern))
        return em_usage_error("render",
                              "--output %s has no '#' for the frame number, but %ld frames "
                              "are asked for",
                              pattern, frame_count);
    const char *sheet = r->output.contact_sheet;
    const char *sheet_dot = sheet ? strrchr(sheet, '.') : NULL;
    if (sheet && (!sheet_dot || strcmp(sheet_dot, ".png") != 0))
        return em_usage_error("render", "--contact-sheet %s: the name must end in .png", sheet);
    return 0;
}

bool em_render_option_takes_value(const char *arg)
{
    if (arg[0] == '-' && arg[1] && arg[1] != '-' && !arg[2])
        return strchr("ofs", arg[1]) != NULL;
    if (strncmp(arg, "--", 2) != 0 || strchr(arg, '='))
        return false;
    for (const struct option *o = RENDER_OPTIONS; o->name; o++)
        if (strcmp(o->name, arg + 2) == 0)
            return o->has_arg == required_argument;
    return false;
}
