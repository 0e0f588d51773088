/* material_rules: the numbers of a material read from the file (no textures): Ks, alpha
 * mode and cut-off, glTF's doubleSided, the glTF base colour factor, metallic and roughness factors and the
 * emissive factor, with the defaults where a file says nothing. The rules, and where
 * they differ from the original, are in man/emerald.1 (MATERIALS). */
#include "material_rules.h"

#include <assimp/GltfMaterial.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

em_material em_material_default(void)
{
    return (em_material){
        .diffuse_image = EM_NO_IMAGE,
        .specular_image = EM_NO_IMAGE,
        .normal_image = EM_NO_IMAGE,
        .diffuse_color = {1, 1, 1},
        .shininess = EM_DEFAULT_SHININESS,
        .specular_intensity = 1.0f,
        .emissive_image = EM_NO_IMAGE,
        .occlusion_image = EM_NO_IMAGE,
        .metallic_roughness_image = EM_NO_IMAGE,
        .metallic = 0.0f,
        .roughness = 1.0f,
        .alpha_source = EM_ALPHA_NONE,
        .opacity_image = EM_NO_IMAGE,
        .opacity = 1.0f,
        .alpha_cutoff = 0.5f,
        .double_sided = true,
    };
}

static float clamp01(float x)
{
    return isfinite(x) ? fminf(fmaxf(x, 0.0f), 1.0f) : 0.0f;
}

static bool read_float(const struct aiMaterial *source, const char *key, unsigned type,
                       unsigned index, float *value)
{
    float v = 0;
    unsigned count = 1;
    if (aiGetMaterialFloatArray(source, key, type, index, &v, &count) != AI_SUCCESS ||
        count < 1 || !isfinite(v))
        return false;
    *value = v;
    return true;
}

/* Shininess from Ns (or the file's shininess), divided by 3 as the original did; 0 or
 * none gives the original's default 86 / 3. */
static void read_shininess(const struct aiMaterial *source, em_material *material)
{
    float shininess = 0;
    if (!read_float(source, AI_MATKEY_SHININESS, &shininess) || !(shininess > 0))
        shininess = EM_DEFAULT_NS;
    material->shininess = EM_SHININESS_FROM_NS(shininess);
}

/* Ks as one intensity: its largest component. Assimp's own default material (a file
 * with no materials) keeps the original's 1. */
static void read_specular(const struct aiMaterial *source, em_material *material)
{
    struct aiString name;
    if (aiGetMaterialString(source, AI_MATKEY_NAME, &name) == AI_SUCCESS &&
        strcmp(name.data, AI_DEFAULT_MATERIAL_NAME) == 0)
        return;
    struct aiColor4D ks = {1, 1, 1, 1};
    if (aiGetMaterialColor(source, AI_MATKEY_COLOR_SPECULAR, &ks) == AI_SUCCESS)
        material->specular_intensity = clamp01(fmaxf(ks.r, fmaxf(ks.g, ks.b)));
}

/* glTF alphaMode: MASK cuts at alphaCutoff, BLEND (no sorted transparency here) is
 * treated as a mask at 0.5. */
static void read_alpha_mode(const struct aiMaterial *source, em_material *material)
{
    struct aiString mode;
    if (aiGetMaterialString(source, AI_MATKEY_GLTF_ALPHAMODE, &mode) != AI_SUCCESS)
        return;
    if (strcmp(mode.data, "MASK") == 0) {
        material->alpha_source = EM_ALPHA_BASE_COLOR;
        float cutoff = 0.5f;
        read_float(source, AI_MATKEY_GLTF_ALPHACUTOFF, &cutoff);
        material->alpha_cutoff = cutoff;
    } else if (strcmp(mode.data, "BLEND") == 0) {
        material->alpha_source = EM_ALPHA_BASE_COLOR;
        material->alpha_cutoff = 0.5f;
    }
}

/* glTF's doubleSided: false (its default) culls back faces, as the glTF specification
 * says. Only glTF materials (those with an alpha mode) are read: Assimp reports other
 * formats' flag (Collada's, 3DS's) as false for models drawn with both sides where they
 * were made, so those stay double-sided, as everything was in the original. */
static void read_sidedness(const struct aiMaterial *source, em_material *material)
{
    struct aiString mode;
    int two_sided = 1;
    unsigned count = 1;
    if (aiGetMaterialString(source, AI_MATKEY_GLTF_ALPHAMODE, &mode) == AI_SUCCESS &&
        aiGetMaterialIntegerArray(source, AI_MATKEY_TWOSIDED, &two_sided, &count) == AI_SUCCESS &&
        count == 1)
        material->double_sided = two_sided != 0;
}

/* A material with a metallic factor is a metallic-roughness (glTF) one: the base colour
 * factor tints its texture, and the Phong terms come from metallic and roughness. */
static void read_metallic_roughness(const struct aiMaterial *source, em_material *material)
{
    float metallic = 1.0f, roughness = 1.0f;
    if (!read_float(source, AI_MATKEY_METALLIC_FACTOR, &metallic))
        return;
    read_float(source, AI_MATKEY_ROUGHNESS_FACTOR, &roughness);
    material->metallic_roughness = true;
    material->metallic = clamp01(metallic);
    material->roughness = clamp01(roughness);
    struct aiColor4D base = {1, 1, 1, 1};
    if (aiGetMaterialColor(source, AI_MATKEY_BASE_COLOR, &base) == AI_SUCCESS) {
        material->diffuse_color[0] = clamp01(base.r);
        material->diffuse_color[1] = clamp01(base.g);
        material->diffuse_color[2] = clamp01(base.b);
        material->opacity = clamp01(base.a);
    }
}

static void read_emissive(const struct aiMaterial *source, em_material *material)
{
    struct aiColor4D emissive = {0, 0, 0, 1};
    aiGetMaterialColor(source, AI_MATKEY_COLOR_EMISSIVE, &emissive);
    float factors[3] = {emissive.r, emissive.g, emissive.b};
    for (int c = 0; c < 3; c++)
        material->emissive_color[c] = isfinite(factors[c]) ? fmaxf(factors[c], 0.0f) : 0.0f;
}

void em_material_read_factors(const struct aiMaterial *source, em_material *material)
{
    struct aiString name;
    if (aiGetMaterialString(source, AI_MATKEY_NAME, &name) == AI_SUCCESS)
        snprintf(material->name, sizeof material->name, "%.*s",
                 (int)sizeof material->name - 1, name.data); /* long names cut */
    struct aiColor4D diffuse = {1, 1, 1, 1};
    aiGetMaterialColor(source, AI_MATKEY_COLOR_DIFFUSE, &diffuse);
    material->diffuse_color[0] = diffuse.r;
    material->diffuse_color[1] = diffuse.g;
    material->diffuse_color[2] = diffuse.b;
    read_shininess(source, material);
    read_specular(source, material);
    read_alpha_mode(source, material);
    read_sidedness(source, material);
    read_metallic_roughness(source, material);
    read_emissive(source, material);
}
