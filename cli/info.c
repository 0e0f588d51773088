/* info: `emerald info SCENE|MODEL`: what a scene holds, without any GL work. */
#include <stdio.h>

#include "commands.h"
#include "emerald.h"
#include "request.h"

static const char INFO_HELP[] =
    "Usage: emerald info SCENE [options]\n"
    "\n"
    "Prints the scene's models (files, meshes, triangles, materials), instances, lights,\n"
    "paths, camera and bounding sphere. Loads the models but starts no GL context.\n";

static const char INFO_FOOTER[] =
    "\n"
    "Exit status: 0 done, 2 usage error, 3 bad scene or model.\n";

static void print_models(const em_world *world, const em_world_summary *summary)
{
    printf("models: %d files, %d instances (%d lit, %d flat)\n", summary->model_count,
           summary->instance_count, summary->instance_count - summary->flat_instance_count,
           summary->flat_instance_count);
    for (int m = 0; m < summary->model_count; m++) {
        em_model_summary model;
        em_world_model(world, m, &model);
        printf("  %s: %d meshes, %ld triangles, %d materials, %d instances\n", model.path,
               model.mesh_count, model.triangle_count, model.material_count,
               model.instance_count);
    }
    printf("meshes: %ld (all instances)\n", summary->meshes);
    printf("triangles: %ld (all instances)\n", summary->triangles);
    printf("textures: %d images\n", summary->image_count);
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

static void print_info(const em_world *world)
{
    em_world_summary summary;
    em_world_summarise(world, &summary);
    const em_scene *scene = em_world_scene(world);
    printf("scene: %s\n", scene->file_path);
    print_models(world, &summary);
    printf("lights: %d (%d free, %d attached to models)\n", summary.light_count,
           summary.light_count - summary.attached_light_count, summary.attached_light_count);
    print_paths_and_camera(scene);
    printf("bounding sphere: center (%g, %g, %g), radius %g (at time 0)\n",
           summary.bounds_center[0], summary.bounds_center[1], summary.bounds_center[2],
           summary.bounds_radius);
}

int em_command_info(int argc, char **argv)
{
    em_request request;
    int status = em_request_parse("info", INFO_HELP, INFO_FOOTER, argc, argv, &request);
    if (status >= 0)
        return status;
    em_error err = {0};
    em_world *world = NULL;
    em_render_options options;
    if (em_world_load(&request.world, &world, &err) == 0) {
        em_world_default_options(world, &options);
        if (em_world_prepare(world, &options, &err) == 0)
            print_info(world);
    }
    status = err.exit_code;
    if (status)
        em_error_print(&err);
    em_world_destroy(world);
    return status;
}
