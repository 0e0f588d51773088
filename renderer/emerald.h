/* emerald: the engine's public API, the one header the command line (cli/) uses.
 *
 * In the manner of sokol_gfx: plain-data desc structs (where zero means the default,
 * as each field says), opaque handles, explicit create and destroy. No GL type here.
 *
 *   em_world     what is rendered: a scene file (or one model file with a light rig),
 *                its models and textures, the camera (paths, --camera-path, an orbit or a
 *                fixed camera) and the per-frame state; CPU only.
 *   em_device    the one GL context of the process (EGL device or surfaceless).
 *   em_renderer  the GPU pipeline for a world: targets sized once (em_renderer_desc),
 *                frames rendered with per-frame parameters (em_frame_params).
 *   em_batch     the batch runtime: a renderer's frames written to PNG/EXR files, AOVs
 *                and contact sheets on a writer thread, with timing logs.
 *
 * A render: em_world_load -> em_world_default_options (then the caller's overrides) ->
 * em_world_prepare -> em_device_create -> em_renderer_create -> em_batch_create ->
 * em_batch_render for each frame -> em_batch_finish -> destroy in reverse order.
 * (em_device_start_create before em_world_load and em_device_finish in place of
 * em_device_create make the device on a thread of its own while the world loads.)
 * Errors come back as -1 with an em_error (message and exit code, error.h). */
#ifndef EM_EMERALD_H
#define EM_EMERALD_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

#include "error.h"
#include "scene.h"
#include "shader_shared.h" /* EM_AOV_*, EM_TONEMAP_*, EM_MAX_SSAO_SAMPLES */
#include "util.h"          /* atomic files, parent folders */

/* ---------------------------------------------------------------- settings */

/* The original engine's constants (SCENE-FORMAT.md) and emerald's own defaults. */
#define EM_DEFAULT_WIDTH 1280
#define EM_DEFAULT_HEIGHT 720
#define EM_DEFAULT_BIT_DEPTH 8
#define EM_DEFAULT_SSAO_SAMPLES 16
#define EM_DEFAULT_SSAO_RADIUS 5.0f
#define EM_DEFAULT_SSAO_BIAS 0.025f
#define EM_DEFAULT_AMBIENT 0.05f
#define EM_DEFAULT_TIME_STEP 0.1f
/* The original passed 45 to a function that wanted radians: 45 rad wraps to this. */
#define EM_DEFAULT_FOV_DEGREES 58.31f
#define EM_DEFAULT_NEAR 0.1f
#define EM_DEFAULT_FAR 1000.0f
/* A quarter of the smallest step of an 8-bit sRGB code near black: cutting lights off
 * there changes no 8-bit pixel. */
#define EM_DEFAULT_LIGHT_CUTOFF (1.0f / (4.0f * 255.0f * 12.92f))
#define EM_MAX_IMAGE_SIDE 16384

typedef int em_aov;     /* EM_AOV_* (shader_shared.h) */
typedef int em_tonemap; /* EM_TONEMAP_* (shader_shared.h) */

typedef enum {
    EM_MODE_DEFERRED, /* the G-buffer pipeline with SSAO */
    EM_MODE_FORWARD,  /* one pass per mesh, no G-buffer, no SSAO: the original's comparison */
    EM_MODE_VIEW,     /* one G-buffer quantity (view_aov) shown as the frame */
    EM_MODE_FLOOR,    /* one trivial full-screen pass into the G-buffer: benchmark reference */
} em_render_mode;

/* --ao: which ambient occlusion runs when ssao is on. */
typedef enum {
    EM_AO_HEMISPHERE, /* the original's normal-oriented hemisphere kernel (shaders/ssao) */
    EM_AO_GTAO,       /* horizon-based, cosine-weighted (gpu/ao_pass, shaders/gtao) */
} em_ao_method;

/* --lighting: which deferred lighting pass shades a frame (gpu/passes.c). */
typedef enum {
    EM_LIGHTING_AUTO,     /* fragment while the lights in view are few, else tiled */
    EM_LIGHTING_FRAGMENT, /* full screen, every light in view at every pixel */
    EM_LIGHTING_TILED,    /* compute over tiles that keep the lights reaching them */
} em_lighting;

/* --ssao-resolution: the size the AO pass runs at. */
typedef enum {
    EM_AO_FULL, /* every pixel */
    EM_AO_HALF, /* ceil(w/2) x ceil(h/2), then a depth-aware upsample that also denoises */
} em_ao_resolution;

/* Creation-time settings: they size the targets and the SSAO kernel. Zero: default. */
typedef struct {
    int width, height; /* pixels; 0: EM_DEFAULT_WIDTH x EM_DEFAULT_HEIGHT */
    int bit_depth;     /* 8 or 16 (PNG samples); 0: 8 */
    int ssao_samples;  /* kernel size, 1..EM_MAX_SSAO_SAMPLES; 0: 16 */
    int ssaa;          /* anti-aliasing samples per axis, 1..EM_MAX_SSAA: the targets up to
                        * the HDR image are ssaa times the size, box-filtered down; 0: 1 */
    bool keep_cpu_data; /* keep the world's vertices, indices and decoded texture pixels
                         * after the upload, for a caller that reads them later (a CPU ray
                         * caster beside the render); false: freed once uploaded */
} em_renderer_desc;

#define EM_MAX_SSAA 4

/* Per-frame parameters: any frame may use others (em_frame_params_defaults has the
 * original engine's values; zero is a meaningful value for most fields). */
typedef struct {
    em_render_mode mode;
    em_aov view_aov;      /* shown by EM_MODE_VIEW */
    bool ssao;
    em_ao_method ao_method; /* when ssao is on */
    em_ao_resolution ao_resolution;
    bool ssao_blur;
    float ssao_radius;
    float ssao_bias;
    float ambient;
    float attenuation[3]; /* constant, linear, quadratic */
    float light_cutoff;   /* linear contribution below which a light is cut off */
    int light_limit;      /* shade only the first N lights; -1: all */
    float background[3];  /* linear */
    bool transparent;     /* background RGBA 0 (premultiplied), RGBA PNG: alpha = coverage */
    float time_step;      /* path time per frame */
    bool cull;
    em_lighting lighting;
    float fov_degrees;    /* vertical */
    float near_plane, far_plane;
    em_tonemap tonemap;
    float exposure;       /* stops: the HDR image is scaled by 2^exposure before tone mapping */
    bool srgb;            /* sRGB transfer (default) or linear values in PNG files */
    bool has_depth_range; /* depth pictures over depth_range, else near..far */
    float depth_range[2];
} em_frame_params;

/* Everything a render is set up with: what the renderer is created with and what each
 * frame is rendered with. */
typedef struct {
    em_renderer_desc renderer;
    em_frame_params frame;
} em_render_options;

/* The defaults of the original engine, every zero default resolved. */
void em_render_options_defaults(em_render_options *options);

/* desc with its zero fields replaced by their defaults. */
em_renderer_desc em_renderer_desc_resolve(const em_renderer_desc *desc);

/* ---------------------------------------------------------------- world */

typedef enum { EM_PATH_UNIFORM, EM_PATH_CENTRIPETAL, EM_PATH_CHORDAL } em_path_param;

typedef struct {
    em_path_param param;
    bool constant_speed; /* time the paths by arc length, for an even speed */
} em_path_options;

#define EM_MAX_ASSET_ROOTS 64
#define EM_MAX_COMMAND_LIGHTS 64

typedef struct {
    const char *input_path;  /* a scene file, or a model file Assimp imports */
    const char *camera_path; /* a scene file whose paths/camera drive the camera; NULL */
    const char *asset_roots[EM_MAX_ASSET_ROOTS]; /* more folders to find model files in */
    int asset_root_count;
    bool z_up;               /* a model's +Z is turned to +Y */
    bool quiet;              /* no warnings */
    bool has_camera_position, has_look_at; /* a fixed camera over the scene's */
    float camera_position[3], look_at[3];
    int orbit_frames;        /* 0: no orbit; else the frames of one orbit (or turns) */
    float orbit_elevation_degrees;
    float orbit_turns;       /* 0: 1 */
    em_path_options path_options;
    em_light_def lights[EM_MAX_COMMAND_LIGHTS]; /* for a model: instead of the light rig */
    int light_count;
} em_world_desc;

typedef struct em_world em_world;

/* Reads the scene (or makes one around a model file), the --camera-path file, the
 * models and their textures. Nothing else is decided yet. */
int em_world_load(const em_world_desc *desc, em_world **world, em_error *err);

/* The scene as parsed (its [render] lines are applied by the caller's option table). */
const em_scene *em_world_scene(const em_world *world);
bool em_world_is_model(const em_world *world);

/* The options this world starts from: the original's defaults, the scene's [camera]
 * projection, and for a lone model an SSAO radius and depth range scaled to its size. */
void em_world_default_options(const em_world *world, em_render_options *options);

/* Fixes the options of the render: the light rig of a model, the camera (command line
 * over --camera-path over the scene), path timing, the orbit, the per-frame state. */
int em_world_prepare(em_world *world, const em_render_options *options, em_error *err);

/* What one frame shows, after em_world_evaluate. */
typedef struct {
    long frame;
    double time;
    float camera_position[3], camera_target[3];
    int meshes_drawn, meshes_culled;
    long triangles_drawn;
    int lights_shaded;
    em_lighting lighting; /* the pass that lit it (after em_batch_render); AUTO: none, as
                           * in --mode forward */
    bool lights_unrolled; /* the fragment pass lit it by its program with the lights
                           * unrolled (after em_batch_render) */
} em_frame_info;

void em_world_evaluate(em_world *world, long frame, em_frame_info *info);

/* What `emerald info` prints. */
typedef struct {
    const char *path;
    int mesh_count, material_count, instance_count;
    long triangle_count;
} em_model_summary;

typedef struct {
    int model_count;     /* files */
    int instance_count, flat_instance_count;
    long meshes, triangles; /* over all instances */
    int image_count;
    int light_count, attached_light_count;
    float bounds_center[3], bounds_radius; /* at time 0 (after em_world_prepare) */
} em_world_summary;

void em_world_summarise(const em_world *world, em_world_summary *summary);

/* What `emerald info MODEL` prints for a world made around a model file (after
 * em_world_load): meshes, triangles, materials and their maps, the textures they name
 * that cannot be used, and the bounds. */
void em_world_describe_model(const em_world *world, FILE *out);
void em_world_model(const em_world *world, int index, em_model_summary *model);

void em_world_destroy(em_world *world);

/* ---------------------------------------------------------------- device */

typedef struct {
    bool choose_gpu; /* false: automatic (first hardware EGL device, else surfaceless) */
    int gpu_index;   /* with choose_gpu: the EGL device */
    bool debug;      /* a debug context */
} em_device_desc;

typedef struct em_device em_device;

typedef struct {
    const char *platform; /* "EGL device 0", "EGL surfaceless", ... */
    const char *renderer; /* GL_RENDERER */
    const char *version;  /* GL_VERSION */
} em_device_info;

/* Errors: EM_EXIT_CONTEXT with what was tried. */
int em_device_create(const em_device_desc *desc, em_device **device, em_error *err);

/* The same on a thread of its own, so that making the context (and the driver's first
 * compiles, em_device_finish's) overlaps the caller's em_world_prepare: start, load, then
 * finish, which waits for it and makes the context current on the calling thread, the
 * one that renders. finish gives em_device_create's errors; a start it is given once is
 * freed by it. start fails only when no thread can be made (then call em_device_create). */
typedef struct em_device_start em_device_start;
int em_device_start_create(const em_device_desc *desc, em_device_start **start);
int em_device_finish(em_device_start *start, em_device **device, em_error *err);
em_device_info em_device_describe(const em_device *device);
void em_device_destroy(em_device *device);

/* ---------------------------------------------------------------- renderer */

typedef struct em_renderer em_renderer;

/* Targets and programs for desc's size and kernel, and the world's meshes and textures
 * uploaded once; then, unless desc->keep_cpu_data, the world's CPU copies of them are
 * freed (a later renderer of the same world is refused: exit 5). The device must outlive
 * it. */
int em_renderer_create(em_device *device, em_world *world, const em_renderer_desc *desc,
                       em_renderer **renderer, em_error *err);

/* Renders the frame em_world_evaluate placed: the beauty in the HDR and output targets.
 * need_gbuffer: fill the G-buffer in forward mode too (for AOVs). */
void em_renderer_render(em_renderer *renderer, const em_world *world,
                        const em_frame_params *params, bool need_gbuffer);

typedef enum {
    EM_TARGET_OUTPUT, /* the tone-mapped image: RGBA of bit_depth bits per sample */
    EM_TARGET_HDR,    /* the linear lit image: RGBA floats */
    EM_TARGET_AOV,    /* one G-buffer quantity, raw: RGBA floats */
} em_target;

/* Reads a target of the frame just rendered, top row first, into pixels (width *
 * height * 4 samples). For EM_TARGET_AOV the quantity is drawn first. */
void em_renderer_read(em_renderer *renderer, const em_world *world, const em_frame_params *params,
                      em_target target, em_aov aov, void *pixels);

/* Bytes per pixel of the renderer's targets (in main memory on llvmpipe) for frames like
 * `frame` (GTAO at full size makes more), for an estimate of the memory a size needs
 * before anything is made. em_renderer_create refuses a size over the GL limits or one
 * the driver cannot make (exit 2). */
size_t em_renderer_bytes_per_pixel(const em_renderer_desc *desc, const em_frame_params *frame);

void em_renderer_destroy(em_renderer *renderer);

/* ---------------------------------------------------------------- batch */

/* Frames are many: a fast zlib level by default (--png-level). */
#define EM_PNG_DEFAULT_LEVEL 1

/* The PNG row filter. Sub is the default by measurement (bench/README.md): within 1-9%
 * of libpng's adaptive choice in size at a small part of its cost, and 2-25% smaller than
 * no filter. */
typedef enum {
    EM_PNG_FILTER_SUB, EM_PNG_FILTER_NONE, EM_PNG_FILTER_UP, EM_PNG_FILTER_AVERAGE,
    EM_PNG_FILTER_PAETH, EM_PNG_FILTER_ADAPTIVE,
} em_png_filter;

typedef enum { EM_EXR_ZIP, EM_EXR_PIZ, EM_EXR_NONE, EM_EXR_DWAA, EM_EXR_DWAB } em_exr_compression;

typedef struct {
    const char *pattern;       /* -o: '#' runs become the frame number; .png or .exr */
    unsigned aovs;             /* bits 1 << EM_AOV_* */
    bool exr_float;            /* every EXR channel 32-bit float (default: data channels
                                  (P, Z, motion) float, colour and the others half) */
    bool exr_half;             /* every float EXR channel 16-bit half (ids stay UINT) */
    em_exr_compression exr_compression;
    const char *contact_sheet; /* a PNG pattern or file; NULL: none */
    int png_level;             /* zlib level; 0 means 0, see EM_PNG_DEFAULT_LEVEL */
    em_png_filter png_filter;  /* zero: sub */
    bool no_write;             /* render and read back, write nothing (benchmarks) */
    const char *timings_path;  /* .csv or .jsonl; NULL: none */
    const char *trace_path;    /* Chrome trace JSON; NULL: none */
    bool timings_sync;         /* CPU clock with a finish per pass */
    long keep_rows;            /* keep up to N timing rows in memory (em_batch_row_ms) */
    long untimed_frames;       /* the first N frames rendered are not timed (warm-up) */
} em_batch_desc;


typedef struct em_batch em_batch;

/* Output buffers, the writer thread and the logs, for the options the world was prepared
 * with; the world's input files (scene, models, textures) are protected from being
 * overwritten. */
int em_batch_create(em_renderer *renderer, const em_world *world, const em_batch_desc *desc,
                    em_batch **batch, em_error *err);

/* Evaluates, renders and hands frame `frame`'s files to the writer; logs its timing row
 * once written. info (may be NULL) gets what the frame showed. */
int em_batch_render(em_batch *batch, em_world *world, long frame, em_frame_info *info,
                    em_error *err);

/* Waits for every file; writes the remaining timing rows; closes the logs (renamed into
 * place when keep). Returns the first error. */
int em_batch_finish(em_batch *batch, bool keep_logs, em_error *err);

/* The timing columns (GPU passes of the pass table, then read-back, encode, write) and
 * the rows kept with keep_rows: ms per column, and the whole frame's. */
int em_batch_column_count(const em_batch *batch);
const char *em_batch_column_name(const em_batch *batch, int column);
long em_batch_row_count(const em_batch *batch);
double em_batch_row_ms(const em_batch *batch, long row, int column); /* column -1: total */

/* Start-up stages, measured once per process: context, parse, import, decode, upload,
 * shaders, first_frame, first_write (man/emerald.1, TIMING). Seconds of a stage, or -1
 * where it was not measured (no frame written yet, nothing to decode). */
int em_batch_stage_count(void);
const char *em_batch_stage_name(int stage);
double em_batch_stage_seconds(const em_batch *batch, int stage);
/* Shader programs built so far: each is built the first time a frame needs it. */
int em_batch_programs_built(const em_batch *batch);

void em_batch_destroy(em_batch *batch);

/* Frame file names: each run of '#' in pattern becomes the frame number zero-padded to
 * the run's length. Returns -1 when out is too small. */
int em_frame_path(const char *pattern, long frame, char *out, size_t size);
bool em_pattern_has_number(const char *pattern);

/* Parses "normal,depth" or "all" into a set of bits 1 << EM_AOV_*. Returns -1 with a
 * message naming the unknown entry. */
int em_aov_parse_list(const char *text, unsigned *set, char *message, size_t size);
/* The AOV a view mode shows ("position", "normal", "albedo", "specular", "ssao"), or -1. */
int em_aov_for_mode_name(const char *name);

/* ---------------------------------------------------------------- images */

/* An image as named float planes (PNG samples scaled to 0..1, EXR channels as stored):
 * the one float-image type of emerald, used by compare and the tests. */
typedef struct {
    char name[64];  /* "R", "G", "B", "A", "Y" (grey PNG), "N.X", "AO.Y", ... */
    float *values;  /* width * height, top row first */
} em_image_channel;

typedef struct {
    int width, height;
    int channel_count;
    em_image_channel *channels;
} em_image;

/* Allocates width x height planes, zero-filled, named by names. Errors: EM_EXIT_INPUT
 * (out of memory, or a side < 1). */
int em_image_init(em_image *image, int width, int height, const char *const *names,
                  int channel_count, em_error *err);

/* Reads a PNG (by its signature) or an OpenEXR file (by its magic number). PNG samples
 * are scaled to 0..1 (v / 255 or v / 65535) with no transfer-function conversion;
 * channels are R G B [A], or Y [A] for grey; palettes are expanded. EXR channels keep
 * their names and values. Errors: EM_EXIT_INPUT naming the file. */
int em_image_load(const char *path, em_image *image, em_error *err);

/* The index of the channel called name, or -1. */
int em_image_find_channel(const em_image *image, const char *name);

/* The value of channel `name` at pixel (x, y), or NAN when the image has no such
 * channel. */
float em_image_value(const em_image *image, const char *name, int x, int y);

void em_image_free(em_image *image);

/* Writes RGBA8 sRGB pixels (top row first) as an 8-bit RGB PNG, atomically, creating
 * its folders. Errors: EM_EXIT_OUTPUT. */
int em_png_write_rgb8(const char *path, const unsigned char *rgba, int width, int height,
                      em_error *err);

#endif
