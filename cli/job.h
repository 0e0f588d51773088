/* job: everything a render (or a path dump) needs before the GL context, prepared from
 * the command line: the scene (read from a scene file, or made around a single model
 * file with a light rig), the assets, the render options in their order of precedence
 * (defaults, the scene's sections, the command line), the camera (scene paths, a
 * --camera-path file, an --orbit, or fixed), the path timing, the frame list and the
 * per-frame state. */
#ifndef EM_JOB_H
#define EM_JOB_H

#include "assets.h"
#include "frame.h"
#include "framespec.h"
#include "options.h"
#include "render_args.h"
#include "scene.h"

#define EM_ORBIT_POINTS 16

typedef struct {
    em_scene scene;
    em_scene camera_scene; /* --camera-path FILE; empty otherwise */
    em_assets assets;
    bool model_only;       /* the input was a model file, not a scene */
    em_camera_source camera;
    em_path orbit;
    float orbit_points[EM_ORBIT_POINTS][3];
    em_render_options options;
    em_frame_spec frames;
    em_frame_state state;
} em_job;

/* Returns 0, or an exit status after printing the error; on failure nothing needs
 * freeing. */
int em_job_prepare(const em_render_request *request, em_job *job);
void em_job_free(em_job *job);

#endif
