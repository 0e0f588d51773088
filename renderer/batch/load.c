/* load: scene, paths and assets. */
#include "load.h"

#include <string.h>

int em_load_scene_and_assets(const char *scene_path, const char *const *asset_roots,
                             int asset_root_count, em_scene *scene, em_assets *assets,
                             em_error *err)
{
    memset(assets, 0, sizeof *assets);
    if (em_scene_load(scene_path, scene, err) ||
        em_scene_resolve_paths(scene, asset_roots, asset_root_count, err)) {
        em_scene_free(scene);
        return -1;
    }
    if (em_assets_load(scene, assets, err)) {
        em_assets_free(assets);
        em_scene_free(scene);
        return -1;
    }
    return 0;
}
