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

#include "model_guard.h"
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

/* ---------------------------------------------------------------- small helpers */



/* ---------------------------------------------------------------- images */


static int find_image(const em_assets *assets, const char *name)
{
    for (int i = 0; i < assets->image_count; i++)
        if (strcmp(assets->images[i].name, name) == 0)
            return i;
    return EM_NO_IMAGE;
}

/* Takes ownership of pixels (top row first, RGBA8). */
static int add_image(em_assets *assets, const char *name, unsigned char *pixels, int width,
                     int height)
{
    em_texture *images = em_array_grow(assets->images, assets->image_count, sizeof *images);
    char *name_copy = strdup(name);
    if (images)
        assets->images = images;
    if (!images || !name_copy) {
        free(name_copy);
        stbi_image_free(pixels);
        return EM_NO_IMAGE;
    }
    em_flip_rows(pixels, (size_t)width * 4, height);
    images[assets->image_count] = (em_texture){pixels, width, height, name_copy};
    return assets->image_count++;
}

/* stb_image leaves its reason unset on some failures; a NULL must never reach printf. */
static const char *decode_failure(void)
{
    const char *reason = stbi_failure_reason();
    return reason && *reason ? reason : "corrupt or unsupported image";
}

/* Checked on the header's size before decoding (EM_MAX_TEXTURE_SIDE, _BYTES). */
static bool texture_size_allowed(long width, long height)
{
    return width >= 1 && height >= 1 && width <= EM_MAX_TEXTURE_SIDE &&
           height <= EM_MAX_TEXTURE_SIDE &&
           (size_t)width * (size_t)height * 4 <= EM_MAX_TEXTURE_BYTES;
}

static void warn_too_large(const char *model_path, const char *what, long width, long height)
{
    em_warn("%s: %s is %ldx%ld, over the limit of %d per side and %zu MiB decoded; using the "
            "default",
            model_path, what, width, height, EM_MAX_TEXTURE_SIDE, EM_MAX_TEXTURE_BYTES >> 20);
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

/* A PNG's size straight from its IHDR chunk: stb_image's own header check refuses a very
 * large one as "unknown image type", which would hide the size limit from the message. */
static bool png_header_size(const unsigned char *bytes, size_t size, long *width, long *height)
{
    static const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    if (size < 24 || memcmp(bytes, signature, 8) != 0 || memcmp(bytes + 12, "IHDR", 4) != 0)
        return false;
    const unsigned char *field = bytes + 16;
    *width = (long)((uint32_t)field[0] << 24 | (uint32_t)field[1] << 16 |
                    (uint32_t)field[2] << 8 | field[3]);
    *height = (long)((uint32_t)field[4] << 24 | (uint32_t)field[5] << 16 |
                     (uint32_t)field[6] << 8 | field[7]);
    return true;
}

/* Encoded image bytes (PNG, JPEG, TGA, BMP, ...) to RGBA8, top row first, after checking
 * the header's size; NULL, with a warning naming what (e.g. "texture PATH"), when they
 * cannot be used. */
static unsigned char *decode_image(const char *model_path, const char *what,
                                   const unsigned char *bytes, size_t size, int *width,
                                   int *height)
{
    int channels;
    long png_width, png_height;
    if (size > INT_MAX) {
        em_warn("%s: %s is too large (%zu bytes); using the default", model_path, what, size);
        return NULL;
    }
    if (png_header_size(bytes, size, &png_width, &png_height) &&
        !texture_size_allowed(png_width, png_height)) {
        warn_too_large(model_path, what, png_width, png_height);
        return NULL;
    }
    if (!stbi_info_from_memory(bytes, (int)size, width, height, &channels)) {
        em_warn("%s: %s cannot be decoded (%s); using the default", model_path, what,
                decode_failure());
        return NULL;
    }
    if (!texture_size_allowed(*width, *height)) {
        warn_too_large(model_path, what, *width, *height);
        return NULL;
    }
    unsigned char *pixels = stbi_load_from_memory(bytes, (int)size, width, height, &channels, 4);
    if (!pixels)
        em_warn("%s: %s cannot be decoded (%s); using the default", model_path, what,
                decode_failure());
    return pixels;
}

/* An uncompressed embedded texture: mWidth x mHeight texels. */
static unsigned char *convert_texels(const char *model_path, const struct aiTexture *texture,
                                     const char *what, int *width, int *height)
{
    if (!texture_size_allowed(texture->mWidth, texture->mHeight)) {
        warn_too_large(model_path, what, (long)texture->mWidth, (long)texture->mHeight);
        return NULL;
    }
    unsigned char *pixels = texels_to_rgba(texture);
    if (!pixels)
        em_warn("%s: %s: out of memory; using the default", model_path, what);
    *width = (int)texture->mWidth;
    *height = (int)texture->mHeight;
    return pixels;
}

static int load_embedded_image(em_assets *assets, const char *model_path,
                               const struct aiTexture *texture, const char *reference)
{
    char name[4096], what[4200];
    snprintf(name, sizeof name, "%s%s%s", model_path, reference[0] == '*' ? "" : "*",
             reference);
    int found = find_image(assets, name);
    if (found != EM_NO_IMAGE)
        return found;
    snprintf(what, sizeof what, "embedded texture %s", reference);
    if (!texture->pcData) {
        em_warn("%s: %s has no data; using the default", model_path, what);
        return EM_NO_IMAGE;
    }
    int width, height;
    /* mHeight 0: compressed bytes (PNG, JPEG, ...), mWidth of them */
    unsigned char *pixels =
        texture->mHeight == 0
            ? decode_image(model_path, what, (const unsigned char *)texture->pcData,
                           texture->mWidth, &width, &height)
            : convert_texels(model_path, texture, what, &width, &height);
    if (!pixels)
        return EM_NO_IMAGE;
    return add_image(assets, name, pixels, width, height);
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

/* Only regular files are opened: opening a FIFO named by a material would block, and a
 * device could feed the read forever. NULL, with a warning, when the file cannot be read. */
static unsigned char *read_texture_file(const char *model_path, const char *path,
                                        size_t *size)
{
    struct stat info;
    FILE *file = NULL;
    const char *problem = NULL;
    unsigned char *bytes = NULL;
    if (stat(path, &info) != 0)
        problem = strerror(errno);
    else if (!S_ISREG(info.st_mode))
        problem = "not a regular file";
    else if (!(file = fopen(path, "rb")))
        problem = strerror(errno);
    else if ((uintmax_t)info.st_size > INT_MAX)
        problem = "larger than 2 GiB";
    else if (!(bytes = malloc(info.st_size ? (size_t)info.st_size : 1)))
        problem = "out of memory";
    else if ((*size = fread(bytes, 1, (size_t)info.st_size, file)) != (size_t)info.st_size)
        problem = "read error";
    if (file)
        fclose(file);
    if (problem) {
        em_warn("%s: texture %s cannot be read (%s); using the default", model_path, path,
                problem);
        free(bytes);
        return NULL;
    }
    return bytes;
}

static int load_file_image(em_assets *assets, const char *model_path, const char *reference)
{
    char path[8192], what[8300];
    texture_file_path(model_path, reference, path, sizeof path);
    int found = find_image(assets, path);
    if (found != EM_NO_IMAGE)
        return found;
    size_t size;
    unsigned char *bytes = read_texture_file(model_path, path, &size);
    if (!bytes)
        return EM_NO_IMAGE;
    snprintf(what, sizeof what, "texture %s", path);
    int width, height;
    unsigned char *pixels = decode_image(model_path, what, bytes, size, &width, &height);
    free(bytes);
    if (!pixels)
        return EM_NO_IMAGE;
    return add_image(assets, path, pixels, width, height);
}

static int material_image(em_assets *assets, const char *model_path,
                          const struct aiScene *ai_scene, const struct aiMaterial *material,
                          enum aiTextureType type)
{
    struct aiString reference;
    if (aiGetMaterialTextureCount(material, type) == 0 ||
        aiGetMaterialTexture(material, type, 0, &reference, NULL, NULL, NULL, NULL, NULL,
                             NULL) != AI_SUCCESS)
        return EM_NO_IMAGE;
    const struct aiTexture *embedded = embedded_texture(ai_scene, reference.data);
    if (embedded)
        return load_embedded_image(assets, model_path, embedded, reference.data);
    if (reference.data[0] == '*') {
        em_warn("%s: embedded texture %s does not exist; using the default", model_path,
                reference.data);
        return EM_NO_IMAGE;
    }
    return load_file_image(assets, model_path, reference.data);
}

/* ---------------------------------------------------------------- materials */

static void read_material(em_assets *assets, const char *model_path,
                          const struct aiScene *ai_scene, const struct aiMaterial *source,
                          em_material *material)
{
    material->diffuse_image = material_image(assets, model_path, ai_scene, source,
                                             aiTextureType_DIFFUSE);
    material->specular_image = material_image(assets, model_path, ai_scene, source,
                                              aiTextureType_SPECULAR);
    material->normal_image = material_image(assets, model_path, ai_scene, source,
                                            aiTextureType_HEIGHT);
    if (material->normal_image == EM_NO_IMAGE)
        material->normal_image = material_image(assets, model_path, ai_scene, source,
                                                aiTextureType_NORMALS);

    struct aiColor4D diffuse = {1, 1, 1, 1};
    aiGetMaterialColor(source, AI_MATKEY_COLOR_DIFFUSE, &diffuse);
    material->diffuse_color[0] = diffuse.r;
    material->diffuse_color[1] = diffuse.g;
    material->diffuse_color[2] = diffuse.b;

    float shininess = 0;
    unsigned count = 1;
    if (aiGetMaterialFloatArray(source, AI_MATKEY_SHININESS, &shininess, &count) !=
            AI_SUCCESS ||
        !(shininess > 0) || !isfinite(shininess))
        shininess = EM_DEFAULT_NS;
    material->shininess = EM_SHININESS_FROM_NS(shininess);
    struct aiString name;
    if (aiGetMaterialString(source, AI_MATKEY_NAME, &name) == aiReturn_SUCCESS)
        snprintf(material->name, sizeof material->name, "%.63s", name.data);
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

static void fill_vertex(const struct aiMesh *source, unsigned i, const struct aiMatrix4x4 *m,
                        const struct aiMatrix3x3 *normal_matrix, em_vertex *vertex)
{
    memset(vertex, 0, sizeof *vertex);
    transform_point(m, &source->mVertices[i], vertex->position);
    if (source->mNormals)
        transform_direction(normal_matrix, &source->mNormals[i], vertex->normal);
    if (source->mTangents) {
        struct aiMatrix3x3 linear;
        aiMatrix3FromMatrix4(&linear, m);
        transform_direction(&linear, &source->mTangents[i], vertex->tangent);
    }
    if (source->mTextureCoords[0]) {
        vertex->uv[0] = source->mTextureCoords[0][i].x;
        vertex->uv[1] = source->mTextureCoords[0][i].y;
    }
    repair_frame(vertex);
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
 * counts the triangles left out in *skipped. */
static int copy_triangles(const struct aiMesh *source, const em_vertex *vertices,
                          unsigned *indices, long *skipped)
{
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
            indices[count++] = face->mIndices[c];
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
    mesh->index_count = copy_triangles(source, mesh->vertices, mesh->indices, skipped);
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

/* What both import paths share: materials (decoding their textures), meshes baked with
 * their node transforms, and bounds. Returns -1 only when memory runs out. */
static int convert_scene(em_assets *assets, const struct aiScene *ai_scene, const char *where,
                         em_model *model)
{
    model->material_count = (int)ai_scene->mNumMaterials;
    model->materials = calloc(ai_scene->mNumMaterials ? ai_scene->mNumMaterials : 1,
                              sizeof *model->materials);
    for (unsigned i = 0; model->materials && i < ai_scene->mNumMaterials; i++)
        read_material(assets, model->path, ai_scene, ai_scene->mMaterials[i],
                      &model->materials[i]);
    struct aiMatrix4x4 identity;
    aiIdentityMatrix4(&identity);
    node_walk walk = {ai_scene, model, 0, !model->materials};
    add_node_meshes(&walk, ai_scene->mRootNode, &identity);
    if (walk.failed)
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

/* Converts what Assimp read, or reports why there is nothing; releases it. */
static int finish_import(em_assets *assets, const struct aiScene *read,
                         const import_origin *origin, em_model *model, em_error *err)
{
    const struct aiScene *ai_scene = post_process(read, origin, model, err);
    if (!ai_scene)
        return -1;
    int failed = convert_scene(assets, ai_scene, origin->file, model);
    aiReleaseImport(ai_scene);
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

int em_assets_load(const em_scene *scene, em_assets *assets, em_error *err)
{
    memset(assets, 0, sizeof *assets);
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
    free(assets->models);
    free(assets->images);
    free(assets->instance_model);
    memset(assets, 0, sizeof *assets);
}
