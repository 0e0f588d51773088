/* job: loading and preparing a world (emerald.h em_world), before any GL work. */
#include "job.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

#include "anim.h"
#include "camera.h"
#include "load.h"
#include "model_file.h"
#include "options.h"


/* A scene of one static instance of the model, at the origin for now. */
static int model_scene(const char *path, bool z_up, em_scene *scene, em_error *err)
{
    memset(scene, 0, sizeof *scene);
    if (access(path, R_OK) != 0)
        return em_error_set(err, EM_EXIT_INPUT, path, 0, 0, "cannot read the model file");
    scene->file_path = strdup(path);
    scene->folder = strdup(".");
    scene->instances = calloc(1, sizeof *scene->instances);
    if (!scene->file_path || !scene->folder || !scene->instances) {
        em_scene_free(scene);
        return em_error_set(err, EM_EXIT_INPUT, path, 0, 0, "out of memory");
    }
    scene->instance_count = 1;
    em_instance_def *instance = scene->instances;
    instance->model_path = strdup(path);
    instance->resolved_path = strdup(path);
    instance->scale = 1.0f;
    instance->anim_id = -1;
    /* Rx(-rx) with rx = pi/2 turns +Z to +Y */
    instance->rotation[0] = z_up ? (float)M_PI_2 : 0.0f;
    if (!instance->model_path || !instance->resolved_path)
        return em_error_set(err, EM_EXIT_INPUT, path, 0, 0, "out of memory");
    return 0;
}

static int add_lights(em_scene *scene, const em_light_def *lights, int count)
{
    em_light_def *grown = realloc(scene->lights, sizeof *grown * (size_t)(scene->light_count + count));
    if (!grown)
        return -1;
    memcpy(grown + scene->light_count, lights, sizeof *grown * (size_t)count);
    scene->lights = grown;
    scene->light_count += count;
    return 0;
}

/* Centres the model's bounding sphere on the origin; returns its radius. */
static float centre_model(em_scene *scene, const em_assets *assets)
{
    const em_model *model = &assets->models[0];
    em_instance_def *instance = &scene->instances[0];
    mat4 matrix;
    float center[3], radius;
    em_model_matrix(instance->rotation, (float[3]){0, 0, 0}, 1.0f, matrix);
    em_transform_sphere(matrix, model->bounds_center, model->bounds_radius, center, &radius);
    for (int a = 0; a < 3; a++)
        instance->position[a] = -center[a];
    return radius > 0 ? radius : 1.0f;
}

/* Key, fill and rim lights around a model of radius r at the origin. Their colours
 * make up for the attenuation at their distance, so a model looks the same at any
 * size. */
static int add_light_rig(em_scene *scene, float r, const em_render_options *options)
{
    static const struct {
        float direction[3];
        float intensity;
    } rig[3] = {
        {{1.0f, 1.2f, 1.6f}, 0.9f},    /* key: front right, above */
        {{-1.6f, 0.4f, 1.0f}, 0.35f},  /* fill: front left, low */
        {{-0.6f, 1.4f, -1.8f}, 0.6f},  /* rim: behind, above */
    };
    em_light_def lights[3];
    for (int i = 0; i < 3; i++) {
        float length = sqrtf(rig[i].direction[0] * rig[i].direction[0] +
                             rig[i].direction[1] * rig[i].direction[1] +
                             rig[i].direction[2] * rig[i].direction[2]);
        float distance = 3.0f * r;
        const float *k = options->frame.attenuation;
        float compensation = k[0] + k[1] * distance + k[2] * distance * distance;
        for (int a = 0; a < 3; a++) {
            lights[i].position[a] = rig[i].direction[a] / length * distance;
            lights[i].color[a] = rig[i].intensity * compensation;
        }
        lights[i].line = 0;
    }
    return add_lights(scene, lights, 3);
}

/* ---------------------------------------------------------------- loading */

static int load_camera_file(const em_world_desc *r, em_world *job, em_error *err)
{
    if (em_scene_load(r->camera_path, &job->camera_scene, err))
        return -1;
    if (!job->camera_scene.camera_anim.present && !job->camera_scene.camera.has_position)
        return em_error_set(err, EM_EXIT_INPUT, r->camera_path, 0, 0,
                            "no [camera_animation] line and no [camera] position: nothing to "
                            "take the camera from");
    return 0;
}

static int load_inputs(const em_world_desc *r, em_world *job, em_error *err)
{
    bool known_extension = em_is_model_file(r->input_path);
    job->model_only = known_extension || !em_looks_like_scene(r->input_path);
    if (!job->model_only)
        return em_load_scene_and_assets(r->input_path, r->asset_roots, r->asset_root_count,
                                        &job->scene, &job->assets, err);
    if (model_scene(r->input_path, r->z_up, &job->scene, err))
        return -1;
    if (em_assets_load(&job->scene, &job->assets, err) == 0)
        return 0;
    if (!known_extension)
        em_model_not_a_scene(r->input_path, err);
    return -1;
}

/* The command line's camera and lights go over the scene's. */
static int apply_camera_and_lights(const em_world_desc *r, em_world *job, em_error *err)
{
    em_camera_def *fixed = &job->camera.fixed;
    if (r->has_camera_position || r->has_look_at)
        job->camera.anim.present = false;
    if (r->has_camera_position) {
        fixed->has_position = true;
        memcpy(fixed->position, r->camera_position, sizeof fixed->position);
    }
    if (r->has_look_at) {
        fixed->has_look_at = true;
        memcpy(fixed->look_at, r->look_at, sizeof fixed->look_at);
    }
    if (r->light_count && add_lights(&job->scene, r->lights, r->light_count))
        return em_error_set(err, EM_EXIT_INPUT, NULL, 0, 0, "out of memory for lights");
    return 0;
}

void em_world_describe_model(const em_world *world, FILE *out)
{
    em_model_describe(&world->assets, out);
}

void em_world_default_options(const em_world *world, em_render_options *options)
{
    em_render_options_defaults(options);
    em_render_options_apply_camera(options, &world->scene);
    if (world->model_only) {
        /* the original's 5 units suit its scenes; a lone model of any size needs its own */
        float radius = world->model_radius;
        options->frame.ssao_radius = 0.15f * radius;
        options->frame.ao_method = EM_AO_GTAO; /* closer to ray-traced AO (issue 13) */
        /* a quarter of GTAO's cost for a small error (bench/README.md, issue 13) */
        options->frame.ao_resolution = EM_AO_HALF;
        options->frame.far_plane = fmaxf(options->frame.far_plane, 20.0f * radius);
        options->frame.near_plane = fminf(options->frame.near_plane, 0.01f * radius);
        /* the light rig's highlights go past 1: a lone model is not clipped (scenes
         * keep the original's clamp); --tonemap still decides */
        options->frame.tonemap = EM_TONEMAP_ACES;
    }
}

/* ---------------------------------------------------------------- orbit */

/* A loop of evenly spaced points around the bounding sphere, at the distance that
 * frames it, timed so that `frames` frames make `turns` laps. */
static void build_orbit(const em_world_desc *r, em_world *job)
{
    float turns = r->orbit_turns > 0 ? r->orbit_turns : 1.0f;
    const em_frame_state *state = &job->state;
    float half_fov = glm_rad(job->options.frame.fov_degrees) * 0.5f;
    float aspect = (float)job->options.renderer.width / (float)job->options.renderer.height;
    float half_fov_x = atanf(tanf(half_fov) * aspect);
    float distance = state->scene_radius / sinf(fminf(half_fov, half_fov_x)) * 1.05f;
    float elevation = glm_rad(r->orbit_elevation_degrees);
    for (int i = 0; i < EM_ORBIT_POINTS; i++) {
        /* index i sits at angle (i - 1): the loop's time 0 is at its second point */
        float angle = 2.0f * (float)M_PI * (float)(i - 1) / EM_ORBIT_POINTS;
        job->orbit_points[i][0] = state->scene_center[0] + distance * cosf(elevation) * sinf(angle);
        job->orbit_points[i][1] = state->scene_center[1] + distance * sinf(elevation);
        job->orbit_points[i][2] = state->scene_center[2] + distance * cosf(elevation) * cosf(angle);
    }
    job->orbit = (em_path){.points = job->orbit_points, .point_count = EM_ORBIT_POINTS,
                           .period = (float)(r->orbit_frames * job->options.frame.time_step / turns),
                           .line = 0};
    job->camera.paths = &job->orbit;
    job->camera.path_count = 1;
    job->camera.anim = (em_camera_anim){true, 0, 0.0f, -1, 0.0f, 0};
    if (!r->has_look_at) {
        job->camera.fixed.has_look_at = true;
        memcpy(job->camera.fixed.look_at, state->scene_center, sizeof job->camera.fixed.look_at);
    }
}


static int time_paths(const em_world_desc *r, em_world *job, em_error *err)
{
    if (em_paths_prepare(job->scene.paths, job->scene.path_count, &r->path_options, err) ||
        em_paths_prepare(job->camera_scene.paths, job->camera_scene.path_count,
                         &r->path_options, err))
        return -1;
    return 0;
}

/* ---------------------------------------------------------------- the world */

/* The parse stage: the whole load but the assets' import (and the wait for their
 * decoders); the assets' stages come along. */
static void note_parse(em_world *world, double start, double end)
{
    const em_stage_times *assets = &world->assets.stages;
    double imported = assets->measured[EM_STAGE_IMPORT] ? assets->seconds[EM_STAGE_IMPORT] : 0;
    em_stage_add(&world->stages, EM_STAGE_PARSE, start,
                 end - imported - world->assets.decode_wait_seconds);
    em_stage_merge(&world->stages, assets);
}

int em_world_load(const em_world_desc *desc, em_world **out, em_error *err)
{
    *out = NULL;
    em_world *world = calloc(1, sizeof *world);
    if (!world)
        return em_error_set(err, EM_EXIT_INPUT, desc->input_path, 0, 0, "out of memory");
    world->desc = *desc;
    em_warn_silence(desc->quiet);
    double start = em_wall_seconds();
    if (load_inputs(&world->desc, world, err) ||
        (desc->camera_path && load_camera_file(&world->desc, world, err))) {
        em_world_destroy(world);
        return -1;
    }
    note_parse(world, start, em_wall_seconds());
    world->model_radius = world->model_only ? centre_model(&world->scene, &world->assets) : 1.0f;
    *out = world;
    return 0;
}

const em_scene *em_world_scene(const em_world *world)
{
    return &world->scene;
}

bool em_world_is_model(const em_world *world)
{
    return world->model_only;
}

int em_world_prepare(em_world *world, const em_render_options *options, em_error *err)
{
    const em_world_desc *r = &world->desc;
    world->options = *options;
    world->options.renderer = em_renderer_desc_resolve(&options->renderer);
    if (world->model_only && r->light_count == 0 &&
        add_light_rig(&world->scene, world->model_radius, &world->options))
        return em_error_set(err, EM_EXIT_INPUT, NULL, 0, 0, "out of memory for lights");
    em_camera_source_from_scene(&world->scene, &world->camera);
    if (r->camera_path)
        em_camera_source_from_scene(&world->camera_scene, &world->camera);
    if (apply_camera_and_lights(r, world, err) || time_paths(r, world, err))
        return -1;
    if (em_frame_state_init(&world->state, &world->scene, &world->assets, err))
        return -1;
    world->prepared = true;
    if (r->orbit_frames > 0)
        build_orbit(r, world);
    return 0;
}

void em_world_evaluate(em_world *world, long frame, em_frame_info *info)
{
    em_frame_evaluate(&world->state, &world->scene, &world->assets, &world->camera,
                      &world->options, frame);
    if (!info)
        return;
    const em_frame_state *s = &world->state;
    *info = (em_frame_info){.frame = frame, .time = s->time,
                            .meshes_drawn = s->lit_draw_count + s->flat_draw_count,
                            .meshes_culled = s->culled_count,
                            .triangles_drawn = s->triangles_drawn,
                            .lights_shaded = s->light_count};
    memcpy(info->camera_position, s->camera.position, sizeof info->camera_position);
    memcpy(info->camera_target, s->camera.target, sizeof info->camera_target);
}

void em_world_summarise(const em_world *world, em_world_summary *out)
{
    const em_scene *scene = &world->scene;
    const em_assets *assets = &world->assets;
    memset(out, 0, sizeof *out);
    out->model_count = assets->model_count;
    out->instance_count = scene->instance_count;
    for (int i = 0; i < scene->instance_count; i++) {
        const em_model *model = &assets->models[assets->instance_model[i]];
        out->meshes += model->mesh_count;
        out->triangles += model->triangle_count;
        out->flat_instance_count += scene->instances[i].flat;
    }
    out->image_count = assets->image_count;
    out->light_count = em_scene_light_count(scene);
    out->attached_light_count = out->light_count - scene->light_count;
    memcpy(out->bounds_center, world->state.scene_center, sizeof out->bounds_center);
    out->bounds_radius = world->state.scene_radius;
}

void em_world_model(const em_world *world, int index, em_model_summary *out)
{
    const em_model *model = &world->assets.models[index];
    int users = 0;
    for (int i = 0; i < world->scene.instance_count; i++)
        users += world->assets.instance_model[i] == index;
    *out = (em_model_summary){model->path, model->mesh_count, model->material_count, users,
                              model->triangle_count};
}

void em_world_destroy(em_world *world)
{
    if (!world)
        return;
    em_frame_state_free(&world->state);
    em_paths_release(world->scene.paths, world->scene.path_count);
    em_paths_release(world->camera_scene.paths, world->camera_scene.path_count);
    em_assets_free(&world->assets);
    em_scene_free(&world->camera_scene);
    em_scene_free(&world->scene);
    free(world);
}
