/* model_file: model files as input: telling them from scenes, the error for a file that
 * is neither, and what `emerald info MODEL` prints. */
#include "model_file.h"

#include <assimp/cimport.h>
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

bool em_is_model_file(const char *path)
{
    const char *dot = strrchr(path, '.');
    const char *slash = strrchr(path, '/');
    if (!dot || (slash && dot < slash) || strcasecmp(dot, ".txt") == 0)
        return false;
    return aiIsExtensionSupported(dot) == AI_TRUE;
}

bool em_looks_like_scene(const char *path)
{
    const char *dot = strrchr(path, '.');
    if (dot && !strchr(dot, '/') && strcasecmp(dot, ".txt") == 0)
        return true; /* the scene files' custom: their errors are the parser's */
    FILE *file = fopen(path, "rb");
    if (!file)
        return true;
    int c;
    bool comment = false;
    while ((c = fgetc(file)) != EOF) {
        if (comment) {
            comment = c != '\n';
            continue;
        }
        if (c == '#')
            comment = true;
        else if (!isspace(c))
            break;
    }
    fclose(file);
    return c == EOF || c == '[';
}

/* "cannot import model PATH: WHY" without what the message around it says already. */
static const char *import_reason(const char *message, const char *path)
{
    const char *at = strstr(message, "cannot import model ");
    if (!at || strncmp(at + 20, path, strlen(path)) != 0 || strncmp(at + 20 + strlen(path), ": ", 2))
        return message;
    return at + 20 + strlen(path) + 2;
}

void em_model_not_a_scene(const char *path, em_error *err)
{
    char reason[sizeof err->message];
    snprintf(reason, sizeof reason, "%s", import_reason(err->message, path));
    em_error_set(err, EM_EXIT_INPUT, path, 0, 0,
                 "neither a scene file (it does not start with a [section] header) nor a "
                 "model file Assimp can import (%s)",
                 reason);
}

/* ---------------------------------------------------------------- info */

static const char *image_name(const em_assets *assets, int image)
{
    return image == EM_NO_IMAGE ? NULL : assets->images[image].name;
}

static void print_map(FILE *out, const em_assets *assets, const char *what, int image)
{
    const char *name = image_name(assets, image);
    if (!name)
        return;
    fprintf(out, "      %s: %s%s", what, name, assets->images[image].has_alpha ? " (has alpha)" : "");
    int same_as = assets->images[image].same_as;
    if (same_as != EM_NO_IMAGE) /* stored once (scene/assets.c) */
        fprintf(out, " (the same pixels as %s)", assets->images[same_as].name);
    fprintf(out, "\n");
}

static void print_material(FILE *out, const em_assets *assets, int index, const em_material *m)
{
    fprintf(out, "  %d %s:", index, m->name[0] ? m->name : "(no name)");
    if (m->metallic_roughness)
        fprintf(out, " base colour (%g, %g, %g), metallic %g, roughness %g", m->diffuse_color[0],
               m->diffuse_color[1], m->diffuse_color[2], m->metallic, m->roughness);
    else
        fprintf(out, " Kd (%g, %g, %g), Ks %g, shininess %g", m->diffuse_color[0],
               m->diffuse_color[1], m->diffuse_color[2], m->specular_intensity, m->shininess);
    if (m->emissive_color[0] > 0 || m->emissive_color[1] > 0 || m->emissive_color[2] > 0)
        fprintf(out, ", emissive (%g, %g, %g)", m->emissive_color[0], m->emissive_color[1],
               m->emissive_color[2]);
    static const char *const alpha[] = {"opaque", "cut by its opacity map",
                                        "cut by its base colour alpha"};
    fprintf(out, ", %s", alpha[m->alpha_source]);
    if (m->alpha_source != EM_ALPHA_NONE)
        fprintf(out, " under %g", m->alpha_cutoff);
    fprintf(out, ", %s\n", m->double_sided ? "double-sided" : "single-sided");
    print_map(out, assets, "diffuse", m->diffuse_image);
    print_map(out, assets, "specular", m->specular_image);
    print_map(out, assets, "normal", m->normal_image);
    print_map(out, assets, "emissive", m->emissive_image);
    print_map(out, assets, "occlusion", m->occlusion_image);
    print_map(out, assets, "metallic-roughness", m->metallic_roughness_image);
    print_map(out, assets, "opacity", m->opacity_image);
}

static void print_bounds(FILE *out, const em_model *model)
{
    float low[3] = {INFINITY, INFINITY, INFINITY}, high[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (int m = 0; m < model->mesh_count; m++)
        for (int i = 0; i < model->meshes[m].index_count; i++)
            for (int a = 0; a < 3; a++) {
                float v = model->meshes[m].vertices[model->meshes[m].indices[i]].position[a];
                low[a] = fminf(low[a], v);
                high[a] = fmaxf(high[a], v);
            }
    if (model->mesh_count == 0) {
        fprintf(out, "bounds: none (no triangles)\n");
        return;
    }
    fprintf(out, "bounds: (%g, %g, %g) to (%g, %g, %g), size %g x %g x %g\n", low[0], low[1],
           low[2], high[0], high[1], high[2], high[0] - low[0], high[1] - low[1],
           high[2] - low[2]);
    fprintf(out, "bounding sphere: center (%g, %g, %g), radius %g\n", model->bounds_center[0],
           model->bounds_center[1], model->bounds_center[2], model->bounds_radius);
}

void em_model_describe(const em_assets *assets, FILE *out)
{
    const em_model *model = &assets->models[0];
    fprintf(out, "model: %s\n", model->path);
    fprintf(out, "meshes: %d\n", model->mesh_count);
    fprintf(out, "triangles: %ld\n", model->triangle_count);
    fprintf(out, "materials: %d\n", model->material_count);
    for (int i = 0; i < model->material_count; i++)
        print_material(out, assets, i, &model->materials[i]);
    int repeats = 0;
    for (int i = 0; i < assets->image_count; i++)
        repeats += assets->images[i].same_as != EM_NO_IMAGE;
    fprintf(out, "textures: %d images", assets->image_count);
    if (repeats > 0)
        fprintf(out, " (%d with the same pixels as another, stored once)", repeats);
    fprintf(out, ", %d missing\n", assets->missing_texture_count);
    for (int i = 0; i < assets->missing_texture_count; i++)
        fprintf(out, "  missing: %s\n", assets->missing_textures[i]);
    print_bounds(out, model);
}
