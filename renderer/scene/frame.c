/* frame: per-frame placement of instances, lights and camera, and culling. */
#include "frame.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "anim.h"

int em_scene_light_count(const em_scene *scene)
{
    int count = scene->light_count;
    for (int i = 0; i < scene->instance_count; i++)
        count += scene->instances[i].light_count;
    return count;
}

static int total_mesh_count(const em_scene *scene, const em_assets *assets)
{
    int count = 0;
    for (int i = 0; i < scene->instance_count; i++)
        count += assets->models[assets->instance_model[i]].mesh_count;
    return count;
}

static void instance_matrix(const em_scene *scene, const em_instance_def *instance,
                            double time, mat4 out)
{
    float position[3];
    memcpy(position, instance->position, sizeof position);
    if (instance->anim_id >= 0)
        em_path_evaluate(&scene->paths[instance->anim_id], instance->anim_start + time, position);
    em_model_matrix(instance->rotation, position, instance->scale, out);
}

/* Grows sphere (center, radius) just enough to hold another sphere. */
static void sphere_union(float center[3], float *radius, const float other[3], float other_radius)
{
    float offset[3], distance = 0;
    for (int a = 0; a < 3; a++) {
        offset[a] = other[a] - center[a];
        distance += offset[a] * offset[a];
    }
    distance = sqrtf(distance);
    if (distance + other_radius <= *radius)
        return;
    if (distance + *radius <= other_radius) {
        memcpy(center, other, sizeof(float) * 3);
        *radius = other_radius;
        return;
    }
    float grown = 0.5f * (distance + *radius + other_radius);
    for (int a = 0; a < 3; a++)
        center[a] += offset[a] / distance * (grown - *radius);
    *radius = grown;
}

/* The sphere around every instance at time 0: frames the automatic camera. */
static void scene_bounds(em_frame_state *state, const em_scene *scene, const em_assets *assets)
{
    int used = 0;
    for (int i = 0; i < scene->instance_count; i++) {
        const em_model *model = &assets->models[assets->instance_model[i]];
        if (model->mesh_count == 0)
            continue;
        mat4 matrix;
        float center[3], radius;
        instance_matrix(scene, &scene->instances[i], 0.0, matrix);
        em_transform_sphere(matrix, model->bounds_center, model->bounds_radius, center, &radius);
        if (used++ == 0) {
            memcpy(state->scene_center, center, sizeof center);
            state->scene_radius = radius;
        } else {
            sphere_union(state->scene_center, &state->scene_radius, center, radius);
        }
    }
    if (!used) {
        memset(state->scene_center, 0, sizeof state->scene_center);
        state->scene_radius = 1.0f;
    }
    state->scene_radius = fmaxf(state->scene_radius, 1e-3f);
}

int em_frame_state_init(em_frame_state *state, const em_scene *scene, const em_assets *assets,
                        em_error *err)
{
    memset(state, 0, sizeof *state);
    int instances = scene->instance_count, lights = em_scene_light_count(scene);
    int meshes = total_mesh_count(scene, assets);
    state->instance_matrices = malloc(sizeof(mat4) * (size_t)(instances ? instances : 1));
    state->lights = malloc(sizeof(em_light) * (size_t)(lights ? lights : 1));
    state->lit_draws = malloc(sizeof(em_draw_item) * (size_t)(meshes ? meshes : 1));
    state->flat_draws = malloc(sizeof(em_draw_item) * (size_t)(meshes ? meshes : 1));
    state->next_instance_matrices = malloc(sizeof(mat4) * (size_t)(instances ? instances : 1));
    if (!state->instance_matrices || !state->lights || !state->lit_draws || !state->flat_draws ||
        !state->next_instance_matrices) {
        em_frame_state_free(state);
        return em_error_set(err, EM_EXIT_INPUT, scene->file_path, 0, 0,
                            "out of memory for %d instances and %d lights", instances, lights);
    }
    scene_bounds(state, scene, assets);
    if (em_id_table_build(&state->ids, scene, assets, err)) {
        em_frame_state_free(state);
        return -1;
    }
    return 0;
}

void em_frame_state_free(em_frame_state *state)
{
    free(state->instance_matrices);
    free(state->lights);
    free(state->lit_draws);
    free(state->flat_draws);
    free(state->next_instance_matrices);
    em_id_table_free(&state->ids);
    memset(state, 0, sizeof *state);
}

void em_camera_source_from_scene(const em_scene *scene, em_camera_source *source)
{
    source->paths = scene->paths;
    source->path_count = scene->path_count;
    source->anim = scene->camera_anim;
    source->fixed = scene->camera;
}

float em_light_radius(const float color[3], const float attenuation[3], float cutoff)
{
    float brightest = fmaxf(color[0], fmaxf(color[1], color[2]));
    /* diffuse + specular of a white surface reach at most 2 * colour * attenuation */
    double needed = 2.0 * brightest / cutoff; /* c + l d + q d^2 beyond which */
    double c = attenuation[0], l = attenuation[1], q = attenuation[2];
    if (needed <= c)
        return 0.0f;
    if (q > 0)
        return (float)((-l + sqrt(l * l + 4.0 * q * (needed - c))) / (2.0 * q));
    return l > 0 ? (float)((needed - c) / l) : INFINITY;
}

static void set_light(em_light *light, const float position[3], const float color[3],
                      const em_render_options *options)
{
    float radius = em_light_radius(color, options->frame.attenuation, options->frame.light_cutoff);
    *light = (em_light){{position[0], position[1], position[2], radius},
                        {color[0], color[1], color[2], 1.0f}};
}

/* A light whose sphere of influence misses the view frustum lights nothing visible:
 * dropping it changes no pixel. The order of the others is kept, and with it the order
 * in which the shader adds them up, so frames stay byte-identical to --no-cull. */
static void keep_lights_in_view(em_frame_state *state)
{
    int kept = 0;
    for (int i = 0; i < state->light_count; i++)
        if (em_frustum_sphere_visible(&state->camera, state->lights[i].position,
                                      state->lights[i].position[3]))
            state->lights[kept++] = state->lights[i];
    state->light_count = kept;
}

static void place_lights(em_frame_state *state, const em_scene *scene,
                         const em_render_options *options)
{
    int count = 0;
    for (int i = 0; i < scene->light_count; i++)
        set_light(&state->lights[count++], scene->lights[i].position, scene->lights[i].color,
                  options);
    for (int i = 0; i < scene->instance_count; i++) {
        const em_instance_def *instance = &scene->instances[i];
        for (int l = 0; l < instance->light_count; l++) {
            const em_light_def *def = &instance->lights[l];
            vec4 offset = {def->position[0], def->position[1], def->position[2], 1.0f};
            vec4 world;
            glm_mat4_mulv(state->instance_matrices[i], offset, world);
            set_light(&state->lights[count++], world, def->color, options);
        }
    }
    /* --lights N: an explicit request (benchmarks, sweeps), never a silent cap */
    state->light_count = options->frame.light_limit >= 0 && options->frame.light_limit < count
                             ? options->frame.light_limit : count;
    if (options->frame.cull)
        keep_lights_in_view(state);
}

/* Automatic framing: the whole bounding sphere fits the vertical field of view, seen from
 * the front and a little above. */
static void auto_camera_position(const em_frame_state *state, float fov_degrees, float out[3])
{
    float half_fov = glm_rad(fov_degrees) * 0.5f;
    float distance = state->scene_radius / sinf(half_fov) * 1.05f;
    vec3 direction = {0.0f, 0.35f, 1.0f};
    glm_vec3_normalize(direction);
    for (int a = 0; a < 3; a++)
        out[a] = state->scene_center[a] + direction[a] * distance;
}

static void camera_points(const em_frame_state *state, const em_camera_source *source,
                          const em_render_options *options, float position[3], float target[3])
{
    const em_camera_anim *anim = &source->anim;
    double move_time, look_time;
    em_camera_path_times(anim, state->time, &move_time, &look_time);
    bool moves = anim->present && anim->move_path >= 0;
    bool looks = anim->present && anim->look_path >= 0;
    if (moves)
        em_path_evaluate(&source->paths[anim->move_path], move_time, position);
    else if (source->fixed.has_position)
        memcpy(position, source->fixed.position, sizeof(float) * 3);
    else
        auto_camera_position(state, options->frame.fov_degrees, position);
    if (looks)
        em_path_evaluate(&source->paths[anim->look_path], look_time, target);
    else if (source->fixed.has_look_at)
        memcpy(target, source->fixed.look_at, sizeof(float) * 3);
    else
        memcpy(target, state->scene_center, sizeof(float) * 3);
}

static void place_camera(em_frame_state *state, const em_camera_source *source,
                         const em_render_options *options)
{
    em_camera_params params = {.fov_y_degrees = options->frame.fov_degrees,
                               .near_plane = options->frame.near_plane,
                               .far_plane = options->frame.far_plane,
                               .aspect = (float)options->renderer.width / (float)options->renderer.height};
    camera_points(state, source, options, params.position, params.target);
    em_camera_build(&params, &state->camera);
}

/* How near a mesh is, to draw near ones first: the distance to its bounding sphere, or
 * for a sphere around the camera (a mesh spanning the view: a building's walls and
 * floor, most of which lies far off) to its centre. Measured, geometry pass: the Sponza
 * turntable (outside) 0.84 of its time in file order either way; bench/sponza.txt (inside
 * the atrium) 0.65-0.75 of the time by the sphere's near side alone, which put those
 * meshes first. */
static float draw_distance(const float center[3], float radius, const float camera[3])
{
    float distance = glm_vec3_distance((float *)center, (float *)camera);
    return distance > radius ? distance - radius : distance;
}

/* Nearest first, then in scene order: drawn front to back, a mesh's hidden fragments
 * fail the depth test before they are shaded. */
static int nearest_first(const void *a, const void *b)
{
    const em_draw_item *x = a, *y = b;
    if (x->nearest != y->nearest)
        return x->nearest < y->nearest ? -1 : 1;
    if (x->instance != y->instance)
        return x->instance < y->instance ? -1 : 1;
    return (x->mesh > y->mesh) - (x->mesh < y->mesh);
}

static void cull_meshes(em_frame_state *state, const em_scene *scene, const em_assets *assets,
                        bool cull)
{
    state->lit_draw_count = state->flat_draw_count = state->culled_count = 0;
    state->triangles_drawn = 0;
    for (int i = 0; i < scene->instance_count; i++) {
        const em_model *model = &assets->models[assets->instance_model[i]];
        for (int m = 0; m < model->mesh_count; m++) {
            float center[3], radius;
            em_transform_sphere(state->instance_matrices[i], model->meshes[m].bounds_center,
                                model->meshes[m].bounds_radius, center, &radius);
            if (cull && !em_frustum_sphere_visible(&state->camera, center, radius)) {
                state->culled_count++;
                continue;
            }
            em_draw_item item = {i, m, draw_distance(center, radius, state->camera.position)};
            state->triangles_drawn += model->meshes[m].index_count / 3;
            if (scene->instances[i].flat)
                state->flat_draws[state->flat_draw_count++] = item;
            else
                state->lit_draws[state->lit_draw_count++] = item;
        }
    }
    qsort(state->lit_draws, (size_t)state->lit_draw_count, sizeof *state->lit_draws,
          nearest_first);
}

void em_frame_evaluate(em_frame_state *state, const em_scene *scene, const em_assets *assets,
                       const em_camera_source *camera_source,
                       const em_render_options *options, long frame)
{
    /* the next frame first: the camera it places is then replaced by this frame's */
    state->time = (double)(frame + 1) * options->frame.time_step;
    for (int i = 0; i < scene->instance_count; i++)
        instance_matrix(scene, &scene->instances[i], state->time, state->next_instance_matrices[i]);
    place_camera(state, camera_source, options);
    glm_mat4_copy(state->camera.view_projection, state->next_view_projection);
    state->time = (double)frame * options->frame.time_step;
    for (int i = 0; i < scene->instance_count; i++)
        instance_matrix(scene, &scene->instances[i], state->time, state->instance_matrices[i]);
    place_camera(state, camera_source, options);
    place_lights(state, scene, options);
    cull_meshes(state, scene, assets, options->frame.cull);
}
