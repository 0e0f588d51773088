/* Frames as pure functions of (scene, frame, options): models on paths, lights attached to
 * models move with them, frame f sits at path time start + f * time_step, the camera
 * follows its paths (or [camera], or frames the bounding sphere), and frustum culling. */
#include <math.h>
#include <string.h>

#include "anim.h"
#include "frame.h"
#include "tap.h"

static const char SCENE[] =
    "[animations]\n"
    "0 0 0 | 10 0 0 | 10 0 10 | 0 0 10 | 8\n"
    "0 5 30 | 5 5 30 | 5 5 35 | 0 5 35 | 4\n"
    "[models]\n"
    "m.obj 0 1.5707963 0 | 0 0 0 | 2 | 0 1.0 | 1\n"
    "1 0 0 | 0.5 0.25 1\n"
    "m.obj 0 0 0 | 0 0 500 | 1 | -1 0 | 0\n"
    "[flat]\n"
    "m.obj 0 0 0 | 3 0 0 | 1 | -1 0 | 0\n"
    "[lights]\n"
    "7 8 9 | 1 1 1\n"
    "[camera_animation]\n"
    "1 0 | 0 0\n";

/* One model with one unit mesh: enough for placement and culling, no file needed. */
static void fake_assets(em_assets *assets, em_model *model, em_mesh *mesh, int instances,
                        int *instance_model)
{
    memset(mesh, 0, sizeof *mesh);
    mesh->bounds_radius = 1.0f;
    memset(model, 0, sizeof *model);
    model->meshes = mesh;
    model->mesh_count = 1;
    model->bounds_radius = 1.0f;
    memset(assets, 0, sizeof *assets);
    assets->models = model;
    assets->model_count = 1;
    assets->instance_model = instance_model;
    assets->instance_count = instances;
    for (int i = 0; i < instances; i++)
        instance_model[i] = 0;
}

static void test_paths_and_lights(const em_scene *scene, em_frame_state *state,
                                  const em_assets *assets, const em_render_options *options)
{
    em_camera_source camera;
    em_camera_source_from_scene(scene, &camera);
    em_frame_evaluate(state, scene, assets, &camera, options, 30);
    TAP_NEAR(state->time, 3.0, 1e-6, "frame 30 at time step 0.1 is scene time 3");
    float expected[3];
    em_path_evaluate(&scene->paths[0], 1.0 + 3.0, expected);
    float *translation = state->instance_matrices[0][3];
    TAP_OK(fabsf(translation[0] - expected[0]) < 1e-5 && fabsf(translation[2] - expected[2]) < 1e-5,
           "a model on path 0 from 1.0 is at path time 4.0 on frame 30");
    TAP_OK(state->light_count == 2, "free and attached lights are all there: %d", state->light_count);
    /* attached light 1 0 0 in model space: ry = pi/2 is Ry(-pi/2): +X -> +Z; scale 2 */
    const float *light = state->lights[1].position;
    TAP_OK(fabsf(light[0] - expected[0]) < 1e-4 && fabsf(light[2] - (expected[2] + 2)) < 1e-4,
           "the attached light moves with its model, rotated and scaled: (%g, %g, %g)", light[0],
           light[1], light[2]);
    TAP_NEAR(state->lights[0].position[1], 8, 1e-6, "a free light stays where the file puts it");

    double move, look;
    em_camera_path_times(&scene->camera_anim, 3.0, &move, &look);
    float eye[3];
    em_path_evaluate(&scene->paths[1], move, eye);
    TAP_OK(fabsf(state->camera.position[0] - eye[0]) < 1e-5 && fabsf(state->camera.position[2] - eye[2]) < 1e-5,
           "the camera is on its position path at the frame's time");
    TAP_OK(state->culled_count == 1 && state->lit_draw_count == 1 && state->flat_draw_count == 1,
           "the mesh far behind the camera is culled: %d culled, %d lit, %d flat", state->culled_count,
           state->lit_draw_count, state->flat_draw_count);
    em_render_options no_cull = *options;
    no_cull.frame.cull = false;
    em_frame_evaluate(state, scene, assets, &camera, &no_cull, 30);
    TAP_OK(state->culled_count == 0 && state->lit_draw_count == 2, "--no-cull draws every mesh");
}

static void test_automatic_camera(const em_scene *scene, em_frame_state *state,
                                  const em_assets *assets, const em_render_options *options)
{
    em_camera_source camera;
    em_camera_source_from_scene(scene, &camera);
    camera.anim.present = false;
    em_frame_evaluate(state, scene, assets, &camera, options, 0);
    /* every instance sphere must be inside the frustum */
    int inside = 1;
    for (int i = 0; i < scene->instance_count; i++) {
        float *center = state->instance_matrices[i][3];
        for (int p = 0; p < 6; p++) {
            const float *plane = state->camera.frustum_planes[p];
            float distance = plane[0] * center[0] + plane[1] * center[1] + plane[2] * center[2] + plane[3];
            inside &= distance >= 1.0f - 1e-3f;
        }
    }
    TAP_OK(inside, "without a camera path or [camera] the camera frames every instance");
    TAP_OK(state->culled_count == 0, "and nothing is culled");
    camera.fixed.has_position = camera.fixed.has_look_at = true;
    memcpy(camera.fixed.position, (float[]){1, 2, 3}, sizeof(float) * 3);
    memcpy(camera.fixed.look_at, (float[]){1, 2, 0}, sizeof(float) * 3);
    em_frame_evaluate(state, scene, assets, &camera, options, 0);
    TAP_OK(state->camera.position[2] == 3 && state->camera.view[2][2] > 0.99f,
           "a [camera] position and look_at are used as given");
}

/* Meshes are drawn nearest first: from z = 600 the second [models] instance (at z = 500,
 * radius 1) comes before the first (near the origin, scale 2); from inside its sphere,
 * by the distance to its centre. */
static void test_nearest_first(const em_scene *scene, em_frame_state *state,
                               const em_assets *assets, const em_render_options *options)
{
    em_camera_source camera;
    em_camera_source_from_scene(scene, &camera);
    camera.anim.present = false;
    camera.fixed.has_position = camera.fixed.has_look_at = true;
    memcpy(camera.fixed.position, (float[]){0, 0, 600}, sizeof(float) * 3);
    memcpy(camera.fixed.look_at, (float[]){0, 0, 0}, sizeof(float) * 3);
    em_render_options no_cull = *options;
    no_cull.frame.cull = false;
    em_frame_evaluate(state, scene, assets, &camera, &no_cull, 0);
    TAP_OK(state->lit_draw_count == 2 && state->lit_draws[0].instance == 1 &&
               state->lit_draws[1].instance == 0,
           "the nearer instance is drawn first (%d, then %d)", state->lit_draws[0].instance,
           state->lit_draws[1].instance);
    TAP_NEAR(state->lit_draws[0].nearest, 99.0, 1e-3, "its distance: to the near side of its sphere");
    memcpy(camera.fixed.position, (float[]){0, 0, 500.5f}, sizeof(float) * 3);
    em_frame_evaluate(state, scene, assets, &camera, &no_cull, 0);
    TAP_NEAR(state->lit_draws[0].nearest, 0.5, 1e-3,
             "a sphere around the camera: the distance to its centre (%g)",
             state->lit_draws[0].nearest);
}

int main(void)
{
    em_scene scene;
    em_error err = {0};
    int rc = em_scene_parse(SCENE, strlen(SCENE), "frame.txt", &scene, &err);
    TAP_OK(rc == 0, "the test scene parses: %s", rc ? err.message : "ok");
    if (rc)
        return tap_done();
    em_assets assets;
    em_model model;
    em_mesh mesh;
    int instance_model[3];
    fake_assets(&assets, &model, &mesh, scene.instance_count, instance_model);
    em_render_options options;
    em_render_options_defaults(&options);
    em_frame_state state;
    TAP_OK(em_frame_state_init(&state, &scene, &assets, &err) == 0, "frame state allocates once");
    test_paths_and_lights(&scene, &state, &assets, &options);
    test_automatic_camera(&scene, &state, &assets, &options);
    test_nearest_first(&scene, &state, &assets, &options);
    em_frame_state_free(&state);
    em_scene_free(&scene);
    return tap_done();
}
