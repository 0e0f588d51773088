/* load: the steps every scene takes before any GL work: parse the scene, resolve its
 * model paths, import the models and textures. */
#ifndef EM_LOAD_H
#define EM_LOAD_H

#include "assets.h"
#include "scene.h"

/* Returns 0, or -1 with err filled; on failure nothing needs freeing. */
int em_load_scene_and_assets(const char *scene_path, const char *const *asset_roots,
                             int asset_root_count, em_scene *scene, em_assets *assets,
                             em_error *err);

#endif
