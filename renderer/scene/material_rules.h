/* material_rules: a material's numbers from the file (Ks, Ns, alpha mode and cut-off,
 * glTF base colour, metallic, roughness and emissive factors), without its textures,
 * which assets.c finds and decodes. */
#ifndef EM_MATERIAL_RULES_H
#define EM_MATERIAL_RULES_H

#include <assimp/material.h>

#include "assets.h"

/* Fills every number of material from source; leaves its images alone. */
void em_material_read_factors(const struct aiMaterial *source, em_material *material);

#endif
