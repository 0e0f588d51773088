/* assets: models imported through Assimp's C API and the textures they use, as CPU data.
 *
 * Owns: importing each model file once (every mesh, baked with its node transform,
 * normals and tangents generated, degenerate tangents repaired), reading materials by the
 * original engine's rules, decoding every texture file once with stb_image (including
 * textures embedded in the model file), and the per-mesh bounding spheres used for culling.
 * No GL: the pipeline uploads what this holds. */
#ifndef EM_ASSETS_H
#define EM_ASSETS_H

#include <stdbool.h>

#include "error.h"
#include "scene.h"

/* Interleaved vertex: position, normal, texture coordinate, tangent. */
typedef struct {
    float position[3];
    float normal[3];
    float uv[2];
    float tangent[3];
} em_vertex;

typedef struct {
    unsigned char *pixels; /* RGBA8, bottom row first (GL's texture origin) */
    int width, height;
    char *name;            /* file path, or "MODEL*N" for an embedded texture */
} em_texture;

enum { EM_NO_IMAGE = -1 };

typedef struct {
    int diffuse_image;  /* index into em_assets.images, or EM_NO_IMAGE */
    int specular_image;
    int normal_image;
    float diffuse_color[3]; /* used when there is no diffuse image */
    float shininess;        /* already divided by 3 (original's rule) */
} em_material;

typedef struct {
    em_vertex *vertices;
    unsigned *indices;
    int vertex_count, index_count;
    int material; /* index into the model's materials */
    float bounds_center[3]; /* model space, node transform applied */
    float bounds_radius;
} em_mesh;

typedef struct {
    char *path; /* resolved file path */
    em_mesh *meshes;
    int mesh_count;
    em_material *materials;
    int material_count;
    float bounds_center[3];
    float bounds_radius;
    long triangle_count;
} em_model;

typedef struct {
    em_model *models;
    int model_count;
    int *instance_model; /* per scene instance: index into models */
    int instance_count;
    em_texture *images;
    int image_count;
} em_assets;

/* Imports every model the (resolved) scene uses, once per file, and the textures they
 * name, once per file. Errors name the model path (exit EM_EXIT_INPUT); a missing or
 * unreadable texture is a warning, and the material falls back to the default. */
int em_assets_load(const em_scene *scene, em_assets *assets, em_error *err);
void em_assets_free(em_assets *assets);

#endif
