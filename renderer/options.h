/* options: the render settings a frame depends on, with the original engine's defaults,
 * overridden by a scene's [render]/[camera] sections and then by the command line. */
#ifndef EM_OPTIONS_H
#define EM_OPTIONS_H

#include <stdbool.h>

#include "scene.h"

#define EM_MAX_SSAO_SAMPLES 256
#define EM_DEFAULT_SSAO_SAMPLES 16
#define EM_DEFAULT_SSAO_RADIUS 5.0f
#define EM_DEFAULT_SSAO_BIAS 0.025f
#define EM_DEFAULT_AMBIENT 0.05f
#define EM_DEFAULT_TIME_STEP 0.1f
/* A quarter of the smallest step of an 8-bit sRGB code near black: cutting lights off
 * there changes no 8-bit pixel. */
#define EM_DEFAULT_LIGHT_CUTOFF (1.0f / (4.0f * 255.0f * 12.92f))

typedef enum {
    EM_MODE_DEFERRED, /* the G-buffer pipeline with SSAO */
    EM_MODE_FORWARD,  /* one pass per mesh, no G-buffer, no SSAO: the original's comparison */
    EM_MODE_VIEW,     /* one G-buffer quantity (view_aov) shown as the frame */
    EM_MODE_FLOOR,    /* one trivial full-screen pass into the G-buffer: benchmark reference */
} em_render_mode;

/* --ao: which ambient occlusion runs when ssao is on. */
typedef enum {
    EM_AO_HEMISPHERE, /* the original's normal-oriented hemisphere kernel (shaders/ssao) */
    EM_AO_GTAO,       /* horizon-based, cosine-weighted (renderer/ao_pass, shaders/gtao) */
} em_ao_method;

typedef enum { EM_TONEMAP_NONE, EM_TONEMAP_REINHARD, EM_TONEMAP_ACES } em_tonemap;

typedef struct {
    int width, height;
    em_render_mode mode;
    int view_aov; /* em_aov shown by EM_MODE_VIEW */
    bool ssao;
    em_ao_method ao_method; /* when ssao is on */
    bool ssao_blur;
    int ssao_samples;
    float ssao_radius;
    float ssao_bias;
    float ambient;
    float attenuation[3]; /* constant, linear, quadratic */
    float light_cutoff;   /* linear contribution below which a light is cut off */
    int light_limit;      /* --lights N: shade only the first N lights; -1: all */
    float background[3];  /* linear */
    float time_step;
    bool cull;
    /* camera projection; fov and planes may come from [camera] */
    float fov_degrees;
    float near_plane, far_plane;
    /* the output image */
    em_tonemap tonemap;
    float exposure;   /* stops: the HDR image is scaled by 2^exposure before tone mapping */
    bool srgb;        /* sRGB transfer (default) or linear values in PNG files */
    int bit_depth;    /* 8 or 16 */
    bool has_depth_range; /* depth visualisation over depth_range, else near..far */
    float depth_range[2];
} em_render_options;

void em_render_options_defaults(em_render_options *options);

/* Takes every value the scene's [render] and [camera] sections set. */
void em_render_options_apply_scene(em_render_options *options, const em_scene *scene);

#endif
