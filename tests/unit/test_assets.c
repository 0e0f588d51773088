/* Models through Assimp: meshes and node transforms, generated normals and tangents (never
 * NaN), the original's material rules, texture slots, backslash paths, textures embedded
 * in the file, each texture file decoded once, and the errors for missing files. */
#include <math.h>
#include <sys/stat.h>

#include "assets.h"
#include "output.h"
#include "render_util.h"
#include "scene.h"
#include "tap.h"

static const char *folder;

static int load_scene_text(const char *name, const char *text, em_scene *scene,
                           em_assets *assets, em_error *err)
{
    char path[1024];
    write_text_file(folder, name, text);
    snprintf(path, sizeof path, "%s/%s", folder, name);
    memset(assets, 0, sizeof *assets);
    if (em_scene_load(path, scene, err) || em_scene_resolve_paths(scene, NULL, 0, err))
        return -1;
    return em_assets_load(scene, assets, err);
}

static void write_texture(const char *name, unsigned char r, unsigned char g, unsigned char b)
{
    unsigned char rgba[4 * 4 * 4];
    for (int i = 0; i < 16; i++) {
        rgba[4 * i] = r;
        rgba[4 * i + 1] = g;
        rgba[4 * i + 2] = b;
        rgba[4 * i + 3] = 255;
    }
    char path[1024];
    em_error err;
    snprintf(path, sizeof path, "%s/%s", folder, name);
    em_output_write_png_rgb8(path, rgba, 4, 4, NULL, &err);
}

/* Two groups (two meshes), no normals, one with UVs that are all the same point (no usable
 * tangent), materials that use every slot and rule. */
static const char MULTI_OBJ[] =
    "mtllib multi.mtl\n"
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 -1\nv 1 0 -1\n"
    "vt 0.5 0.5\n"
    "g first\nusemtl textured\nf 1/1 2/1 3/1\nf 1/1 3/1 4/1\n"
    "g second\nusemtl plain\nf 1 5 6\nf 1 6 2\n";

static const char MULTI_MTL[] =
    "newmtl textured\nNs 30\nmap_Kd sub\\diffuse.png\nmap_Ks specular.png\nmap_bump normal.png\n"
    "newmtl plain\nKd 0.25 0.5 0.75\nNs 0\nnorm normal.png\n";

static void test_materials_and_tangents(void)
{
    mkdir(strcat(strcpy((char[1024]){0}, folder), "/sub"), 0777);
    write_texture("sub/diffuse.png", 200, 10, 10);
    write_texture("specular.png", 90, 90, 90);
    write_texture("normal.png", 128, 128, 255);
    write_text_file(folder, "multi.obj", MULTI_OBJ);
    write_text_file(folder, "multi.mtl", MULTI_MTL);
    em_scene scene;
    em_assets assets;
    em_error err = {0};
    int rc = load_scene_text("multi.txt",
                             "[models]\nmulti.obj 0 0 0 | 0 0 0 | 1 | -1 0 | 0\n"
                             "multi.obj 0 0 0 | 5 0 0 | 2 | -1 0 | 0\n",
                             &scene, &assets, &err);
    TAP_OK(rc == 0, "a two-group OBJ loads: %s", rc ? err.message : "ok");
    if (rc) {
        em_assets_free(&assets);
        em_scene_free(&scene);
        return;
    }
    TAP_OK(assets.model_count == 1, "two instances of one file import it once");
    const em_model *model = &assets.models[0];
    TAP_OK(model->mesh_count == 2 && model->triangle_count == 4, "both groups are meshes: %d meshes, %ld triangles",
           model->mesh_count, model->triangle_count);
    TAP_OK(assets.image_count == 3, "three texture files, each decoded once (normal.png is used twice): %d",
           assets.image_count);

    int finite = 1, unit = 1, orthogonal = 1;
    for (int m = 0; m < model->mesh_count; m++)
        for (int v = 0; v < model->meshes[m].vertex_count; v++) {
            const em_vertex *x = &model->meshes[m].vertices[v];
            double nn = 0, tt = 0, nt = 0;
            for (int a = 0; a < 3; a++) {
                finite &= isfinite(x->normal[a]) && isfinite(x->tangent[a]);
                nn += x->normal[a] * x->normal[a];
                tt += x->tangent[a] * x->tangent[a];
                nt += x->normal[a] * x->tangent[a];
            }
            unit &= fabs(nn - 1) < 1e-4 && fabs(tt - 1) < 1e-4;
            orthogonal &= fabs(nt) < 1e-4;
        }
    TAP_OK(finite, "generated normals and degenerate tangents are finite");
    TAP_OK(unit && orthogonal, "every vertex has a unit normal and a unit tangent at right angles to it");
    const em_vertex *first = &model->meshes[0].vertices[0];
    TAP_NEAR(first->normal[2], 1.0, 1e-5, "a missing normal is generated flat: the quad faces +Z");

    const em_material *textured = NULL, *plain = NULL;
    for (int i = 0; i < model->material_count; i++) {
        const em_material *mat = &model->materials[i];
        if (mat->diffuse_image != EM_NO_IMAGE)
            textured = mat;
        else if (mat->normal_image != EM_NO_IMAGE)
            plain = mat;
    }
    TAP_OK(textured && textured->specular_image != EM_NO_IMAGE && textured->normal_image != EM_NO_IMAGE,
           "map_Kd (a backslash path), map_Ks and map_bump (HEIGHT slot) are all read");
    TAP_OK(plain && plain->normal_image != EM_NO_IMAGE, "a normal map in the NORMALS slot (norm) is read");
    if (textured)
        TAP_NEAR(textured->shininess, 10.0, 1e-5, "shininess is Ns / 3");
    if (plain) {
        TAP_NEAR(plain->shininess, 86.0 / 3.0, 1e-5, "Ns 0 gives the original's 86 / 3");
        TAP_NEAR(plain->diffuse_color[1], 0.5, 1e-6, "without a diffuse map the material's Kd is kept");
    }
    if (textured && textured->diffuse_image != EM_NO_IMAGE) {
        const em_texture *image = &assets.images[textured->diffuse_image];
        TAP_OK(image->width == 4 && image->pixels[0] == 200, "the diffuse texture is decoded (4x4, red %d)",
               image->pixels[0]);
    }
    em_assets_free(&assets);
    em_scene_free(&scene);
}

/* ---------------------------------------------------------------- shared models */

static char *read_whole(const char *path, size_t *size)
{
    FILE *file = fopen(path, "rb");
    if (!file)
        return NULL;
    fseek(file, 0, SEEK_END);
    long length = ftell(file);
    fseek(file, 0, SEEK_SET);
    char *data = malloc((size_t)length + 1);
    if (data && fread(data, 1, (size_t)length, file) != (size_t)length) {
        free(data);
        data = NULL;
    }
    fclose(file);
    if (data)
        data[length] = '\0';
    *size = (size_t)length;
    return data;
}

static char *base64(const unsigned char *data, size_t size)
{
    static const char digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    char *out = malloc((size + 2) / 3 * 4 + 1), *o = out;
    for (size_t i = 0; out && i < size; i += 3) {
        unsigned v = data[i] << 16 | (i + 1 < size ? data[i + 1] << 8 : 0) | (i + 2 < size ? data[i + 2] : 0);
        *o++ = digits[v >> 18 & 63];
        *o++ = digits[v >> 12 & 63];
        *o++ = i + 1 < size ? digits[v >> 6 & 63] : '=';
        *o++ = i + 2 < size ? digits[v & 63] : '=';
    }
    if (out)
        *o = '\0';
    return out;
}

/* Replaces the first `"uri" : "NAME"` value in json by a data URI of the file's bytes. */
static char *embed_uri(char *json, const char *name, const char *mime, const char *file_path)
{
    size_t size;
    unsigned char *bytes = (unsigned char *)read_whole(file_path, &size);
    char *encoded = bytes ? base64(bytes, size) : NULL;
    char *at = strstr(json, name);
    char *result = NULL;
    if (encoded && at) {
        size_t prefix = (size_t)(at - json);
        result = malloc(strlen(json) + strlen(encoded) + 64);
        sprintf(result, "%.*sdata:%s;base64,%s%s", (int)prefix, json, mime, encoded, at + strlen(name));
    }
    free(bytes);
    free(encoded);
    free(json);
    return result;
}

static void test_embedded_texture(const char *models)
{
    char gltf[1024], bin[1024], png[1024];
    snprintf(gltf, sizeof gltf, "%s/box-textured/BoxTextured.gltf", models);
    snprintf(bin, sizeof bin, "%s/box-textured/BoxTextured0.bin", models);
    snprintf(png, sizeof png, "%s/box-textured/CesiumLogoFlat.png", models);
    size_t size;
    char *json = read_whole(gltf, &size);
    json = json ? embed_uri(json, "BoxTextured0.bin", "application/octet-stream", bin) : NULL;
    json = json ? embed_uri(json, "CesiumLogoFlat.png", "image/png", png) : NULL;
    TAP_OK(json != NULL, "a glTF with its buffer and image embedded as data URIs is made");
    if (!json)
        return;
    write_text_file(folder, "embedded.gltf", json);
    free(json);
    em_scene scene;
    em_assets assets;
    em_error err = {0};
    int rc = load_scene_text("embedded.txt", "[models]\nembedded.gltf 0 0 0 | 0 0 0 | 1 | -1 0 | 0\n",
                             &scene, &assets, &err);
    TAP_OK(rc == 0 && assets.image_count == 1 && strchr(assets.images[0].name, '*'),
           "the texture embedded in the file is decoded: %s",
           rc ? err.message : assets.image_count ? assets.images[0].name : "no image");
    em_assets_free(&assets);
    em_scene_free(&scene);
}

static void test_shared_models(void)
{
    const char *models = "../shared/models";
    struct stat info;
    if (stat(models, &info) != 0) {
        printf("ok %d # SKIP ../shared/models is absent\n", ++tap_count);
        return;
    }
    char text[1024];
    em_scene scene;
    em_assets assets;
    em_error err = {0};
    snprintf(text, sizeof text, "[models]\n%s/%s/teapots/teapots.DAE 0 0 0 | 0 0 0 | 1 | -1 0 | 0\n",
             getenv("PWD"), models);
    em_warn_silence(1); /* teapots.DAE names a texture the test suite does not ship */
    int rc = load_scene_text("teapots.txt", text, &scene, &assets, &err);
    em_warn_silence(0);
    int distinct = rc == 0 && assets.models[0].mesh_count >= 2;
    for (int m = 1; distinct && m < assets.models[0].mesh_count; m++)
        distinct = fabsf(assets.models[0].meshes[m].bounds_center[0] -
                         assets.models[0].meshes[0].bounds_center[0]) > 1e-3f ||
                   fabsf(assets.models[0].meshes[m].bounds_center[2] -
                         assets.models[0].meshes[0].bounds_center[2]) > 1e-3f;
    TAP_OK(distinct, "teapots.DAE: each node's transform places its mesh apart from the others");
    em_assets_free(&assets);
    em_scene_free(&scene);

    snprintf(text, sizeof text, "[models]\n%s/%s/spider/spider.obj 0 0 0 | 0 0 0 | 1 | -1 0 | 0\n",
             getenv("PWD"), models);
    em_warn_silence(1);
    rc = load_scene_text("spider.txt", text, &scene, &assets, &err);
    em_warn_silence(0);
    int found = 0;
    for (int i = 0; rc == 0 && i < assets.image_count; i++)
        found |= strstr(assets.images[i].name, "SpiderTex.jpg") != NULL;
    TAP_OK(found, "spider.mtl's `map_Kd .\\SpiderTex.jpg` (a backslash path) is decoded");
    em_assets_free(&assets);
    em_scene_free(&scene);
    test_embedded_texture(models);
}

static void test_errors(void)
{
    em_scene scene;
    em_assets assets;
    em_error err = {0};
    write_text_file(folder, "garbage.obj", "this is not\n\x01\x02\x03 an OBJ file f f f\n");
    int rc = load_scene_text("garbage.txt", "[models]\ngarbage.obj 0 0 0 | 0 0 0 | 1 | -1 0 | 0\n",
                             &scene, &assets, &err);
    TAP_OK(rc != 0 || assets.models[0].mesh_count == 0,
           "a garbage model is an error or draws nothing, never a crash: %s", rc ? err.message : "no meshes");
    em_assets_free(&assets);
    em_scene_free(&scene);

    write_text_file(folder, "notex.obj", "mtllib notex.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl m\nf 1 2 3\n");
    write_text_file(folder, "notex.mtl", "newmtl m\nmap_Kd missing.png\n");
    em_warn_silence(1);
    rc = load_scene_text("notex.txt", "[models]\nnotex.obj 0 0 0 | 0 0 0 | 1 | -1 0 | 0\n", &scene, &assets, &err);
    em_warn_silence(0);
    TAP_OK(rc == 0 && assets.models[0].materials[0].diffuse_image == EM_NO_IMAGE,
           "a missing texture falls back to the default");
    em_assets_free(&assets);
    em_scene_free(&scene);

    write_text_file(folder, "empty.ply", "");
    rc = load_scene_text("empty.txt", "[models]\nempty.ply 0 0 0 | 0 0 0 | 1 | -1 0 | 0\n", &scene, &assets, &err);
    TAP_OK(rc != 0 && err.exit_code == EM_EXIT_INPUT && strstr(err.message, "empty.ply") &&
               strstr(err.message, "empty.txt:2:"),
           "an empty model file is an error naming it and the scene line: %s", err.message);
    em_assets_free(&assets);
    em_scene_free(&scene);
}

int main(void)
{
    folder = make_temp_folder();
    if (!folder) {
        TAP_OK(0, "cannot make a temporary folder");
        return tap_done();
    }
    test_materials_and_tangents();
    test_shared_models();
    test_errors();
    remove_temp_folder(folder);
    return tap_done();
}
