/* load: the steps every subcommand takes before any GL work: parse the scene, resolve
 * its model paths, import the models and textures. */
#ifndef EM_LOAD_H
#define EM_LOAD_H

#include "assets.h"
#include "scene.h"

typedef struct {
    const char *asset_roots[64];
    int asset_root_count;
} em_load_options;

/* Returns 0, or the exit code after printing the error. On failure nothing needs
 * freeing. */
int em_load_scene_and_assets(const char *scene_path, const em_load_options *options,
                             em_scene *scene, em_assets *assets);

#endif
