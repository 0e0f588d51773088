/* anim: evaluation of the scene's closed uniform Catmull-Rom paths, and the camera
 * position/target they drive (SCENE-FORMAT.md, "[animations]" and "[camera_animation]"). */
#ifndef EM_ANIM_H
#define EM_ANIM_H

#include "scene.h"

/* Position on the closed loop at path time t (any real t; wraps by the period). */
void em_path_evaluate(const em_path *path, double t, float out[3]);

/* The original's guard: when position and target follow the same path and their times
 * are closer than this, the target time is pushed this far ahead. */
#define EM_CAMERA_LOOK_AHEAD 2.0

/* Path times of the camera at a given scene time, with the too-close guard applied. */
void em_camera_path_times(const em_camera_anim *anim, double time, double *move_time,
                          double *look_time);

#endif
