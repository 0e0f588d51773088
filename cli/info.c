/* info: `emerald info SCENE`: what a scene holds, without any GL work. */
#include <getopt.h>
#include <stdio.h>
#include <string.h>

#include "args.h"
#include "commands.h"
#include "frame.h"
#include "load.h"
#include "model_file.h"

static const char INFO_HELP[] =
    "Usage: emerald info SCENE|MODEL [options]\n"
    "\n"
    "Prints the scene's models (files, meshes, triangles, materials), instances, lights,\n"
    "paths, camera and bounding sphere. Loads the models but starts no GL context.\n"
    "For a model file: its meshes, triangles, materials with their maps, the textures\n"
    "it names that cannot be used, and its bounds.\n"
    "\n"
    "      --asset-root DIR  another folder to look for model files in (repeatable)\n"
    "  -h, --help            show this help\n"
    "\n"
    "Exit status: 0 done, 2 usage error, 3 bad scene or model.\n";

static const struct option INFO_OPTIONS[] = {
    {"asset-root", required_argument, 0, 'a'},
    {"help", no_argument, 0, 'h'},
    {0, 0, 0, 0},
};

static void print_models(const em_scene *scene, const em_assets *assets)
{
    long meshes = 0, triangles = 0;
    for (int i = 0; i < scene->instance_count; i++) {
        const em_model *model = &assets->models[assets->instance_model[i]];
        meshes += model->mesh_count;
        triangles += model->triangle_count;
    }
    int flat = 0;
    for (int i = 0; i < scene->instance_count; i++)
        flat += scene->instances[i].flat;
    printf("models: %d files, %d instances (%d lit, %d flat)\n", assets->model_count,
           scene->instance_count, scene->instance_count - flat, flat);
    for (int m = 0; m < assets->model_count; m++) {
        const em_model *model = &assets->models[m];
        int users = 0;
        for (int i = 0; i < scene->instance_count; i++)
            users += assets->instance_model[i] == m;
        printf("  %s: %d meshes, %ld triangles, %d materials, %d instances\n", model->path,
               model->mesh_count, model->triangle_count, model->material_count, users);
    }
    printf("meshes: %ld (all instances)\n", meshes);
    printf("triangles: %ld (all instances)\n", triangles);
    printf("textures: %d images\n", assets->image_count);
}

static void print_paths_and_camera(const em_scene *scene)
{
    printf("paths: %d\n", scene->path_count);
    for (int p = 0; p < scene->path_count; p++)
        printf("  %d: %d points, period %g (line %d)\n", p, scene->paths[p].point_count,
               scene->paths[p].period, scene->paths[p].line);
    const em_camera_anim *anim = &scene->camera_anim;
    if (anim->present)
        printf("camera: position on path %d from %g, looking at path %d from %g\n",
               anim->move_path, anim->move_start, anim->look_path, anim->look_start);
    else if (scene->camera.has_position)
        printf("camera: fixed at (%g, %g, %g)\n", scene->camera.position[0],
               scene->camera.position[1], scene->camera.position[2]);
    else
        printf("camera: automatic, framing the bounding sphere\n");
}

static int print_info(const em_scene *scene, const em_assets *assets)
{
    em_error err = {0};
    em_frame_state state;
    if (em_frame_state_init(&state, scene, assets, &err)) {
        em_error_print(&err);
        return err.exit_code;
    }
    printf("scene: %s\n", scene->file_path);
    print_models(scene, assets);
    int attached = em_scene_light_count(scene) - scene->light_count;
    printf("lights: %d (%d free, %d attached to models)\n", scene->light_count + attached,
           scene->light_count, attached);
    print_paths_and_camera(scene);
    printf("bounding sphere: center (%g, %g, %g), radius %g (at time 0)\n",
           state.scene_center[0], state.scene_center[1], state.scene_center[2],
           state.scene_radius);
    em_frame_state_free(&state);
    return 0;
}

int em_command_info(int argc, char **argv)
{
    em_load_options load = {{0}, 0};
    optind = 1;
    opterr = 0;
    int code;
    while ((code = getopt_long(argc, argv, ":h", INFO_OPTIONS, NULL)) != -1) {
        if (code == 'h') {
            fputs(INFO_HELP, stdout);
            return 0;
        }
        if (code == '?')
            return em_usage_error("info", "unknown option %s", argv[optind - 1]);
        if (code == ':')
            return em_usage_error("info", "option %s needs a value", argv[optind - 1]);
        if (load.asset_root_count == 64)
            return em_usage_error("info", "--asset-root: at most 64 folders");
        load.asset_roots[load.asset_root_count++] = optarg;
    }
    if (optind >= argc)
        return em_usage_error("info", "no scene file given");
    if (optind + 1 < argc)
        return em_usage_error("info", "unexpected argument \"%s\"", argv[optind + 1]);
    if (em_is_model_file(argv[optind]) || !em_looks_like_scene(argv[optind]))
        return em_model_info(argv[optind]);
    em_scene scene;
    em_assets assets;
    int status = em_load_scene_and_assets(argv[optind], &load, &scene, &assets);
    if (status)
        return status;
    status = print_info(&scene, &assets);
    em_assets_free(&assets);
    em_scene_free(&scene);
    return status;
}
