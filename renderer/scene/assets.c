/* assets: Assimp import, material rules of the original engine, texture decoding. */
#include "assets.h"

#include <assimp/cimport.h>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "material_rules.h"
#include "model_guard.h"
#include "texture_decode.h"
#include "texture_lookup.h"
#include "timing.h"
#include "util.h"
#include "stb_image.h"

/* A model is read and validated first (READ_FLAGS), checked (raw_scene_problem), and only
 * then post-processed (POST_FLAGS): some of Assimp's steps abort the whole process, by an
 * assertion, on what a damaged file made its importer produce. */
static const unsigned READ_FLAGS = aiProcess_ValidateDataStructure;
/* As the original: flat normals where a file has none (a cube stays a cube), tangents
 * for normal maps; vertices are not joined, so flat normals stay flat. */
static const unsigned POST_FLAGS = aiProcess_Triangulate | aiProcess_GenNormals |
                                   aiProcess_CalcTangentSpace | aiProcess_SortByPType;

/* ---------------------------------------------------------------- images */

/* What the material pass reads textures with: the assets it adds them to, the model,
 * and the textures decoded ahead on worker threads (prefetch_textures). */
typedef struct {
    em_assets *assets;
    const char *model_path;
    const struct aiScene *ai_scene;
    em_decode_batch *decoded;
} texture_reader;

static int find_image(const em_assets *assets, const char *name)
{
    for (int i = 0; i < assets->image_count; i++)
        if (strcmp(assets->images[i].name, name) == 0)
            return i;
    return EM_NO_IMAGE;
}

int em_stored_image(const em_texture *images, int i)
{
    return images[i].same_as == EM_NO_IMAGE ? i : images[i].same_as;
}

/* An earlier image with the same size and texels, or EM_NO_IMAGE. Models name one
 * picture under several file names (Sponza: six normal maps are two pictures); each is
 * stored once. Different pictures differ within their first bytes, so this is cheap. */
static int image_with_same_pixels(const em_assets *assets, const em_decoded_image *image)
{
    size_t bytes = (size_t)image->width * (size_t)image->height * 4;
    for (int i = 0; i < assets->image_count; i++) {
        const em_texture *earlier = &assets->images[i];
        if (earlier->pixels && earlier->width == image->width &&
            earlier->height == image->height && memcmp(earlier->pixels, image->pixels, bytes) == 0)
            return i;
    }
    return EM_NO_IMAGE;
}

/* Takes the decoded pixels out of image (or, when it failed, prints its warning). */
static int add_image(em_assets *assets, const char *name, em_decoded_image *image)
{
    if (!image->pixels) {
        if (image->problem)
            em_warn("%s", image->problem);
        return EM_NO_IMAGE;
    }
    em_texture *images = em_array_grow(assets->images, assets->image_count, sizeof *images);
    char *name_copy = strdup(name);
    if (images)
        assets->images = images;
    if (!images || !name_copy) {
        free(name_copy);
        return EM_NO_IMAGE; /* the pixels stay with image, freed by its owner */
    }
    int same_as = image_with_same_pixels(assets, image);
    images[assets->image_count] =
        (em_texture){same_as == EM_NO_IMAGE ? image->pixels : NULL, image->width, image->height,
                     name_copy, image->has_alpha, same_as};
    if (same_as != EM_NO_IMAGE)
        stbi_image_free(image->pixels);
    image->pixels = NULL;
    return assets->image_count++;
}

static unsigned char *texels_to_rgba(const struct aiTexture *texture)
{
    size_t count = (size_t)texture->mWidth * texture->mHeight;
    unsigned char *pixels = malloc(count * 4);
    if (!pixels)
        return NULL;
    for (size_t i = 0; i < count; i++) {
        const struct aiTexel *texel = &texture->pcData[i];
        pixels[4 * i + 0] = texel->r;
        pixels[4 * i + 1] = texel->g;
        pixels[4 * i + 2] = texel->b;
        pixels[4 * i + 3] = texel->a;
    }
    return pixels;
}

static const struct aiTexture *embedded_texture(const struct aiScene *ai_scene,
                                                const char *reference)
{
    if (reference[0] == '*') {
        char *end;
        long index = strtol(reference + 1, &end, 10);
        if (*end == '\0' && index >= 0 && index < (long)ai_scene->mNumTextures)
            return ai_scene->mTextures[index];
        return NULL;
    }
    for (unsigned i = 0; i < ai_scene->mNumTextures; i++)
        if (strcmp(ai_scene->mTextures[i]->mFilename.data, reference) == 0)
            return ai_scene->mTextures[i];
    return NULL;
}

/* An uncompressed embedded texture: mWidth x mHeight texels. */
static void convert_texels(const char *model_path, const struct aiTexture *texture,
                           const char *what, em_decoded_image *out)
{
    if (!em_texture_size_allowed(texture->mWidth, texture->mHeight)) {
        em_texture_set_too_large(out, model_path, what, (long)texture->mWidth,
                                 (long)texture->mHeight);
        return;
    }
    unsigned char *pixels = texels_to_rgba(texture);
    if (!pixels) {
        em_texture_set_problem(out, "%s: %s: out of memory; using the default", model_path, what);
        return;
    }
    em_texture_adopt_pixels(pixels, (int)texture->mWidth, (int)texture->mHeight, out);
}

static void embedded_image_name(const char *model_path, const char *reference, char *out,
                                size_t size)
{
    snprintf(out, size, "%s%s%s", model_path, reference[0] == '*' ? "" : "*", reference);
}

/* Decoded ahead when prefetch_textures could, else here. */
static int load_embedded_image(texture_reader *reader, const struct aiTexture *texture,
                               const char *reference)
{
    char name[4096], what[4200];
    embedded_image_name(reader->model_path, reference, name, sizeof name);
    int found = find_image(reader->assets, name);
    if (found != EM_NO_IMAGE)
        return found;
    snprintf(what, sizeof what, "embedded texture %s", reference);
    if (!texture->pcData) {
        em_warn("%s: %s has no data; using the default", reader->model_path, what);
        return EM_NO_IMAGE;
    }
    em_decoded_image *ahead = em_decode_batch_find(reader->decoded, name);
    if (ahead)
        return add_image(reader->assets, name, ahead);
    em_decoded_image image = {0};
    /* mHeight 0: compressed bytes (PNG, JPEG, ...), mWidth of them */
    if (texture->mHeight == 0)
        em_texture_decode_bytes(reader->model_path, what, (const unsigned char *)texture->pcData,
                                texture->mWidth, &image);
    else
        convert_texels(reader->model_path, texture, what, &image);
    int index = add_image(reader->assets, name, &image);
    em_decoded_image_free(&image);
    return index;
}

/* Texture paths in .mtl files written on Windows use backslashes (`map_Kd .\tex.jpg`). */
static void texture_file_path(const char *model_path, const char *reference, char *out,
                              size_t size)
{
    char relative[4096];
    snprintf(relative, sizeof relative, "%s", reference);
    em_portable_path(relative);
    const char *slash = strrchr(model_path, '/');
    if (relative[0] == '/' || !slash)
        snprintf(out, size, "%s", relative);
    else
        snprintf(out, size, "%.*s/%s", (int)(slash - model_path), model_path, relative);
}

/* The file a reference names (the case-insensitive match where it does not exist);
 * true when that is a match of another case. */
static bool resolve_texture_file(const char *model_path, const char *reference, char *path,
                                 size_t size, char *named, size_t named_size)
{
    char found_path[8192];
    texture_file_path(model_path, reference, named, named_size);
    snprintf(path, size, "%s", named);
    if (!em_texture_case_insensitive(named, model_path, found_path, sizeof found_path))
        return false;
    snprintf(path, size, "%s", found_path);
    return true;
}

/* Remembered once per path, for emerald info. */
static void note_missing(em_assets *assets, const char *path)
{
    for (int i = 0; i < assets->missing_texture_count; i++)
        if (strcmp(assets->missing_textures[i], path) == 0)
            return;
    char **grown = em_array_grow(assets->missing_textures, assets->missing_texture_count,
                                 sizeof *grown);
    char *copy = strdup(path);
    if (grown)
        assets->missing_textures = grown;
    if (!grown || !copy) {
        free(copy);
        return;
    }
    grown[assets->missing_texture_count++] = copy;
}

static int load_file_image(texture_reader *reader, const char *reference)
{
    char path[8192], named[8192], what[8300];
    if (resolve_texture_file(reader->model_path, reference, path, sizeof path, named,
                             sizeof named))
        em_warn("%s: texture %s does not exist; using %s (the same name but for letter "
                "case)", reader->model_path, named, path);
    int found = find_image(reader->assets, path);
    if (found != EM_NO_IMAGE)
        return found;
    em_decoded_image image = {0}, *ahead = em_decode_batch_find(reader->decoded, path);
    if (!ahead) {
        snprintf(what, sizeof what, "texture %s", path);
        em_texture_decode_file(reader->model_path, path, what, &image);
    }
    int index = add_image(reader->assets, path, ahead ? ahead : &image);
    em_decoded_image_free(&image);
    if (index == EM_NO_IMAGE)
        note_missing(reader->assets, path);
    return index;
}

/* The texture a material names for type: the reference, and the embedded texture it
 * names, if any. False when it names none. */
static bool material_reference(const struct aiScene *ai_scene, const struct aiMaterial *material,
                               enum aiTextureType type, struct aiString *reference,
                               const struct aiTexture **embedded)
{
    if (aiGetMaterialTextureCount(material, type) == 0 ||
        aiGetMaterialTexture(material, type, 0, reference, NULL, NULL, NULL, NULL, NULL,
                             NULL) != AI_SUCCESS)
        return false;
    *embedded = embedded_texture(ai_scene, reference->data);
    return true;
}

static int material_image(texture_reader *reader, const struct aiMaterial *material,
                          enum aiTextureType type)
{
    struct aiString reference;
    const struct aiTexture *embedded;
    if (!material_reference(reader->ai_scene, material, type, &reference, &embedded))
        return EM_NO_IMAGE;
    if (embedded)
        return load_embedded_image(reader, embedded, reference.data);
    if (reference.data[0] == '*') {
        em_warn("%s: embedded texture %s does not exist; using the default",
                reader->model_path, reference.data);
        return EM_NO_IMAGE;
    }
    return load_file_image(reader, reference.data);
}

/* ---------------------------------------------------------------- decoding ahead */

/* The texture types read_material asks for (the occlusion and metallic-roughness maps
 * only of metallic-roughness materials); a normal map falls back to NORMALS only where
 * HEIGHT names none, else a failed HEIGHT is simply decoded later, on this thread. */
static void prefetch_reference(em_decode_batch *batch, const em_assets *assets,
                               const struct aiScene *ai_scene, const struct aiMaterial *material,
                               enum aiTextureType type)
{
    struct aiString reference;
    const struct aiTexture *embedded;
    char path[8192], named[8192], what[4200];
    if (!material_reference(ai_scene, material, type, &reference, &embedded))
        return;
    if (embedded) {
        if (!embedded->pcData || embedded->mHeight != 0)
            return; /* no data, or texels: nothing to decode */
        embedded_image_name(batch->model_path, reference.data, path, sizeof path);
        snprintf(what, sizeof what, "embedded texture %s", reference.data);
        if (find_image(assets, path) == EM_NO_IMAGE)
            em_decode_batch_add_bytes(batch, path, what, embedded->pcData, embedded->mWidth);
        return;
    }
    if (reference.data[0] == '*')
        return;
    resolve_texture_file(batch->model_path, reference.data, path, sizeof path, named,
                         sizeof named);
    if (find_image(assets, path) == EM_NO_IMAGE)
        em_decode_batch_add_file(batch, path);
}

/* Starts decoding every texture the model's materials name, on worker threads, while
 * this thread goes on with Assimp's post-processing and the meshes. A texture that
 * cannot be added here is decoded when the material pass reaches it. */
static void prefetch_textures(em_decode_batch *batch, const em_assets *assets,
                              const struct aiScene *ai_scene)
{
    static const enum aiTextureType types[] = {
        aiTextureType_DIFFUSE, aiTextureType_SPECULAR, aiTextureType_HEIGHT,
        aiTextureType_EMISSIVE, aiTextureType_OPACITY};
    for (unsigned m = 0; m < ai_scene->mNumMaterials; m++) {
        const struct aiMaterial *source = ai_scene->mMaterials[m];
        for (size_t t = 0; t < sizeof types / sizeof types[0]; t++)
            prefetch_reference(batch, assets, ai_scene, source, types[t]);
        if (aiGetMaterialTextureCount(source, aiTextureType_HEIGHT) == 0)
            prefetch_reference(batch, assets, ai_scene, source, aiTextureType_NORMALS);
        em_material factors = em_material_default();
        em_material_read_factors(source, &factors);
        if (factors.metallic_roughness) {
            prefetch_reference(batch, assets, ai_scene, source, aiTextureType_LIGHTMAP);
            prefetch_reference(batch, assets, ai_scene, source, aiTextureType_UNKNOWN);
        }
    }
    em_decode_batch_start(batch);
}

/* ---------------------------------------------------------------- materials */

/* The maps beyond the original's three: emissive, occlusion (glTF, Assimp's LIGHTMAP
 * slot), metallic-roughness (glTF, Assimp's UNKNOWN slot) and OBJ's map_d. */
static void read_material_maps(texture_reader *reader, const struct aiMaterial *source,
                               em_material *material)
{
    material->emissive_image = material_image(reader, source, aiTextureType_EMISSIVE);
    if (material->emissive_image != EM_NO_IMAGE &&
        aiGetMaterialTextureCount(source, aiTextureType_EMISSIVE) > 0 &&
        !material->metallic_roughness) {
        /* an OBJ map_Ke without Ke would add nothing: the map alone then */
        float *e = material->emissive_color;
        if (e[0] == 0 && e[1] == 0 && e[2] == 0)
            e[0] = e[1] = e[2] = 1.0f;
    }
    if (material->metallic_roughness) {
        material->occlusion_image = material_image(reader, source, aiTextureType_LIGHTMAP);
        material->metallic_roughness_image =
            material_image(reader, source, aiTextureType_UNKNOWN);
    }
    material->opacity_image = material_image(reader, source, aiTextureType_OPACITY);
    if (material->opacity_image != EM_NO_IMAGE) {
        material->alpha_source = EM_ALPHA_OPACITY_MAP;
        material->alpha_cutoff = 0.5f;
    }
}

static void read_material(texture_reader *reader, const struct aiMaterial *source,
                          em_material *material)
{
    *material = em_material_default();
    material->diffuse_image = material_image(reader, source, aiTextureType_DIFFUSE);
    material->specular_image = material_image(reader, source, aiTextureType_SPECULAR);
    material->normal_image = material_image(reader, source, aiTextureType_HEIGHT);
    if (material->normal_image == EM_NO_IMAGE)
        material->normal_image = material_image(reader, source, aiTextureType_NORMALS);
    em_material_read_factors(source, material);
    read_material_maps(reader, source, material);
}

/* ---------------------------------------------------------------- meshes */

static void transform_point(const struct aiMatrix4x4 *m, const struct aiVector3D *v, float *out)
{
    out[0] = m->a1 * v->x + m->a2 * v->y + m->a3 * v->z + m->a4;
    out[1] = m->b1 * v->x + m->b2 * v->y + m->b3 * v->z + m->b4;
    out[2] = m->c1 * v->x + m->c2 * v->y + m->c3 * v->z + m->c4;
}

static void transform_direction(const struct aiMatrix3x3 *m, const struct aiVector3D *v,
                                float *out)
{
    out[0] = m->a1 * v->x + m->a2 * v->y + m->a3 * v->z;
    out[1] = m->b1 * v->x + m->b2 * v->y + m->b3 * v->z;
    out[2] = m->c1 * v->x + m->c2 * v->y + m->c3 * v->z;
}

static bool normalize3(float *v)
{
    float length = sqrtf(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (!(length > 1e-12f) || !isfinite(length))
        return false;
    v[0] /= length;
    v[1] /= length;
    v[2] /= length;
    return true;
}

/* Any unit vector perpendicular to the normal: used where Assimp gives no tangent (no
 * texture coordinates) or a degenerate one, so the shader never normalises zero. */
static void fallback_tangent(const float *normal, float *tangent)
{
    const float *axis = fabsf(normal[0]) < 0.9f ? (const float[]){1, 0, 0}
                                                : (const float[]){0, 1, 0};
    float d = axis[0] * normal[0] + axis[1] * normal[1] + axis[2] * normal[2];
    for (int i = 0; i < 3; i++)
        tangent[i] = axis[i] - d * normal[i];
    normalize3(tangent);
}

static void repair_frame(em_vertex *vertex)
{
    if (!normalize3(vertex->normal)) {
        vertex->normal[0] = 0;
        vertex->normal[1] = 1;
        vertex->normal[2] = 0;
    }
    float *t = vertex->tangent, *n = vertex->normal;
    float d = t[0] * n[0] + t[1] * n[1] + t[2] * n[2];
    for (int i = 0; i < 3; i++)
        t[i] -= d * n[i]; /* Gram-Schmidt against the normal */
    if (!isfinite(d) || !normalize3(t))
        fallback_tangent(n, t);
}

/* The handedness of a frame: the sign of dot(cross(N, T), B) for Assimp's bitangent B
 * (its glTF importer builds B from TANGENT.w, CalcTangentSpace from the texture
 * coordinates), +1 where there is none or it is degenerate. */
static float handedness(const float *n, const float *t, const float *b)
{
    float c[3] = {n[1] * t[2] - n[2] * t[1], n[2] * t[0] - n[0] * t[2],
                  n[0] * t[1] - n[1] * t[0]};
    float d = c[0] * b[0] + c[1] * b[1] + c[2] * b[2];
    return d < 0 ? -1.0f : 1.0f;
}

static void fill_vertex(const struct aiMesh *source, unsigned i, const struct aiMatrix4x4 *m,
                        const struct aiMatrix3x3 *normal_matrix, em_vertex *vertex)
{
    memset(vertex, 0, sizeof *vertex);
    transform_point(m, &source->mVertices[i], vertex->position);
    if (source->mNormals)
        transform_direction(normal_matrix, &source->mNormals[i], vertex->normal);
    float bitangent[3] = {0, 0, 0};
    if (source->mTangents) {
        struct aiMatrix3x3 linear;
        aiMatrix3FromMatrix4(&linear, m);
        transform_direction(&linear, &source->mTangents[i], vertex->tangent);
        if (source->mBitangents)
            transform_direction(&linear, &source->mBitangents[i], bitangent);
    }
    if (source->mTextureCoords[0]) {
        vertex->uv[0] = source->mTextureCoords[0][i].x;
        /* v = 0 is the image's bottom row in Assimp's convention; its textures are
         * uploaded top row first (texture_decode.c), which GL puts at t = 0. t = 1 - v
         * samples the same texel under every wrap mode, and the tangent frame is
         * Assimp's, made from v. */
        vertex->uv[1] = 1.0f - source->mTextureCoords[0][i].y;
    }
    repair_frame(vertex);
    vertex->tangent[3] = handedness(vertex->normal, vertex->tangent, bitangent);
}

/* Bounds count only vertices that triangles use: files may carry stray unused ones. */
static void extend_box(const em_mesh *mesh, float low[3], float high[3])
{
    for (int i = 0; i < mesh->index_count; i++)
        for (int a = 0; a < 3; a++) {
            low[a] = fminf(low[a], mesh->vertices[mesh->indices[i]].position[a]);
            high[a] = fmaxf(high[a], mesh->vertices[mesh->indices[i]].position[a]);
        }
}

static float farthest_vertex(const em_mesh *mesh, const float center[3])
{
    float max_distance2 = 0;
    for (int i = 0; i < mesh->index_count; i++) {
        float d2 = 0;
        for (int a = 0; a < 3; a++) {
            float d = mesh->vertices[mesh->indices[i]].position[a] - center[a];
            d2 += d * d;
        }
        max_distance2 = fmaxf(max_distance2, d2);
    }
    return sqrtf(max_distance2);
}

/* A sphere around the box centre of the given meshes, through their farthest vertex. */
static void bounding_sphere(const em_mesh *meshes, int count, float center[3], float *radius)
{
    float low[3] = {INFINITY, INFINITY, INFINITY}, high[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (int m = 0; m < count; m++)
        extend_box(&meshes[m], low, high);
    for (int a = 0; a < 3; a++)
        center[a] = count ? 0.5f * (low[a] + high[a]) : 0.0f;
    *radius = 0;
    for (int m = 0; m < count; m++)
        *radius = fmaxf(*radius, farthest_vertex(&meshes[m], center));
}

/* fabsf(NaN) <= x is false, so this also rejects NaN. */
static bool vertex_is_valid(const em_vertex *v)
{
    for (int a = 0; a < 3; a++)
        if (!(fabsf(v->position[a]) <= EM_MAX_COORDINATE))
            return false;
    return isfinite(v->uv[0]) && isfinite(v->uv[1]);
}

/* Copies the triangles whose three corners are valid; returns the number of indices and
 * counts the triangles left out in *skipped. mirrored: the node transform has a negative
 * determinant, which turns the file's counter-clockwise front faces clockwise (glTF says
 * so), so each triangle's corners are taken in the other order to keep them front. */
static int copy_triangles(const struct aiMesh *source, const em_vertex *vertices,
                          bool mirrored, unsigned *indices, long *skipped)
{
    static const int file_order[3] = {0, 1, 2}, reversed[3] = {0, 2, 1};
    const int *corner = mirrored ? reversed : file_order;
    int count = 0;
    for (unsigned f = 0; f < source->mNumFaces; f++) {
        const struct aiFace *face = &source->mFaces[f];
        if (face->mNumIndices != 3 || !face->mIndices)
            continue; /* points and lines SortByPType left in: nothing to shade */
        bool valid = true;
        for (int c = 0; c < 3; c++)
            valid = valid && face->mIndices[c] < source->mNumVertices &&
                    vertex_is_valid(&vertices[face->mIndices[c]]);
        if (!valid) {
            (*skipped)++;
            continue;
        }
        for (int c = 0; c < 3; c++)
            indices[count++] = face->mIndices[corner[c]];
    }
    return count;
}

static int convert_mesh(const struct aiMesh *source, const struct aiMatrix4x4 *transform,
                        em_mesh *mesh, long *skipped)
{
    struct aiMatrix3x3 normal_matrix; /* inverse transpose of the linear part */
    aiMatrix3FromMatrix4(&normal_matrix, transform);
    aiMatrix3Inverse(&normal_matrix);
    aiTransposeMatrix3(&normal_matrix);

    memset(mesh, 0, sizeof *mesh);
    /* counts are ints from here on (and the GL's sizes) */
    if (source->mNumVertices > INT_MAX || source->mNumFaces > INT_MAX / 3 || !source->mVertices)
        return -1;
    mesh->vertices = malloc(sizeof *mesh->vertices * (source->mNumVertices ? source->mNumVertices : 1));
    mesh->indices = malloc(sizeof *mesh->indices * 3 * (source->mNumFaces ? source->mNumFaces : 1));
    if (!mesh->vertices || !mesh->indices)
        return -1;
    for (unsigned i = 0; i < source->mNumVertices; i++)
        fill_vertex(source, i, transform, &normal_matrix, &mesh->vertices[i]);
    mesh->vertex_count = (int)source->mNumVertices;
    bool mirrored = aiMatrix3Determinant(&normal_matrix) < 0;
    mesh->index_count = copy_triangles(source, mesh->vertices, mirrored, mesh->indices, skipped);
    mesh->material = (int)source->mMaterialIndex;
    bounding_sphere(mesh, 1, mesh->bounds_center, &mesh->bounds_radius);
    return 0;
}

static void free_mesh(em_mesh *mesh)
{
    free(mesh->vertices);
    free(mesh->indices);
}

typedef struct {
    const struct aiScene *ai_scene;
    em_model *model;
    long skipped_triangles; /* with a corner out of range or not finite */
    int failed;
} node_walk;

static void add_node_meshes(node_walk *walk, const struct aiNode *node,
                            const struct aiMatrix4x4 *parent)
{
    struct aiMatrix4x4 transform = *parent;
    aiMultiplyMatrix4(&transform, &node->mTransformation);
    for (unsigned i = 0; i < node->mNumMeshes && !walk->failed; i++) {
        /* ValidateDataStructure checks this; checked here too, as it costs nothing */
        if (node->mMeshes[i] >= walk->ai_scene->mNumMeshes)
            continue;
        const struct aiMesh *source = walk->ai_scene->mMeshes[node->mMeshes[i]];
        if (!(source->mPrimitiveTypes & aiPrimitiveType_TRIANGLE))
            continue; /* points and lines: nothing to shade */
        em_model *model = walk->model;
        em_mesh *meshes = em_array_grow(model->meshes, model->mesh_count, sizeof *meshes);
        if (!meshes) {
            walk->failed = 1;
            return;
        }
        model->meshes = meshes;
        em_mesh *mesh = &meshes[model->mesh_count];
        if (convert_mesh(source, &transform, mesh, &walk->skipped_triangles)) {
            free_mesh(mesh);
            walk->failed = 1;
            return;
        }
        if (mesh->index_count == 0) {
            free_mesh(mesh);
            continue;
        }
        if (source->mName.length > 0)
            snprintf(mesh->name, sizeof mesh->name, "%.63s", source->mName.data);
        else
            snprintf(mesh->name, sizeof mesh->name, "mesh %d", model->mesh_count);
        model->mesh_count++;
        model->triangle_count += mesh->index_count / 3;
    }
    for (unsigned c = 0; c < node->mNumChildren && !walk->failed; c++)
        add_node_meshes(walk, node->mChildren[c], &transform);
}

/* ---------------------------------------------------------------- models */

/* Where an import's messages point: the scene file and the line naming the model, or
 * nothing (file NULL) for a model imported from memory. */
typedef struct {
    const char *file;
    int line, column;
} import_origin;

/* where: the scene file the warnings point at, or NULL (a model from memory). */
static void warn_about_content(const char *where, const em_model *model, long skipped)
{
    const char *separator = where ? ": " : "";
    where = where ? where : "";
    if (skipped > 0)
        em_warn("%s%smodel %s: %ld triangle%s skipped: a corner is not a finite number or "
                "lies beyond %g on an axis",
                where, separator, model->path, skipped, skipped == 1 ? "" : "s",
                (double)EM_MAX_COORDINATE);
    if (model->mesh_count == 0)
        em_warn("%s%smodel %s has no triangles; it draws nothing", where, separator,
                model->path);
}

/* What both import paths share: meshes baked with their node transforms (while the
 * textures decode on the workers), materials (taking the decoded textures), and bounds.
 * Returns -1 only when memory runs out. */
static int convert_scene(em_assets *assets, const struct aiScene *ai_scene, const char *where,
                         em_model *model, em_decode_batch *decoded)
{
    struct aiMatrix4x4 identity;
    aiIdentityMatrix4(&identity);
    node_walk walk = {ai_scene, model, 0, 0};
    add_node_meshes(&walk, ai_scene->mRootNode, &identity);
    double waited = em_wall_seconds();
    em_decode_batch_wait(decoded);
    assets->decode_wait_seconds += em_wall_seconds() - waited;
    model->material_count = (int)ai_scene->mNumMaterials;
    model->materials = calloc(ai_scene->mNumMaterials ? ai_scene->mNumMaterials : 1,
                              sizeof *model->materials);
    texture_reader reader = {assets, model->path, ai_scene, decoded};
    for (unsigned i = 0; model->materials && i < ai_scene->mNumMaterials; i++)
        read_material(&reader, ai_scene->mMaterials[i], &model->materials[i]);
    if (walk.failed || !model->materials)
        return -1;
    for (int m = 0; m < model->mesh_count; m++)
        if (model->meshes[m].material >= model->material_count)
            model->meshes[m].material = -1;
    warn_about_content(where, model, walk.skipped_triangles);
    bounding_sphere(model->meshes, model->mesh_count, model->bounds_center, &model->bounds_radius);
    return 0;
}

/* Assimp 5.2's Triangulate asserts (and so aborts) when a mesh is marked as holding
 * polygons but has none: its PLY importer does that for some damaged files. */
static const char *raw_scene_problem(const struct aiScene *ai_scene)
{
    for (unsigned m = 0; m < ai_scene->mNumMeshes; m++) {
        const struct aiMesh *mesh = ai_scene->mMeshes[m];
        if (!(mesh->mPrimitiveTypes & aiPrimitiveType_POLYGON))
            continue;
        bool polygon = false;
        for (unsigned f = 0; f < mesh->mNumFaces && !polygon; f++)
            polygon = mesh->mFaces[f].mNumIndices > 3;
        if (!polygon)
            return "its faces do not match the face types its importer gave them (a damaged "
                   "file)";
    }
    return NULL;
}

/* Checks and post-processes what Assimp read (releasing it on a failure); NULL, with the
 * reason in err, when there is nothing to convert. */
static const struct aiScene *post_process(const struct aiScene *ai_scene,
                                          const import_origin *origin, const em_model *model,
                                          em_error *err)
{
    const char *problem = ai_scene && ai_scene->mRootNode ? raw_scene_problem(ai_scene) : NULL;
    const struct aiScene *processed = NULL;
    if (ai_scene && ai_scene->mRootNode && !problem)
        processed = aiApplyPostProcessing(ai_scene, POST_FLAGS); /* releases on a failure */
    else
        aiReleaseImport(ai_scene);
    if (!processed || !processed->mRootNode) {
        em_error_set(err, EM_EXIT_INPUT, origin->file, origin->line, origin->column,
                     "cannot import model %s: %s", model->path,
                     problem ? problem : aiGetErrorString());
        if (processed)
            aiReleaseImport(processed);
        return NULL;
    }
    return processed;
}

/* The decode stage: from the workers' start to the last texture decoded (em_decode_batch
 * tells the last), or to the wait's end. */
static void note_decode(em_assets *assets, const em_decode_batch *decoded, double start)
{
    if (decoded->count > 0)
        em_stage_add(&assets->stages, EM_STAGE_DECODE, start,
                     decoded->finished > start ? decoded->finished : start);
}

/* Converts what Assimp read, or reports why there is nothing; releases it. The model's
 * textures start decoding on worker threads as soon as its materials are read, before
 * the post-processing (which leaves materials alone). */
static int finish_import(em_assets *assets, const struct aiScene *read,
                         const import_origin *origin, em_model *model, em_error *err)
{
    em_decode_batch decoded;
    em_decode_batch_init(&decoded, model->path);
    double decode_start = em_wall_seconds();
    if (read && read->mRootNode)
        prefetch_textures(&decoded, assets, read);
    const struct aiScene *ai_scene = post_process(read, origin, model, err);
    int failed = ai_scene ? convert_scene(assets, ai_scene, origin->file, model, &decoded) : -1;
    if (ai_scene)
        aiReleaseImport(ai_scene); /* the whole Assimp scene, before the next model's */
    em_decode_batch_wait(&decoded);
    note_decode(assets, &decoded, decode_start);
    em_decode_batch_free(&decoded);
    if (!ai_scene)
        return -1;
    if (failed)
        return em_error_set(err, EM_EXIT_INPUT, origin->file, origin->line, origin->column,
                            "out of memory importing %s", model->path);
    return 0;
}

static const char *extension_of(const char *path)
{
    const char *dot = strrchr(path, '.'), *slash = strrchr(path, '/');
    return dot && (!slash || dot > slash) ? dot + 1 : NULL;
}

/* Only a regular file is opened (opening a FIFO would block; Assimp would read a device
 * forever), and em_model_guard_check judges its first bytes. A file that cannot be opened
 * is left for Assimp to report. */
static int guard_model_file(const char *path, char *why, size_t why_size)
{
    struct stat info;
    if (stat(path, &info) != 0)
        return 0;
    if (!S_ISREG(info.st_mode)) {
        snprintf(why, why_size, "not a regular file");
        return -1;
    }
    FILE *file = fopen(path, "rb");
    if (!file)
        return 0;
    size_t size = (size_t)info.st_size;
    unsigned char *head = malloc(EM_MODEL_GUARD_HEAD);
    size_t got = head ? fread(head, 1, EM_MODEL_GUARD_HEAD, file) : 0;
    size_t wanted = head ? em_model_guard_wanted(head, got, size, extension_of(path)) : 0;
    if (wanted > got) { /* a glTF's JSON, which goes on past the head */
        unsigned char *more = realloc(head, wanted);
        if (more)
            got += fread(more + got, 1, wanted - got, file);
        head = more ? more : head;
    }
    int status = head ? em_model_guard_check(head, got, size, extension_of(path), why,
                                             why_size)
                      : 0;
    free(head);
    fclose(file);
    return status;
}

static int import_model(em_assets *assets, const char *path, const em_instance_def *instance,
                        const char *scene_file, em_model *model, em_error *err)
{
    import_origin origin = {scene_file, instance->line, instance->path_column};
    memset(model, 0, sizeof *model);
    model->path = strdup(path);
    if (!model->path)
        return em_error_set(err, EM_EXIT_INPUT, scene_file, instance->line,
                            instance->path_column, "out of memory importing %s", path);
    char why[256];
    if (guard_model_file(path, why, sizeof why))
        return em_error_set(err, EM_EXIT_INPUT, scene_file, instance->line,
                            instance->path_column, "cannot import model %s: %s", path, why);
    return finish_import(assets, aiImportFile(path, READ_FLAGS), &origin, model, err);
}

int em_assets_import_memory(const void *data, size_t size, const char *format_hint,
                            const char *name, em_assets *assets, em_error *err)
{
    import_origin origin = {NULL, 0, 0};
    memset(assets, 0, sizeof *assets);
    assets->models = calloc(1, sizeof *assets->models);
    if (!assets->models)
        return em_error_set(err, EM_EXIT_INPUT, NULL, 0, 0, "out of memory importing %s", name);
    assets->model_count = 1;
    em_model *model = &assets->models[0];
    model->path = strdup(name);
    if (!model->path)
        return em_error_set(err, EM_EXIT_INPUT, NULL, 0, 0, "out of memory importing %s", name);
    if (size == 0 || size > UINT_MAX) /* Assimp takes an unsigned length, and not 0 */
        return em_error_set(err, EM_EXIT_INPUT, NULL, 0, 0, "cannot import model %s: %s",
                            name, size ? "too large" : "no data");
    char why[256];
    if (em_model_guard_check(data, size, size, format_hint, why, sizeof why))
        return em_error_set(err, EM_EXIT_INPUT, NULL, 0, 0, "cannot import model %s: %s",
                            name, why);
    const struct aiScene *ai_scene =
        aiImportFileFromMemory(data, (unsigned)size, READ_FLAGS, format_hint);
    return finish_import(assets, ai_scene, &origin, model, err);
}

static int find_model(const em_assets *assets, const char *path)
{
    for (int i = 0; i < assets->model_count; i++)
        if (strcmp(assets->models[i].path, path) == 0)
            return i;
    return -1;
}

static int load_models(const em_scene *scene, em_assets *assets, em_error *err)
{
    assets->instance_count = scene->instance_count;
    assets->instance_model = calloc(scene->instance_count ? scene->instance_count : 1, sizeof(int));
    assets->models = calloc(scene->instance_count ? scene->instance_count : 1, sizeof *assets->models);
    if (!assets->instance_model || !assets->models)
        return em_error_set(err, EM_EXIT_INPUT, scene->file_path, 0, 0, "out of memory");
    for (int i = 0; i < scene->instance_count; i++) {
        const em_instance_def *instance = &scene->instances[i];
        const char *path = instance->resolved_path ? instance->resolved_path : instance->model_path;
        int index = find_model(assets, path);
        if (index < 0) {
            index = assets->model_count++;
            if (import_model(assets, path, instance, scene->file_path,
                             &assets->models[index], err))
                return -1;
        }
        assets->instance_model[i] = index;
    }
    return 0;
}

/* The import stage: the whole load but the time spent waiting for the decoders. */
int em_assets_load(const em_scene *scene, em_assets *assets, em_error *err)
{
    memset(assets, 0, sizeof *assets);
    double start = em_wall_seconds();
    int status = load_models(scene, assets, err);
    em_stage_add(&assets->stages, EM_STAGE_IMPORT, start,
                 em_wall_seconds() - assets->decode_wait_seconds);
    return status;
}

void em_assets_free(em_assets *assets)
{
    for (int i = 0; i < assets->model_count; i++) {
        em_model *model = &assets->models[i];
        for (int m = 0; m < model->mesh_count; m++)
            free_mesh(&model->meshes[m]);
        free(model->meshes);
        free(model->materials);
        free(model->path);
    }
    for (int i = 0; i < assets->image_count; i++) {
        stbi_image_free(assets->images[i].pixels);
        free(assets->images[i].name);
    }
    for (int i = 0; i < assets->missing_texture_count; i++)
        free(assets->missing_textures[i]);
    free(assets->missing_textures);
    free(assets->models);
    free(assets->images);
    free(assets->instance_model);
    memset(assets, 0, sizeof *assets);
}

void em_mesh_release(em_mesh *mesh)
{
    free_mesh(mesh);
    mesh->vertices = NULL;
    mesh->indices = NULL;
}

void em_texture_release(em_texture *image)
{
    stbi_image_free(image->pixels);
    image->pixels = NULL;
}

void em_assets_release(em_assets *assets)
{
    for (int i = 0; i < assets->model_count; i++)
        for (int m = 0; m < assets->models[i].mesh_count; m++)
            em_mesh_release(&assets->models[i].meshes[m]);
    for (int i = 0; i < assets->image_count; i++)
        em_texture_release(&assets->images[i]);
    assets->released = true;
}
