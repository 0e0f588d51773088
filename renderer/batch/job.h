/* job: the world of emerald.h (em_world): everything a render (or a path dump) needs
 * before the GL context: the scene (read from a scene file, or made around a single
 * model file with a light rig), the assets, the render options of the render, the
 * camera (scene paths, a --camera-path file, an --orbit, or fixed), the path timing
 * and the per-frame state. */
#ifndef EM_JOB_H
#define EM_JOB_H

#include "assets.h"
#include "emerald.h"
#include "frame.h"
#include "scene.h"

#define EM_ORBIT_POINTS 16

struct em_world {
    em_world_desc desc;
    em_scene scene;
    em_scene camera_scene; /* --camera-path FILE; empty otherwise */
    em_assets assets;
    bool model_only;       /* the input was a model file, not a scene */
    float model_radius;    /* a lone model's bounding radius (1 for scenes) */
    em_camera_source camera;
    em_path orbit;
    float orbit_points[EM_ORBIT_POINTS][3];
    em_render_options options; /* fixed by em_world_prepare */
    em_frame_state state;
    bool prepared;
    em_stage_times stages; /* parse, import, decode (em_world_load) */
};

#endif
