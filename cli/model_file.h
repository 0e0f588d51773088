/* model_file: telling a model file from a scene file, the scene of one model, and
 * `emerald info MODEL`. */
#ifndef EM_MODEL_FILE_H
#define EM_MODEL_FILE_H

#include <stdbool.h>

#include "assets.h"
#include "scene.h"

/* An extension Assimp imports (scene files are text files of any other name, .txt by
 * custom). */
bool em_is_model_file(const char *path);

/* A scene file is named *.txt, or starts (after blank lines and # comments) with a
 * [section] header; a file that cannot be read counts as one, so that the scene parser
 * reports it. */
bool em_looks_like_scene(const char *path);

/* A scene of one static instance of the model at the origin; z_up turns +Z to +Y.
 * Returns 0 or an exit status after printing the error. */
int em_model_scene(const char *path, bool z_up, em_scene *scene);

/* Imports the model of a one-model scene. known_extension false: the file was taken
 * for a model only because it is not a scene, and a failure says both. Returns 0 or an
 * exit status after printing the error. */
int em_model_load(const em_scene *scene, bool known_extension, em_assets *assets);

/* emerald info MODEL: meshes, triangles, materials and their maps, missing textures,
 * bounds. Returns an exit status. */
int em_model_info(const char *path);

#endif
