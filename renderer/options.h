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

typedef struct {
    int width, height;
    bool ssao;
    bool ssao_blur;
    int ssao_samples;
    float ssao_radius;
    float ssao_bias;
    float ambient;
    float attenuation[3]; /* constant, linear, quadratic */
    float background[3];  /* linear */
    float time_step;
    bool cull;
    /* camera projection; fov and planes may come from [camera] */
    float fov_degrees;
    float near_plane, far_plane;
} em_render_options;

void em_render_options_defaults(em_render_options *options);

/* Takes every value the scene's [render] and [camera] sections set. */
void em_render_options_apply_scene(em_render_options *options, const em_scene *scene);

#endif
