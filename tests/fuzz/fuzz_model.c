/* fuzz_model: libFuzzer target for what emerald does with what Assimp returns: meshes
 * baked with their node transforms, normals and tangents repaired, bounds, materials and
 * embedded textures (em_assets_import_memory, the code em_assets_load runs). No GL.
 *
 * Input: when the first line is one of the format names below ("obj\n..."), it picks
 * Assimp's importer and the rest is the model; otherwise the first byte picks the format
 * and the whole input is the model. Textures named by the model are looked for in a
 * folder that does not exist. A model that imports must hold what the pipeline relies on
 * (indices in range, finite unit normals and tangents, finite bounds, material and image
 * indices in range, textures within the size limit); any broken rule aborts, which the
 * fuzzer (and the replay test) reports. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "assets.h"

/* The formats emerald's scenes and shared models use, and a few simple ones. */
static const char *const FORMATS[] = {"obj", "ply", "gltf", "glb", "dae", "stl", "off"};
#define FORMAT_COUNT (sizeof FORMATS / sizeof FORMATS[0])

static size_t pick_format(const uint8_t *data, size_t size, const char **hint)
{
    for (size_t f = 0; f < FORMAT_COUNT; f++) {
        size_t length = strlen(FORMATS[f]);
        if (size > length && memcmp(data, FORMATS[f], length) == 0 && data[length] == '\n') {
            *hint = FORMATS[f];
            return length + 1;
        }
    }
    *hint = size ? FORMATS[data[0] % FORMAT_COUNT] : FORMATS[0];
    return 0;
}

static bool unit_and_finite(const float *v)
{
    double length2 = (double)v[0] * v[0] + (double)v[1] * v[1] + (double)v[2] * v[2];
    return isfinite(length2) && fabs(length2 - 1) < 1e-3;
}

static void check_mesh(const em_mesh *mesh, int material_count)
{
    if (mesh->index_count <= 0 || mesh->index_count % 3 || mesh->vertex_count <= 0 ||
        mesh->material < -1 || mesh->material >= material_count ||
        !isfinite(mesh->bounds_radius) || mesh->bounds_radius < 0)
        abort();
    for (int i = 0; i < mesh->index_count; i++) {
        if (mesh->indices[i] >= (unsigned)mesh->vertex_count)
            abort();
        const em_vertex *v = &mesh->vertices[mesh->indices[i]];
        for (int a = 0; a < 3; a++)
            if (!(fabsf(v->position[a]) <= EM_MAX_COORDINATE))
                abort();
        if (!unit_and_finite(v->normal) || !unit_and_finite(v->tangent) ||
            (v->tangent[3] != 1.0f && v->tangent[3] != -1.0f)) /* handedness */
            abort();
    }
}

static void check_image_index(const em_assets *assets, int index)
{
    if (index != EM_NO_IMAGE && (index < 0 || index >= assets->image_count))
        abort();
}

static void check_assets(const em_assets *assets)
{
    const em_model *model = &assets->models[0];
    long triangles = 0;
    for (int m = 0; m < model->mesh_count; m++) {
        check_mesh(&model->meshes[m], model->material_count);
        triangles += model->meshes[m].index_count / 3;
    }
    if (triangles != model->triangle_count || !isfinite(model->bounds_radius))
        abort();
    for (int i = 0; i < model->material_count; i++) {
        const em_material *material = &model->materials[i];
        check_image_index(assets, material->diffuse_image);
        check_image_index(assets, material->specular_image);
        check_image_index(assets, material->normal_image);
        check_image_index(assets, material->emissive_image);
        check_image_index(assets, material->occlusion_image);
        check_image_index(assets, material->metallic_roughness_image);
        check_image_index(assets, material->opacity_image);
        if ((material->alpha_source == EM_ALPHA_OPACITY_MAP &&
             material->opacity_image == EM_NO_IMAGE) ||
            !isfinite(material->alpha_cutoff) || !isfinite(material->specular_intensity))
            abort();
    }
    for (int i = 0; i < assets->image_count; i++) {
        const em_texture *image = &assets->images[i];
        bool repeats = image->same_as >= 0 && image->same_as < i && !image->pixels;
        if ((!image->pixels && !repeats) || image->width < 1 || image->height < 1 ||
            image->width > EM_MAX_TEXTURE_SIDE || image->height > EM_MAX_TEXTURE_SIDE)
            abort();
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    em_warn_silence(1); /* bad input is the point here; warnings would only slow it */
    const char *hint;
    size_t skip = pick_format(data, size, &hint);
    char name[64];
    snprintf(name, sizeof name, "/nonexistent-emerald-fuzz/model.%s", hint);
    em_assets assets;
    em_error err = {0};
    const uint8_t *model = skip ? data + skip : data; /* data may be NULL when size is 0 */
    if (em_assets_import_memory(model, size - skip, hint, name, &assets, &err) == 0)
        check_assets(&assets);
    else if (err.exit_code != EM_EXIT_INPUT || !strstr(err.message, name))
        abort();
    em_assets_free(&assets);
    return 0;
}
