/* ids: id numbering in scene order and the id manifest. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ids.h"

/* A mesh's slot among its model's materials: 0 for the default material (and for an
 * index the model does not have), else its index + 1. */
static int material_slot(const em_model *model, int mesh)
{
    int material = model->meshes[mesh].material;
    return material >= 0 && material < model->material_count ? material + 1 : 0;
}

int em_id_table_build(em_id_table *ids, const em_scene *scene, const em_assets *assets,
                      em_error *err)
{
    memset(ids, 0, sizeof *ids);
    int models = assets->model_count ? assets->model_count : 1, slots = 0;
    for (int m = 0; m < assets->model_count; m++)
        slots += assets->models[m].material_count + 1;
    ids->mesh_first = calloc((size_t)models, sizeof *ids->mesh_first);
    ids->material_first = calloc((size_t)models, sizeof *ids->material_first);
    ids->material_id = calloc((size_t)(slots ? slots : 1), sizeof *ids->material_id);
    if (!ids->mesh_first || !ids->material_first || !ids->material_id) {
        em_id_table_free(ids);
        return em_error_set(err, EM_EXIT_INPUT, scene->file_path, 0, 0, "out of memory for ids");
    }
    for (int m = 0, slot = 0; m < assets->model_count; m++) {
        ids->material_first[m] = slot;
        slot += assets->models[m].material_count + 1;
    }
    for (int i = 0; i < scene->instance_count && i < assets->instance_count; i++) {
        int m = assets->instance_model[i];
        const em_model *model = &assets->models[m];
        if (ids->mesh_first[m] || model->mesh_count == 0)
            continue; /* numbered at its first instance */
        ids->mesh_first[m] = ids->mesh_count + 1;
        ids->mesh_count += model->mesh_count;
        for (int k = 0; k < model->mesh_count; k++) {
            int *id = &ids->material_id[ids->material_first[m] + material_slot(model, k)];
            if (*id == 0)
                *id = ++ids->material_count;
        }
    }
    return 0;
}

void em_id_table_free(em_id_table *ids)
{
    free(ids->mesh_first);
    free(ids->material_first);
    free(ids->material_id);
    memset(ids, 0, sizeof *ids);
}

unsigned em_id_mesh(const em_id_table *ids, const em_assets *assets, int instance, int mesh)
{
    return (unsigned)(ids->mesh_first[assets->instance_model[instance]] + mesh);
}

unsigned em_id_material(const em_id_table *ids, const em_assets *assets, int instance, int mesh)
{
    int m = assets->instance_model[instance];
    return (unsigned)ids->material_id[ids->material_first[m] + material_slot(&assets->models[m], mesh)];
}

const char *em_id_instance_name(const em_scene *scene, int instance_id, char *out, size_t size)
{
    out[0] = 0;
    if (instance_id >= 1 && instance_id <= scene->instance_count)
        snprintf(out, size, "%s#%d", scene->instances[instance_id - 1].model_path, instance_id);
    return out;
}

/* The model and material index (-1: the default material) of a material id. */
static int find_material(const em_id_table *ids, const em_assets *assets, int material_id,
                         int *material)
{
    for (int m = 0; m < assets->model_count; m++)
        for (int k = 0; k <= assets->models[m].material_count; k++)
            if (material_id > 0 && ids->material_id[ids->material_first[m] + k] == material_id) {
                *material = k - 1;
                return m;
            }
    return -1;
}

const char *em_id_material_name(const em_id_table *ids, const em_assets *assets, int material_id,
                                char *out, size_t size)
{
    int material = -1;
    int m = find_material(ids, assets, material_id, &material);
    out[0] = 0;
    if (m >= 0)
        snprintf(out, size, "%s", material >= 0 && assets->models[m].materials[material].name[0]
                                      ? assets->models[m].materials[material].name
                                      : "default");
    return out;
}

void em_id_colour(unsigned id, unsigned char rgb[3])
{
    uint32_t h = id;
    h ^= h >> 16;
    h *= 0x7feb352du;
    h ^= h >> 15;
    h *= 0x846ca68bu;
    h ^= h >> 16;
    for (int c = 0; c < 3; c++)
        rgb[c] = id == 0 ? 0 : (unsigned char)(64u + ((h >> (8 * c)) & 255u) * 3u / 4u);
}

void em_json_write_string(FILE *file, const char *text)
{
    fputc('"', file);
    for (const unsigned char *c = (const unsigned char *)text; *c; c++) {
        if (*c == '"' || *c == '\\')
            fprintf(file, "\\%c", *c);
        else if (*c < 0x20)
            fprintf(file, "\\u%04x", *c);
        else
            fputc(*c, file);
    }
    fputc('"', file);
}

static void write_entry(FILE *file, int id, const char *model, const char *key, const char *value,
                        bool first)
{
    fprintf(file, "%s\n    {\"id\": %d, \"model\": ", first ? "" : ",", id);
    em_json_write_string(file, model);
    fprintf(file, ", \"%s\": ", key);
    em_json_write_string(file, value);
    fputc('}', file);
}

static void write_meshes(FILE *file, const em_id_table *ids, const em_assets *assets)
{
    for (int id = 1; id <= ids->mesh_count; id++)
        for (int m = 0; m < assets->model_count; m++) {
            const em_model *model = &assets->models[m];
            int k = id - ids->mesh_first[m];
            if (ids->mesh_first[m] && k >= 0 && k < model->mesh_count)
                write_entry(file, id, model->path, "mesh", model->meshes[k].name, id == 1);
        }
}

static void write_materials(FILE *file, const em_id_table *ids, const em_assets *assets)
{
    for (int id = 1; id <= ids->material_count; id++) {
        int material = -1;
        int m = find_material(ids, assets, id, &material);
        char name[128];
        if (m >= 0)
            write_entry(file, id, assets->models[m].path, "material",
                        em_id_material_name(ids, assets, id, name, sizeof name), id == 1);
    }
}

char *em_id_manifest_json(const em_id_table *ids, const em_scene *scene, const em_assets *assets)
{
    char *text = NULL;
    size_t size = 0;
    FILE *file = open_memstream(&text, &size);
    if (!file)
        return NULL;
    fputs("{\n  \"instances\": [", file);
    for (int i = 0; i < scene->instance_count && i < assets->instance_count; i++) {
        char name[4200];
        write_entry(file, i + 1, assets->models[assets->instance_model[i]].path, "name",
                    em_id_instance_name(scene, i + 1, name, sizeof name), i == 0);
    }
    fputs("\n  ],\n  \"meshes\": [", file);
    write_meshes(file, ids, assets);
    fputs("\n  ],\n  \"materials\": [", file);
    write_materials(file, ids, assets);
    fputs("\n  ]\n}\n", file);
    if (fclose(file) != 0) {
        free(text);
        return NULL;
    }
    return text;
}
