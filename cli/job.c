/* job: preparing a render from the command line, before any GL work. */
#include "job.h"

#include <assimp/cimport.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

#include "anim.h"
#include "args.h"
#include "camera.h"
#include "load.h"

/* A model file rather than a scene: an extension Assimp imports (scene files are text
 * files of any other name, .txt by custom). */
static bool is_model_file(const char *path)
{
    const char *dot = strrchr(path, '.');
    const char *slash = strrchr(path, '/');
    if (!dot || (slash && dot < slash) || strcasecmp(dot, ".txt") == 0)
        return false;
    return aiIsExtensionSupported(dot) == AI_TRUE;
}


/* A scene of one static instance of the model, at the origin for now. */
static int model_scene(const char *path, bool z_up, em_scene *scene)
{
    memset(scene, 0, sizeof *scene);
    if (access(path, R_OK) != 0) {
        fprintf(stderr, "emerald: error: %s: cannot read the model file\n", path);
        return EM_EXIT_INPUT;
    }
    scene->file_path = strdup(path);
    scene->folder = strdup(".");
    scene->instances = calloc(1, sizeof *scene->instances);
    if (!scene->file_path || !scene->folder || !scene->instances) {
        em_scene_free(scene);
        fprintf(stderr, "emerald: error: out of memory\n");
        return EM_EXIT_INPUT;
    }
    scene->instance_count = 1;
    em_instance_def *instance = scene->instances;
    instance->model_path = strdup(path);
    instance->resolved_path = strdup(path);
    instance->scale = 1.0f;
    instance->anim_id = -1;
    /* Rx(-rx) with rx = pi/2 turns +Z to +Y */
    instance->rotation[0] = z_up ? (float)M_PI_2 : 0.0f;
    return instance->model_path && instance->resolved_path ? 0 : EM_EXIT_INPUT;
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
        const float *k = options->attenuation;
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

static int load_camera_file(const em_render_request *r, em_job *job)
{
    em_error err = {0};
    if (em_scene_load(r->camera_path, &job->camera_scene, &err)) {
        em_error_print(&err);
        return err.exit_code;
    }
    if (!job->camera_scene.camera_anim.present && !job->camera_scene.camera.has_position) {
        fprintf(stderr, "emerald: error: %s: no [camera_animation] line and no [camera] "
                        "position: nothing to take the camera from\n", r->camera_path);
        return EM_EXIT_INPUT;
    }
    em_camera_source_from_scene(&job->camera_scene, &job->camera);
    return 0;
}

static int load_inputs(const em_render_request *r, em_job *job)
{
    job->model_only = is_model_file(r->scene_path);
    if (!job->model_only)
        return em_load_scene_and_assets(r->scene_path, &r->load, &job->scene, &job->assets);
    int status = model_scene(r->scene_path, r->z_up, &job->scene);
    if (status)
        return status;
    em_error err = {0};
    if (em_assets_load(&job->scene, &job->assets, &err)) {
        em_error_print(&err);
        return err.exit_code;
    }
    return 0;
}

/* The command line's camera and lights go over the scene's. */
static int apply_camera_and_lights(const em_render_request *r, em_job *job)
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
    if (r->light_count && add_lights(&job->scene, r->lights, r->light_count)) {
        fprintf(stderr, "emerald: error: out of memory for lights\n");
        return EM_EXIT_INPUT;
    }
    return 0;
}

static void choose_options(const em_render_request *r, em_job *job, float model_radius)
{
    em_render_options_defaults(&job->options);
    em_render_options_apply_scene(&job->options, &job->scene);
    if (job->model_only) {
        /* the original's 5 units suit its scenes; a lone model of any size needs its own */
        job->options.ssao_radius = 0.15f * model_radius;
        job->options.ao_method = EM_AO_GTAO; /* closer to ray-traced AO (issue 13) */
        job->options.far_plane = fmaxf(job->options.far_plane, 20.0f * model_radius);
        job->options.near_plane = fminf(job->options.near_plane, 0.01f * model_radius);
    }
    em_render_apply_settings(r, &job->options);
}

/* ---------------------------------------------------------------- orbit */

/* A loop of evenly spaced points around the bounding sphere, at the distance that
 * frames it, timed so that `frames` frames make `turns` laps. */
static void build_orbit(const em_render_request *r, em_job *job)
{
    const em_frame_state *state = &job->state;
    float half_fov = glm_rad(job->options.fov_degrees) * 0.5f;
    float aspect = (float)job->options.width / (float)job->options.height;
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
                           .period = (float)(r->orbit_frames * job->options.time_step / r->orbit_turns),
                           .line = 0};
    job->camera.paths = &job->orbit;
    job->camera.path_count = 1;
    job->camera.anim = (em_camera_anim){true, 0, 0.0f, -1, 0.0f, 0};
    if (!r->has_look_at) {
        job->camera.fixed.has_look_at = true;
        memcpy(job->camera.fixed.look_at, state->scene_center, sizeof job->camera.fixed.look_at);
    }
}

static int parse_frames(const em_render_request *r, em_job *job)
{
    char default_frames[32] = "0";
    if (r->orbit_frames > 0)
        snprintf(default_frames, sizeof default_frames, "0-%d", r->orbit_frames - 1);
    const char *spec = r->frames ? r->frames : default_frames;
    char message[256];
    if (em_frame_spec_parse(spec, &job->frames, message, sizeof message))
        return em_usage_error(r->command, "--frames %s: %s", spec, message);
    return em_render_check_output(r, job->frames.frame_count);
}

static int time_paths(const em_render_request *r, em_job *job)
{
    em_error err = {0};
    if (em_paths_prepare(job->scene.paths, job->scene.path_count, &r->path_options, &err) ||
        em_paths_prepare(job->camera_scene.paths, job->camera_scene.path_count, &r->path_options, &err)) {
        em_error_print(&err);
        return err.exit_code;
    }
    return 0;
}

static int prepare_steps(const em_render_request *r, em_job *job)
{
    int status = parse_frames(r, job);
    if (status == 0)
        status = load_inputs(r, job);
    if (status)
        return status;
    float model_radius = job->model_only ? centre_model(&job->scene, &job->assets) : 1.0f;
    choose_options(r, job, model_radius);
    if (job->model_only && r->light_count == 0 && add_light_rig(&job->scene, model_radius, &job->options)) {
        fprintf(stderr, "emerald: error: out of memory for lights\n");
        return EM_EXIT_INPUT;
    }
    em_camera_source_from_scene(&job->scene, &job->camera);
    if (r->camera_path && (status = load_camera_file(r, job)))
        return status;
    if ((status = apply_camera_and_lights(r, job)) || (status = time_paths(r, job)))
        return status;
    em_error err = {0};
    if (em_frame_state_init(&job->state, &job->scene, &job->assets, &err)) {
        em_error_print(&err);
        return err.exit_code;
    }
    if (r->orbit_frames > 0)
        build_orbit(r, job);
    return 0;
}

int em_job_prepare(const em_render_request *request, em_job *job)
{
    memset(job, 0, sizeof *job);
    em_warn_silence(request->quiet);
    int status = prepare_steps(request, job);
    if (status)
        em_job_free(job);
    return status;
}

void em_job_free(em_job *job)
{
    em_frame_state_free(&job->state);
    em_paths_release(job->scene.paths, job->scene.path_count);
    em_paths_release(job->camera_scene.paths, job->camera_scene.path_count);
    em_assets_free(&job->assets);
    em_scene_free(&job->camera_scene);
    em_scene_free(&job->scene);
    em_frame_spec_free(&job->frames);
    memset(job, 0, sizeof *job);
}
