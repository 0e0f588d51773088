/* assets: models imported through Assimp's C API and the textures they use, as CPU data.
 *
 * Owns: importing each model file once (every mesh, baked with its node transform,
 * normals and tangents generated, degenerate tangents repaired), reading materials by the
 * original engine's rules, decoding every texture file once with stb_image (including
 * textures embedded in the model file), and the per-mesh bounding spheres used for culling.
 * Models come from files (em_assets_load) or from memory (em_assets_import_memory, which
 * the fuzz targets use); both run the same conversion. No GL: the pipeline uploads what
 * this holds. */
#ifndef EM_ASSETS_H
#define EM_ASSETS_H

#include <stdbool.h>
#include <stddef.h>

#include "error.h"
#include "scene.h"
#include "timing.h"

/* Interleaved vertex: position, normal, texture coordinate, tangent. tangent[3] is the
 * frame's handedness, +1 or -1: the bitangent is tangent[3] * cross(normal, tangent), so
 * that mirrored texture coordinates (w = -1 in glTF) map normals the right way. */
typedef struct {
    float position[3];
    float normal[3];
    float uv[2];
    float tangent[4];
} em_vertex;

typedef struct {
    unsigned char *pixels; /* RGBA8, top row first, as files store them (texture_decode.c) */
    int width, height;
    char *name;            /* file path, or "MODEL*N" for an embedded texture */
    bool has_alpha;        /* some texel's alpha is under 255 */
    int same_as;           /* an earlier image with the same size and texels (pixels NULL
                              here: that one is stored for both), or EM_NO_IMAGE */
} em_texture;

enum { EM_NO_IMAGE = -1 };

/* The image whose pixels image i shows: i, or the earlier one it repeats. */
int em_stored_image(const em_texture *images, int i);

/* Textures over either limit are refused before they are decoded (a warning, and the
 * material's default): a corrupt or hostile header must not make the decoder allocate
 * gigabytes. 256 MiB of RGBA8 is 8192x8192. */
#define EM_MAX_TEXTURE_SIDE 16384
#define EM_MAX_TEXTURE_BYTES ((size_t)256 << 20)

/* Vertex coordinates beyond this (or not finite) are treated as invalid: the triangles
 * that use them are skipped with a warning, so bounding spheres stay finite (squares of
 * coordinates up to 1e18 cannot overflow a float). */
#define EM_MAX_COORDINATE 1e18f

/* The original's shininess rule: the material's exponent (OBJ Ns) divided by 3, and 86
 * where a material has none (the shader's exponent is then 86/3). */
#define EM_DEFAULT_NS 86.0f
#define EM_SHININESS_FROM_NS(ns) ((ns) / 3.0f)
#define EM_DEFAULT_SHININESS EM_SHININESS_FROM_NS(EM_DEFAULT_NS)

/* What cuts a surface away (man/emerald.1, MATERIALS): nothing, an OBJ map_d (its alpha
 * where it has one, else its red channel), or the glTF base colour's alpha. */
typedef enum { EM_ALPHA_NONE, EM_ALPHA_OPACITY_MAP, EM_ALPHA_BASE_COLOR } em_alpha_source;

typedef struct {
    int diffuse_image;  /* index into em_assets.images, or EM_NO_IMAGE */
    int specular_image;
    int normal_image;
    float diffuse_color[3]; /* used when there is no diffuse image (metallic_roughness: and
                             * times it) */
    float shininess;        /* already divided by 3 (original's rule) */
    /* read from the file beyond the original's fields (man/emerald.1, MATERIALS) */
    float specular_intensity; /* Ks: scales the original's specular term */
    int emissive_image;       /* sRGB, times emissive_color */
    float emissive_color[3];
    int occlusion_image;      /* glTF occlusion (red), times SSAO */
    bool metallic_roughness;  /* glTF: Phong terms from metallic and roughness, and the base
                               * colour factor times the texture */
    int metallic_roughness_image; /* G roughness, B metallic, times the factors */
    float metallic, roughness;
    em_alpha_source alpha_source;
    int opacity_image;
    float opacity;            /* glTF base colour alpha factor */
    float alpha_cutoff;       /* surfaces with alpha under it are not drawn */
    bool double_sided;        /* false: back faces are culled (glTF doubleSided false) */
    char name[64];            /* the file's, for emerald info */
} em_material;

/* The material of meshes without one: the original's defaults. */
em_material em_material_default(void);

typedef struct {
    em_vertex *vertices;
    unsigned *indices;
    int vertex_count, index_count;
    int material; /* index into the model's materials */
    float bounds_center[3]; /* model space, node transform applied */
    float bounds_radius;
    char name[64]; /* as the model file names it, else "mesh N" (for the id AOVs) */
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
    char **missing_textures; /* paths named by materials that could not be used */
    int missing_texture_count;
    em_stage_times stages;       /* import and decode (em_assets_load) */
    double decode_wait_seconds;  /* of the import, spent waiting for the decoders */
    bool released;               /* vertices, indices and pixels freed (em_assets_release) */
} em_assets;

/* Imports every model the (resolved) scene uses, once per file, and the textures they
 * name, once per file. Errors name the model path (exit EM_EXIT_INPUT); a missing or
 * unreadable texture is a warning, and the material falls back to the default. */
int em_assets_load(const em_scene *scene, em_assets *assets, em_error *err);

/* Imports one model held in memory, with the same conversion as em_assets_load, into
 * assets->models[0] (model_count 1, no instances). format_hint is the file extension
 * Assimp picks its importer by ("obj", "ply", "gltf", ...). name is the model's path for
 * messages and for the textures it names, which are looked for beside it: a name in a
 * folder that does not exist decodes only the textures embedded in the data. Errors
 * (exit EM_EXIT_INPUT) name the model; after one, em_assets_free is still needed. */
int em_assets_import_memory(const void *data, size_t size, const char *format_hint,
                            const char *name, em_assets *assets, em_error *err);
void em_assets_free(em_assets *assets);

/* Frees what only the upload reads: every mesh's vertices and indices and every
 * texture's pixels (NULL from then on). Counts, names, sizes, materials and bounding
 * spheres stay. */
void em_assets_release(em_assets *assets);
/* One mesh's vertices and indices, one texture's pixels, freed (NULL after; NULL is
 * fine): the upload frees each as soon as the GL has it, em_assets_release the rest. */
void em_mesh_release(em_mesh *mesh);
void em_texture_release(em_texture *image);

#endif
