/* model_file: model files as input: detection, one-model scenes, `emerald info MODEL`. */
#include "model_file.h"

#include <assimp/cimport.h>
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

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

int em_model_scene(const char *path, bool z_up, em_scene *scene)
{
    memset(scene, 0, sizeof *scene);
    if (access(path, R_OK) != 0) {
        fprintf(stderr, "emerald: error: %s: cannot read the model file\n", path);
        return EM_EXIT_INPUT;
    }
    scene->file_path = strdup(path);
    scene->folder = strdup(".");
    scene->instances = calloc(1, sizeof *scene->instances);
    if (!scene->file_path || !scene->folder || !scene->instances) {
        em_scene_free(scene);
        fprintf(stderr, "emerald: error: out of memory\n");
        return EM_EXIT_INPUT;
    }
    scene->instance_count = 1;
    em_instance_def *instance = scene->instances;
    instance->model_path = strdup(path);
    instance->resolved_path = strdup(path);
    instance->scale = 1.0f;
    instance->anim_id = -1;
    /* Rx(-rx) with rx = pi/2 turns +Z to +Y */
    instance->rotation[0] = z_up ? (float)M_PI_2 : 0.0f;
    return instance->model_path && instance->resolved_path ? 0 : EM_EXIT_INPUT;
}

/* "cannot import model PATH: WHY" without what the message around it says already. */
static const char *import_reason(const char *message, const char *path)
{
    const char *at = strstr(message, "cannot import model ");
    if (!at || strncmp(at + 20, path, strlen(path)) != 0 || strncmp(at + 20 + strlen(path), ": ", 2))
        return message;
    return at + 20 + strlen(path) + 2;
}

int em_model_load(const em_scene *scene, bool known_extension, em_assets *assets)
{
    em_error err = {0};
    if (em_assets_load(scene, assets, &err) == 0)
        return 0;
    em_assets_free(assets);
    if (known_extension)
        em_error_print(&err);
    else
        fprintf(stderr,
                "emerald: error: %s: neither a scene file (it does not start with a "
                "[section] header) nor a model file Assimp can import (%s)\n",
                scene->file_path, import_reason(err.message, scene->file_path));
    return EM_EXIT_INPUT;
}

/* ---------------------------------------------------------------- info */

static const char *image_name(const em_assets *assets, int image)
{
    return image == EM_NO_IMAGE ? NULL : assets->images[image].name;
}

static void print_map(const em_assets *assets, const char *what, int image)
{
    const char *name = image_name(assets, image);
    if (name)
        printf("      %s: %s%s\n", what, name,
               assets->images[image].has_alpha ? " (has alpha)" : "");
}

static void print_material(const em_assets *assets, int index, const em_material *m)
{
    printf("  %d %s:", index, m->name[0] ? m->name : "(no name)");
    if (m->metallic_roughness)
        printf(" base colour (%g, %g, %g), metallic %g, roughness %g", m->diffuse_color[0],
               m->diffuse_color[1], m->diffuse_color[2], m->metallic, m->roughness);
    else
        printf(" Kd (%g, %g, %g), Ks %g, shininess %g", m->diffuse_color[0],
               m->diffuse_color[1], m->diffuse_color[2], m->specular_intensity, m->shininess);
    if (m->emissive_color[0] > 0 || m->emissive_color[1] > 0 || m->emissive_color[2] > 0)
        printf(", emissive (%g, %g, %g)", m->emissive_color[0], m->emissive_color[1],
               m->emissive_color[2]);
    static const char *const alpha[] = {"opaque", "cut by its opacity map",
                                        "cut by its base colour alpha"};
    printf(", %s", alpha[m->alpha_source]);
    if (m->alpha_source != EM_ALPHA_NONE)
        printf(" under %g", m->alpha_cutoff);
    printf("\n");
    print_map(assets, "diffuse", m->diffuse_image);
    print_map(assets, "specular", m->specular_image);
    print_map(assets, "normal", m->normal_image);
    print_map(assets, "emissive", m->emissive_image);
    print_map(assets, "occlusion", m->occlusion_image);
    print_map(assets, "metallic-roughness", m->metallic_roughness_image);
    print_map(assets, "opacity", m->opacity_image);
}

static void print_bounds(const em_model *model)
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
        printf("bounds: none (no triangles)\n");
        return;
    }
    printf("bounds: (%g, %g, %g) to (%g, %g, %g), size %g x %g x %g\n", low[0], low[1],
           low[2], high[0], high[1], high[2], high[0] - low[0], high[1] - low[1],
           high[2] - low[2]);
    printf("bounding sphere: center (%g, %g, %g), radius %g\n", model->bounds_center[0],
           model->bounds_center[1], model->bounds_center[2], model->bounds_radius);
}

int em_model_info(const char *path)
{
    em_scene scene;
    em_assets assets;
    int status = em_model_scene(path, false, &scene);
    if (status == 0)
        status = em_model_load(&scene, em_is_model_file(path), &assets);
    if (status) {
        em_scene_free(&scene);
        return status;
    }
    const em_model *model = &assets.models[0];
    printf("model: %s\n", model->path);
    printf("meshes: %d\n", model->mesh_count);
    printf("triangles: %ld\n", model->triangle_count);
    printf("materials: %d\n", model->material_count);
    for (int i = 0; i < model->material_count; i++)
        print_material(&assets, i, &model->materials[i]);
    printf("textures: %d images, %d missing\n", assets.image_count,
           assets.missing_texture_count);
    for (int i = 0; i < assets.missing_texture_count; i++)
        printf("  missing: %s\n", assets.missing_textures[i]);
    print_bounds(model);
    em_assets_free(&assets);
    em_scene_free(&scene);
    return 0;
}
