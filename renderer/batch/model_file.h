/* model_file: model files as input: telling a model file from a scene file, the one
 * error for a file that is neither, and what `emerald info MODEL` prints. */
#ifndef EM_MODEL_FILE_H
#define EM_MODEL_FILE_H

#include <stdbool.h>
#include <stdio.h>

#include "assets.h"
#include "error.h"

/* An extension Assimp imports (scene files are text files of any other name, .txt by
 * custom). */
bool em_is_model_file(const char *path);

/* A scene file is named *.txt, or starts (after blank lines and # comments) with a
 * [section] header; a file that cannot be read counts as one, so that the scene parser
 * reports it. */
bool em_looks_like_scene(const char *path);

/* Rewrites err (a failed import of path, taken for a model only because it is not a
 * scene) as the one error for a file that is neither. */
void em_model_not_a_scene(const char *path, em_error *err);

/* Meshes, triangles, materials and their maps, missing textures and bounds of the
 * model of assets (models[0]). */
void em_model_describe(const em_assets *assets, FILE *out);

#endif
