/* options: the render options (emerald.h em_render_options) a world starts from: the
 * original engine's defaults, then the scene's [camera] projection. */
#ifndef EM_OPTIONS_H
#define EM_OPTIONS_H

#include "emerald.h"
#include "scene.h"

/* Takes the projection the scene's [camera] section sets (fov, near, far). */
void em_render_options_apply_camera(em_render_options *options, const em_scene *scene);

#endif
