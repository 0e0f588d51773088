/* test_cpu_release: after em_renderer_create the world's vertices, indices and decoded
 * pixels are freed (the GL holds its copies), while what later stages read stays: counts,
 * names, materials, bounding spheres. em_renderer_desc.keep_cpu_data keeps them for a
 * caller that reads them later, and both render the same bytes. A second renderer of a
 * released world is refused (exit 5) rather than uploading nothing. */
#include <stdlib.h>
#include <string.h>

#include "job.h"
#include "tap.h"

#define SIZE 32

static int load(em_world **world, em_render_options *options)
{
    em_world_desc desc = {.input_path = "scenes/demo.txt", .quiet = true};
    em_error err = {0};
    if (em_world_load(&desc, world, &err))
        return -1;
    em_world_default_options(*world, options);
    options->renderer.width = options->renderer.height = SIZE;
    return em_world_prepare(*world, options, &err);
}

/* Counts the meshes with vertices and the images with pixels still held. */
static void held(const em_assets *assets, int *meshes, int *images, long *triangles)
{
    *meshes = *images = 0;
    *triangles = 0;
    for (int m = 0; m < assets->model_count; m++)
        for (int i = 0; i < assets->models[m].mesh_count; i++) {
            const em_mesh *mesh = &assets->models[m].meshes[i];
            *meshes += mesh->vertices != NULL && mesh->indices != NULL;
            *triangles += mesh->index_count / 3;
        }
    for (int i = 0; i < assets->image_count; i++)
        *images += assets->images[i].pixels != NULL;
}

/* Renders frame 60 and reads the output target into pixels (SIZE * SIZE * 4). */
static int render(em_device *device, em_world *world, em_render_options *options,
                  unsigned char *pixels, em_error *err)
{
    em_renderer *renderer;
    if (em_renderer_create(device, world, &options->renderer, &renderer, err))
        return -1;
    em_world_evaluate(world, 60, NULL);
    em_renderer_render(renderer, world, &options->frame, false);
    em_renderer_read(renderer, world, &options->frame, EM_TARGET_OUTPUT, 0, pixels);
    em_renderer_destroy(renderer);
    return 0;
}

int main(void)
{
    em_device *device;
    em_device_desc device_desc = {0};
    em_error err = {0};
    if (em_device_create(&device_desc, &device, &err)) {
        printf("1..0 # SKIP no GL context: %s\n", err.message);
        return 0;
    }
    em_world *lean, *kept;
    em_render_options lean_options, kept_options;
    TAP_OK(load(&lean, &lean_options) == 0 && load(&kept, &kept_options) == 0,
           "the demo loads twice");
    int meshes, images, meshes_after, images_after;
    long triangles, triangles_after;
    held(&lean->assets, &meshes, &images, &triangles);
    TAP_OK(meshes > 0 && images > 0, "loaded: %d meshes and %d images held", meshes, images);

    unsigned char *a = calloc(SIZE * SIZE, 4), *b = calloc(SIZE * SIZE, 4);
    TAP_OK(render(device, lean, &lean_options, a, &err) == 0, "renders by default (%s)",
           err.message);
    held(&lean->assets, &meshes_after, &images_after, &triangles_after);
    TAP_OK(meshes_after == 0 && images_after == 0,
           "then no vertices and no pixels are held (%d meshes, %d images)", meshes_after,
           images_after);
    TAP_OK(triangles_after == triangles && lean->assets.image_count == images &&
               lean->assets.models[0].meshes[0].bounds_radius > 0,
           "counts and bounding spheres stay (%ld triangles)", triangles_after);
    em_renderer *second = NULL;
    em_error second_err = {0};
    TAP_OK(em_renderer_create(device, lean, &lean_options.renderer, &second, &second_err) != 0 &&
               second_err.exit_code == EM_EXIT_CONTEXT && second == NULL,
           "a second renderer of that world is refused (exit %d: %s)", second_err.exit_code,
           second_err.message);

    kept_options.renderer.keep_cpu_data = true;
    TAP_OK(render(device, kept, &kept_options, b, &err) == 0, "renders with keep_cpu_data");
    held(&kept->assets, &meshes_after, &images_after, &triangles_after);
    TAP_OK(meshes_after == meshes && images_after == images,
           "keep_cpu_data keeps every mesh's vertices and every image's pixels (%d, %d)",
           meshes_after, images_after);
    TAP_OK(memcmp(a, b, SIZE * SIZE * 4) == 0, "both render the same bytes");
    TAP_OK(render(device, kept, &kept_options, b, &err) == 0 && memcmp(a, b, SIZE * SIZE * 4) == 0,
           "a kept world makes a second renderer, with the same bytes");

    free(a);
    free(b);
    em_world_destroy(lean);
    em_world_destroy(kept);
    em_device_destroy(device);
    return tap_done();
}
