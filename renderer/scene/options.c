/* options: the render options' defaults (the original engine's) and how the scene's
 * [camera] section overrides them ([render] lines go through the command line's option
 * table). */
#include <string.h>

#include "emerald.h"
#include "options.h"

void em_render_options_defaults(em_render_options *options)
{
    *options = (em_render_options){
        .renderer = em_renderer_desc_resolve(&(em_renderer_desc){0}),
        .frame = {
            .mode = EM_MODE_DEFERRED,
            .ssao = true,
            .ao_method = EM_AO_HEMISPHERE,
            .ssao_blur = true,
            .ssao_radius = EM_DEFAULT_SSAO_RADIUS,
            .ssao_bias = EM_DEFAULT_SSAO_BIAS,
            .ambient = EM_DEFAULT_AMBIENT,
            .attenuation = {1.0f, 0.001f, 0.0008f},
            .light_cutoff = EM_DEFAULT_LIGHT_CUTOFF,
            .light_limit = -1,
            .background = {0, 0, 0},
            .time_step = EM_DEFAULT_TIME_STEP,
            .cull = true,
            .lighting = EM_LIGHTING_AUTO,
            .fov_degrees = EM_DEFAULT_FOV_DEGREES,
            .near_plane = EM_DEFAULT_NEAR,
            .far_plane = EM_DEFAULT_FAR,
            .tonemap = EM_TONEMAP_NONE,
            .exposure = 0.0f,
            .srgb = true,
        },
    };
}

em_renderer_desc em_renderer_desc_resolve(const em_renderer_desc *desc)
{
    em_renderer_desc resolved = *desc;
    if (resolved.width <= 0 || resolved.height <= 0) {
        resolved.width = EM_DEFAULT_WIDTH;
        resolved.height = EM_DEFAULT_HEIGHT;
    }
    if (resolved.bit_depth == 0)
        resolved.bit_depth = EM_DEFAULT_BIT_DEPTH;
    if (resolved.ssao_samples == 0)
        resolved.ssao_samples = EM_DEFAULT_SSAO_SAMPLES;
    if (resolved.ssaa <= 0)
        resolved.ssaa = 1;
    return resolved;
}

void em_render_options_apply_camera(em_render_options *options, const em_scene *scene)
{
    em_frame_params *f = &options->frame;
    const em_camera_def *c = &scene->camera;
    if (c->has_fov)
        f->fov_degrees = c->fov_degrees;
    if (c->has_near)
        f->near_plane = c->near_plane;
    if (c->has_far)
        f->far_plane = c->far_plane;
}
