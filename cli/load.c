/* load: scene, paths and assets, with errors printed once. */
#include "load.h"

#include <string.h>

int em_load_scene_and_assets(const char *scene_path, const em_load_options *options,
                             em_scene *scene, em_assets *assets)
{
    em_error err = {0};
    memset(assets, 0, sizeof *assets);
    if (em_scene_load(scene_path, scene, &err) ||
        em_scene_resolve_paths(scene, options->asset_roots, options->asset_root_count, &err)) {
        em_error_print(&err);
        em_scene_free(scene);
        return err.exit_code;
    }
    if (em_assets_load(scene, assets, &err)) {
        em_error_print(&err);
        em_assets_free(assets);
        em_scene_free(scene);
        return err.exit_code;
    }
    return 0;
}
