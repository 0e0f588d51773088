/* options: defaults of the original engine and the scene's overrides. */
#include "options.h"

#include <string.h>

#include "camera.h"

void em_render_options_defaults(em_render_options *options)
{
    *options = (em_render_options){
        .width = 1280,
        .height = 720,
        .ssao = true,
        .ao_method = EM_AO_HEMISPHERE,
        .ssao_blur = true,
        .ssao_samples = EM_DEFAULT_SSAO_SAMPLES,
        .ssao_radius = EM_DEFAULT_SSAO_RADIUS,
        .ssao_bias = EM_DEFAULT_SSAO_BIAS,
        .ambient = EM_DEFAULT_AMBIENT,
        .attenuation = {1.0f, 0.001f, 0.0008f},
        .light_cutoff = EM_DEFAULT_LIGHT_CUTOFF,
        .light_limit = -1,
        .background = {0, 0, 0},
        .time_step = EM_DEFAULT_TIME_STEP,
        .cull = true,
        .fov_degrees = EM_DEFAULT_FOV_DEGREES,
        .near_plane = EM_DEFAULT_NEAR,
        .far_plane = EM_DEFAULT_FAR,
        .mode = EM_MODE_DEFERRED,
        .tonemap = EM_TONEMAP_NONE,
        .exposure = 0.0f,
        .srgb = true,
        .bit_depth = 8,
    };
}

void em_render_options_apply_scene(em_render_options *options, const em_scene *scene)
{
    const em_render_def *r = &scene->render;
    if (r->has_ambient)
        options->ambient = r->ambient;
    if (r->has_attenuation)
        memcpy(options->attenuation, r->attenuation, sizeof options->attenuation);
    if (r->has_ssao_samples)
        options->ssao_samples = r->ssao_samples;
    if (r->has_ssao_radius)
        options->ssao_radius = r->ssao_radius;
    if (r->has_ssao_bias)
        options->ssao_bias = r->ssao_bias;
    if (r->has_ao) {
        options->ssao = r->ao != EM_SCENE_AO_OFF;
        if (options->ssao)
            options->ao_method = r->ao == EM_SCENE_AO_GTAO ? EM_AO_GTAO : EM_AO_HEMISPHERE;
    }
    if (r->has_background)
        memcpy(options->background, r->background, sizeof options->background);
    if (r->has_time_step)
        options->time_step = r->time_step;
    const em_camera_def *c = &scene->camera;
    if (c->has_fov)
        options->fov_degrees = c->fov_degrees;
    if (c->has_near)
        options->near_plane = c->near_plane;
    if (c->has_far)
        options->far_plane = c->far_plane;
}
