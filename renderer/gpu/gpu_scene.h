/* gpu_scene: the scene's meshes and textures on the GPU, uploaded once before the first
 * frame: one vertex/index buffer pair per model, one texture per image and colour space
 * (diffuse and emissive maps are sRGB, the other maps linear), mipmapped; a normal map
 * and the metallic-roughness map read only beside it share one. */
#ifndef EM_GPU_SCENE_H
#define EM_GPU_SCENE_H

#include <epoxy/gl.h>
#include <stdbool.h>

#include "assets.h"
#include "error.h"

typedef struct {
    GLint first_index; /* into the model's index buffer */
    GLsizei index_count;
    GLint base_vertex;
} em_gpu_mesh;

typedef struct {
    GLuint vertex_array, vertex_buffer, index_buffer;
    em_gpu_mesh *meshes;
    int mesh_count;
} em_gpu_model;

typedef struct {
    em_gpu_model *models;
    int model_count;
    GLuint *srgb_textures;   /* per image; 0 where no material uses it as a diffuse map */
    GLuint *linear_textures; /* per image; 0 where no material uses it as data */
    bool *opacity_has_alpha; /* per image: a map_d's alpha (true) or red (false) cuts */
    /* per image: its linear texture holds in B, A the G, B of the metallic-roughness map
     * that every material reading it as a normal map reads (gpu_scene.c, pair_maps),
     * which has no texture of its own */
    bool *metallic_roughness_in_normal;
    int image_count;
    bool has_emission; /* a material emits or has an occlusion map: the geometry pass
                          fills the G-buffer's emission target */
} em_gpu_scene;

/* Uploads the assets; with release, frees each mesh's vertices and indices and each
 * image's pixels as soon as the GL has them (em_assets_release), which keeps the peak
 * memory down: on llvmpipe the GL's copies are main memory too. */
int em_gpu_scene_upload(em_gpu_scene *gpu, em_assets *assets, bool release, em_error *err);
void em_gpu_scene_free(em_gpu_scene *gpu);

/* Makes the mipmaps of a small texture in each of the formats most scenes upload, so
 * that the driver's first-use work for them is done now; on llvmpipe that is compiling
 * a mipmap-blit shader per format (0.07-0.12 s each), which a device made on a thread of
 * its own (em_device_start) does while the world loads. */
void em_gpu_scene_warm_up(void);

#endif
