/* ids: the numbers of the id AOVs and their manifest. Instances are numbered in scene
 * order from 1 (their line order in [models] and [flat]); meshes and materials are
 * numbered from 1 in the order the scene first uses them (instance by instance, mesh by
 * mesh), once per model file, so that two instances of one model share their mesh and
 * material ids. 0 is the background. The manifest says what each number is (JSON), and
 * the names Cryptomatte hashes come from here too. No GL. */
#ifndef EM_IDS_H
#define EM_IDS_H

#include <stdbool.h>
#include <stdio.h>

#include "assets.h"
#include "error.h"
#include "scene.h"

typedef struct {
    int *mesh_first;     /* per model: the id of its mesh 0 (its others follow) */
    int *material_first; /* per model: where its materials start in material_id */
    int *material_id;    /* [material_first[model] + material + 1] (slot 0: the default) */
    int mesh_count, material_count; /* ids given */
} em_id_table;

int em_id_table_build(em_id_table *ids, const em_scene *scene, const em_assets *assets,
                      em_error *err);
void em_id_table_free(em_id_table *ids);

/* The ids one draw of mesh `mesh` of instance `instance` writes. */
unsigned em_id_mesh(const em_id_table *ids, const em_assets *assets, int instance, int mesh);
unsigned em_id_material(const em_id_table *ids, const em_assets *assets, int instance, int mesh);

/* The names of ids (Cryptomatte hashes them): an instance is its model path as written
 * and its number ("models/cube.obj#2"), a material its name in the model file (or
 * "default"). Writes into out; returns out. 0 gives "". */
const char *em_id_instance_name(const em_scene *scene, int instance_id, char *out, size_t size);
const char *em_id_material_name(const em_id_table *ids, const em_assets *assets, int material_id,
                                char *out, size_t size);

/* The manifest as a JSON text (malloc'ed, NULL when memory runs out):
 * {"instances": [{"id": 1, "name": "models/cube.obj#1", "model": "/abs/models/cube.obj"}, ...],
 *  "meshes": [{"id": 1, "model": "...", "mesh": "Cube"}, ...],
 *  "materials": [{"id": 1, "model": "...", "material": "red"}, ...]} */
char *em_id_manifest_json(const em_id_table *ids, const em_scene *scene, const em_assets *assets);

/* The false colour of an id in PNG pictures (8-bit RGB, black for 0): shaders/buffer.frag
 * computes the same. */
void em_id_colour(unsigned id, unsigned char rgb[3]);

/* Writes text as a JSON string (quotes and escapes included). */
void em_json_write_string(FILE *file, const char *text);

#endif
