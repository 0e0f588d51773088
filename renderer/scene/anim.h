/* anim: evaluation of the scene's closed Catmull-Rom paths, and the camera position and
 * target they drive (SCENE-FORMAT.md, "[animations]" and "[camera_animation]").
 *
 * By default a path is the original's uniform Catmull-Rom loop, each segment taking
 * period / N of path time. em_paths_prepare can make it centripetal (alpha 0.5, no cusps
 * or self-intersections within a segment) or chordal (alpha 1), evaluated with the
 * Barry-Goldman pyramid, and can re-time it by arc length so that it is travelled at
 * constant speed. */
#ifndef EM_ANIM_H
#define EM_ANIM_H

#include <stdbool.h>

#include "emerald.h"
#include "error.h"
#include "scene.h"

/* Position on the closed loop at path time t (any real t; wraps by the period). */
void em_path_evaluate(const em_path *path, double t, float out[3]);

/* Sets how paths are parameterised and timed; builds the arc-length tables of constant
 * speed (freed by em_paths_release). Errors: out of memory (EM_EXIT_INPUT). */
int em_paths_prepare(em_path *paths, int count, const em_path_options *options, em_error *err);
void em_paths_release(em_path *paths, int count);

/* The original's guard: when position and target follow the same path and their times
 * are closer than this, the target time is pushed this far ahead. */
#define EM_CAMERA_LOOK_AHEAD 2.0

/* Path times of the camera at a given scene time, with the too-close guard applied. */
void em_camera_path_times(const em_camera_anim *anim, double time, double *move_time,
                          double *look_time);

#endif
