/* fuzz_scene: libFuzzer target for the scene parser. The input is a scene file's bytes,
 * parsed as they are (not NUL-terminated, so a read past the end is an ASan report).
 * A parse that fails must say why with exit status 3; a scene that parses must hold what
 * the format promises (paths of >= 4 points with a period > 0, known animation ids,
 * scales > 0); its model paths are then resolved against a folder that does not exist.
 * Any broken rule aborts, which the fuzzer (and the replay test) reports. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>

#include "scene.h"

static void check_instances(const em_scene *scene)
{
    for (int i = 0; i < scene->instance_count; i++) {
        const em_instance_def *instance = &scene->instances[i];
        if (!instance->model_path || !(instance->scale > 0) ||
            instance->anim_id < -1 || instance->anim_id >= scene->path_count ||
            instance->light_count < 0 || (instance->light_count && !instance->lights))
            abort();
    }
}

static void check_scene(const em_scene *scene)
{
    for (int p = 0; p < scene->path_count; p++) {
        const em_path *path = &scene->paths[p];
        if (path->point_count < 4 || !(path->period > 0) || !isfinite(path->period))
            abort();
    }
    const em_camera_anim *anim = &scene->camera_anim;
    if (anim->present && (anim->move_path >= scene->path_count ||
                          anim->look_path >= scene->path_count))
        abort();
    check_instances(scene);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static const char *const roots[] = {"/nonexistent-emerald-fuzz/assets"};
    em_scene scene;
    em_error err = {0};
    if (em_scene_parse((const char *)data, size, "/nonexistent-emerald-fuzz/scene.txt", &scene,
                       &err) != 0) {
        if (err.exit_code != EM_EXIT_INPUT || err.message[0] == '\0')
            abort();
        return 0;
    }
    check_scene(&scene);
    em_error resolve_err = {0};
    if (em_scene_resolve_paths(&scene, roots, 1, &resolve_err) != 0 &&
        resolve_err.message[0] == '\0')
        abort();
    em_scene_free(&scene);
    return 0;
}
