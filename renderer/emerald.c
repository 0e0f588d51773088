/* emerald: the public API's device and renderer handles over gpu/ (the world is
 * batch/job.c, the batch runtime batch/batch.c). */
#include "emerald.h"

#include <pthread.h>
#include <stdlib.h>

#include "batch.h"
#include "gpu_scene.h"
#include "job.h"
#include "target_limits.h"

/* ---------------------------------------------------------------- device */

int em_device_create(const em_device_desc *desc, em_device **out, em_error *err)
{
    *out = NULL;
    em_device *device = calloc(1, sizeof *device);
    if (!device)
        return em_error_set(err, EM_EXIT_CONTEXT, NULL, 0, 0, "out of memory");
    em_context_options options = {desc->choose_gpu ? desc->gpu_index : -1, desc->debug};
    double start = em_wall_seconds();
    if (em_context_create(&options, &device->context, err)) {
        free(device);
        return -1;
    }
    em_stage_add(&device->stages, EM_STAGE_CONTEXT, start, em_wall_seconds());
    *out = device;
    return 0;
}

struct em_device_start {
    pthread_t thread;
    em_device_desc desc;
    em_device *device;
    em_error err;
    int status;
};

static void *create_device(void *argument)
{
    em_device_start *start = argument;
    start->status = em_device_create(&start->desc, &start->device, &start->err);
    if (start->status == 0) {
        double warm_up = em_wall_seconds(); /* counted as making the context */
        em_gpu_scene_warm_up();
        em_stage_add(&start->device->stages, EM_STAGE_CONTEXT, warm_up, em_wall_seconds());
        em_context_release(&start->device->context);
    }
    return NULL;
}

int em_device_start_create(const em_device_desc *desc, em_device_start **out)
{
    em_device_start *start = calloc(1, sizeof *start);
    *out = NULL;
    if (!start)
        return -1;
    start->desc = *desc;
    if (pthread_create(&start->thread, NULL, create_device, start)) {
        free(start);
        return -1;
    }
    *out = start;
    return 0;
}

int em_device_finish(em_device_start *start, em_device **device, em_error *err)
{
    pthread_join(start->thread, NULL);
    *device = start->device;
    int status = start->status;
    if (status)
        *err = start->err;
    else if ((status = em_context_acquire(&start->device->context, err))) {
        em_device_destroy(start->device);
        *device = NULL;
    }
    free(start);
    return status;
}

em_device_info em_device_describe(const em_device *device)
{
    return (em_device_info){device->context.platform, device->context.renderer,
                            device->context.version};
}

void em_device_destroy(em_device *device)
{
    if (!device)
        return;
    em_context_destroy(&device->context);
    free(device);
}

/* ---------------------------------------------------------------- renderer */

int em_renderer_create(em_device *device, em_world *world, const em_renderer_desc *desc,
                       em_renderer **out, em_error *err)
{
    *out = NULL;
    if (world->assets.released)
        return em_error_set(err, EM_EXIT_CONTEXT, NULL, 0, 0,
                            "the world's meshes and textures were freed after an earlier "
                            "renderer's upload (keep_cpu_data)");
    em_renderer_desc resolved = em_renderer_desc_resolve(desc);
    if (em_target_check_size("--size", resolved.width, resolved.height, resolved.bit_depth, err))
        return -1; /* before any target is made */
    em_renderer *renderer = calloc(1, sizeof *renderer);
    if (!renderer)
        return em_error_set(err, EM_EXIT_CONTEXT, NULL, 0, 0, "out of memory");
    if (em_pipeline_create(&renderer->pipeline, desc, &world->assets,
                           em_scene_light_count(&world->scene), err)) {
        em_renderer_destroy(renderer);
        return -1;
    }
    /* the context is current; the device's handle carries its stage */
    em_stage_merge(&renderer->stages, &device->stages);
    em_stage_merge(&renderer->stages, &renderer->pipeline.stages);
    *out = renderer;
    return 0;
}

static em_pass_inputs inputs_of(const em_world *world, const em_frame_params *params,
                                bool need_gbuffer)
{
    /* the API's callers may read any target: the id and motion targets are always filled,
     * and the HDR image kept */
    return (em_pass_inputs){&world->scene, &world->assets, &world->state, params, need_gbuffer,
                            true, true};
}

void em_renderer_render(em_renderer *renderer, const em_world *world,
                        const em_frame_params *params, bool need_gbuffer)
{
    em_pass_inputs inputs = inputs_of(world, params, need_gbuffer);
    em_pipeline_render(&renderer->pipeline, &inputs, NULL);
}

void em_renderer_read(em_renderer *renderer, const em_world *world, const em_frame_params *params,
                      em_target target, em_aov aov, void *pixels)
{
    em_pipeline *p = &renderer->pipeline;
    if (target == EM_TARGET_OUTPUT) {
        em_pipeline_read_output(p, pixels);
        return;
    }
    if (target == EM_TARGET_AOV)
        em_pipeline_draw_aov(p, aov, false, &world->state, params);
    em_pipeline_read_float(p, target == EM_TARGET_HDR, pixels);
}

size_t em_renderer_bytes_per_pixel(const em_renderer_desc *desc, const em_frame_params *frame)
{
    bool gtao_full = frame->ssao && frame->ao_method == EM_AO_GTAO &&
                     frame->ao_resolution == EM_AO_FULL;
    return em_target_bytes_per_pixel(em_renderer_desc_resolve(desc).bit_depth, gtao_full);
}

void em_renderer_destroy(em_renderer *renderer)
{
    if (!renderer)
        return;
    em_pipeline_destroy(&renderer->pipeline);
    free(renderer);
}
