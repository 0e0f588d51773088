/* frame: what one frame shows, computed on the CPU from (scene, frame index, options):
 * model matrices of every instance (paths applied), world positions of every light (free
 * and attached), the camera, and which meshes survive frustum culling. No GL here, so
 * the same state drives every pass and can be tested without a context. */
#ifndef EM_FRAME_H
#define EM_FRAME_H

#include <cglm/cglm.h>
#include <stdbool.h>

#include "assets.h"
#include "camera.h"
#include "error.h"
#include "ids.h"
#include "options.h"
#include "scene.h"

typedef struct {
    float position[4]; /* world xyz; w: the radius of influence */
    float color[4];
} em_light;

/* The distance at which a light of this colour adds less than `cutoff` (linear) to any
 * pixel under the attenuation 1 / (c + l d + q d^2) (infinite when it never does).
 * Lights are cut off there, so that the tiled lighting pass can skip them where they
 * cannot reach. */
float em_light_radius(const float color[3], const float attenuation[3], float cutoff);

/* Where the camera comes from: a scene's (or --camera-path file's) paths and
 * [camera_animation], and a static [camera] fallback. */
typedef struct {
    const em_path *paths;
    int path_count;
    em_camera_anim anim;
    em_camera_def fixed;
} em_camera_source;

typedef struct {
    int instance;
    int mesh;
    float nearest; /* how near the camera: frame.c, draw_distance */
} em_draw_item;

typedef struct {
    double time;          /* scene time: frame * time_step */
    em_camera camera;
    mat4 *instance_matrices;
    em_light *lights;
    int light_count; /* the lights that reach the view (all of them with --no-cull) */
    em_draw_item *lit_draws;  /* visible meshes of [models] instances, nearest first */
    int lit_draw_count;
    em_draw_item *flat_draws; /* visible meshes of [flat] instances */
    int flat_draw_count;
    int culled_count;
    long triangles_drawn; /* of the visible meshes */
    float scene_center[3]; /* bounding sphere of all instances at time 0 */
    float scene_radius;
    /* the next frame (time + time_step), for motion vectors: where each instance and the
     * camera will be */
    mat4 *next_instance_matrices;
    mat4 next_view_projection;
    em_id_table ids; /* the numbers of the id AOVs */
} em_frame_state;

/* Allocates everything a frame needs once, so that rendering allocates nothing. */
int em_frame_state_init(em_frame_state *state, const em_scene *scene, const em_assets *assets,
                        em_error *err);
void em_frame_state_free(em_frame_state *state);

/* Total number of point lights in a scene: free ones plus those attached to instances. */
int em_scene_light_count(const em_scene *scene);

/* Fills state for frame index `frame`. */
void em_frame_evaluate(em_frame_state *state, const em_scene *scene, const em_assets *assets,
                       const em_camera_source *camera_source,
                       const em_render_options *options, long frame);

/* The camera source a scene gives by itself. */
void em_camera_source_from_scene(const em_scene *scene, em_camera_source *source);

#endif
