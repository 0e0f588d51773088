/* Models through Assimp: meshes and node transforms, generated normals and tangents (never
 * NaN), the original's material rules, texture slots, backslash paths, textures embedded
 * in the file, each texture file decoded once, and the errors for missing files. Bad input
 * (made here, at test time): textures that are missing, cut short, not files or too large
 * fall back to the default; models from memory that are empty, damaged, of the wrong
 * format, with invalid vertices or headers announcing more than they hold are refused
 * or keep only what is valid. */
#include <math.h>
#include <stdint.h>
#include <sys/stat.h>

#include "assets.h"
#include "output.h"
#include "render_util.h"
#include "scene.h"
#include "stb_image_write.h"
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

/* ---------------------------------------------------------------- bad textures */

/* A PNG signature and IHDR chunk claiming width x height, and nothing else. */
static void write_png_header(const char *name, uint32_t width, uint32_t height)
{
    unsigned char bytes[33] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n', 0, 0, 0, 13,
                               'I', 'H', 'D', 'R'};
    for (int i = 0; i < 4; i++) {
        bytes[16 + i] = (unsigned char)(width >> (24 - 8 * i));
        bytes[20 + i] = (unsigned char)(height >> (24 - 8 * i));
    }
    bytes[24] = 8; /* bit depth */
    bytes[25] = 6; /* RGBA */
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", folder, name);
    FILE *file = fopen(path, "wb");
    if (file) {
        fwrite(bytes, 1, sizeof bytes, file);
        fclose(file);
    }
}

static void cut_file(const char *name, int keep_percent)
{
    char path[1024];
    struct stat info;
    snprintf(path, sizeof path, "%s/%s", folder, name);
    if (stat(path, &info) == 0 && truncate(path, info.st_size * keep_percent / 100) != 0)
        printf("# cannot truncate %s\n", path);
}

static void write_jpeg(const char *name)
{
    unsigned char rgb[32 * 32 * 3];
    for (size_t i = 0; i < sizeof rgb; i++)
        rgb[i] = (unsigned char)(i * 7);
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", folder, name);
    stbi_write_jpg(path, 32, 32, 3, rgb, 90);
}

/* Loads a quad whose material's map_Kd is texture; the diffuse image index, or -2 when
 * the model does not load. */
static int diffuse_image_of(const char *texture)
{
    char mtl[1200];
    snprintf(mtl, sizeof mtl, "newmtl m\nmap_Kd %s\n", texture);
    write_text_file(folder, "bad-texture.mtl", mtl);
    write_text_file(folder, "bad-texture.obj",
                    "mtllib bad-texture.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\n"
                    "vt 0 1\nusemtl m\nf 1/1 2/2 3/3\n");
    em_scene scene;
    em_assets assets;
    em_error err = {0};
    em_warn_silence(1);
    int rc = load_scene_text("bad-texture.txt",
                             "[models]\nbad-texture.obj 0 0 0 | 0 0 0 | 1 | -1 0 | 0\n", &scene,
                             &assets, &err);
    em_warn_silence(0);
    /* the mesh's material: the importer may list a default material first */
    const em_model *model = rc == 0 ? &assets.models[0] : NULL;
    int material = model && model->mesh_count == 1 ? model->meshes[0].material : -1;
    int image = material >= 0 ? model->materials[material].diffuse_image : -2;
    em_assets_free(&assets);
    em_scene_free(&scene);
    return image;
}

static void test_bad_textures(void)
{
    char path[1024];
    write_png_header("claims-100000.png", 100000, 100000);
    write_png_header("claims-9000.png", 9000, 9000);     /* 309 MiB of RGBA: over 256 MiB */
    write_png_header("claims-20000x8.png", 20000, 8);    /* small, but over 16384 wide */
    write_texture("cut.png", 10, 20, 30);
    cut_file("cut.png", 60);
    write_jpeg("whole.jpg");
    write_jpeg("cut.jpg");
    cut_file("cut.jpg", 60);
    write_text_file(folder, "empty.png", "");
    snprintf(path, sizeof path, "%s/folder.png", folder);
    mkdir(path, 0777);
    snprintf(path, sizeof path, "%s/fifo.png", folder);
    int fifo = mkfifo(path, 0666);

    TAP_OK(diffuse_image_of("whole.jpg") >= 0, "a whole JPEG is decoded");
    static const char *const bad[] = {"missing.png", "claims-100000.png", "claims-9000.png",
                                      "claims-20000x8.png", "cut.png", "cut.jpg",
                                      "empty.png", "folder.png"};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++)
        TAP_OK(diffuse_image_of(bad[i]) == EM_NO_IMAGE,
               "texture %s: the model loads and the material keeps its default", bad[i]);
    if (fifo == 0)
        TAP_OK(diffuse_image_of("fifo.png") == EM_NO_IMAGE,
               "a FIFO named as a texture is not opened (no hang): the default");
    else
        printf("ok %d # SKIP mkfifo failed\n", ++tap_count);
}

/* ---------------------------------------------------------------- bad models, from memory */

/* A string literal and its length without the NUL. */
#define BYTES(literal) literal, sizeof literal - 1

/* em_assets_import_memory on text; returns its status, the model's triangle count in
 * *triangles (-1 after an error) and the error in err. */
static int import_text(const char *text, size_t size, const char *hint, long *triangles,
                       em_error *err)
{
    em_assets assets;
    memset(err, 0, sizeof *err);
    em_warn_silence(1);
    int rc = em_assets_import_memory(text, size, hint, "/nonexistent-emerald/m", &assets, err);
    em_warn_silence(0);
    *triangles = rc == 0 ? assets.models[0].triangle_count : -1;
    if (rc == 0 && !isfinite(assets.models[0].bounds_radius))
        *triangles = -2;
    em_assets_free(&assets);
    return rc;
}

static void expect_import_error(const char *what, const char *text, size_t size,
                                const char *hint, const char *words)
{
    long triangles;
    em_error err;
    int rc = import_text(text, size, hint, &triangles, &err);
    TAP_OK(rc != 0 && err.exit_code == EM_EXIT_INPUT && strstr(err.message, "/nonexistent-emerald/m") &&
               (!words || strstr(err.message, words)),
           "%s: an error naming the model%s%s: %s", what, words ? " and saying " : "",
           words ? words : "", err.message);
}

static void expect_triangles(const char *what, const char *text, const char *hint, long expected)
{
    long triangles;
    em_error err;
    int rc = import_text(text, strlen(text), hint, &triangles, &err);
    TAP_OK(rc == 0 && triangles == expected, "%s: %ld triangles kept (expected %ld)%s%s", what,
           triangles, expected, rc ? ": " : "", rc ? err.message : "");
}

static void test_bad_models(void)
{
    expect_triangles("a triangle from memory", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "obj", 1);
    expect_import_error("no data", BYTES(""), "obj", "no data");
    expect_import_error("empty OBJ text", BYTES("\n"), "obj", NULL);
    static const char garbage[] = "\x00\x01\x02\xff\xfe\x7f\x80\x1b\x00\xde\xad\xbe\xef";
    long triangles;
    em_error err;
    int rc = import_text(garbage, sizeof garbage, "obj", &triangles, &err);
    TAP_OK(rc != 0 || triangles == 0, "binary garbage as OBJ: refused or nothing to draw");
    expect_import_error("OBJ text with the PLY hint (an OBJ named .ply)",
                        BYTES("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), "ply", "magic");
    static const char png[] = "\x89PNG\r\n\x1a\n\0\0\0\rIHDR\0\0\0\x04\0\0\0\x04\x08\x06\0\0\0";
    rc = import_text(BYTES(png), "obj", &triangles, &err);
    TAP_OK(rc != 0 || triangles == 0, "PNG bytes as OBJ (a PNG named .obj): refused or nothing to draw");
    expect_import_error("a face index out of range",
                        BYTES("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"), "obj", "out of range");
    expect_import_error("a negative face index out of range",
                        BYTES("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -9\n"), "obj", "out of range");
    expect_import_error("vertices and no faces", BYTES("v 0 0 0\nv 1 0 0\nv 0 1 0\n"), "obj",
                        "no faces");
    expect_triangles("only points", "v 0 0 0\nv 1 0 0\nv 0 1 0\np 1 2 3\n", "obj", 0);
    expect_triangles("only lines", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2 3\n", "obj", 0);
    expect_triangles("NaN, infinite and 1e30 corners are skipped, the rest kept",
                     "v 0 0 0\nv 1 0 0\nv 0 1 0\nv nan 0 0\nv inf 0 0\nv 1e30 0 0\n"
                     "f 1 2 3\nf 1 2 4\nf 1 5 3\nf 6 2 3\n",
                     "obj", 1);
    static const char ply_cut[] = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n";
    expect_import_error("a PLY cut short in its header", BYTES(ply_cut), "ply",
                        "end_header");
    static const char ply_bomb[] = "ply\nformat ascii 1.0\nelement vertex 4000000000\n"
                                   "property float x\nend_header\n0\n";
    expect_import_error("a PLY announcing 4e9 vertices", BYTES(ply_bomb), "ply",
                        "announces 4000000000");
    static const char off_bomb[] = "OFF\n3 1000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
    expect_import_error("an OFF announcing 1e9 faces", BYTES(off_bomb), "off",
                        "announces 1000000000 faces");
    static const char glb_bomb[] = "glTF\x02\0\0\0\x40\0\0\0\xa0\x03\0\xe3JSON{}";
    expect_import_error("a GLB whose first chunk claims 3.8 GB", BYTES(glb_bomb), "glb",
                        "announces");
}

/* A glTF triangle whose material's base colour is an embedded PNG (a data URI). */
static int embedded_png_images(const unsigned char *png, size_t png_size)
{
    static const unsigned char geometry[] = {
        0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0x80, 0x3f, 0, 0, 0, 0, 0, 0, 0, 0,
        0, 0, 0, 0, 0, 0, 0x80, 0x3f, 0, 0, 0, 0, 0, 0, 1, 0, 2, 0};
    char *buffer = base64(geometry, sizeof geometry), *image = base64(png, png_size);
    char *json = malloc(strlen(image) + 2048);
    sprintf(json,
            "{\"asset\":{\"version\":\"2.0\"},\"scenes\":[{\"nodes\":[0]}],\"nodes\":[{\"mesh\":0}],"
            "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0},\"indices\":1,"
            "\"material\":0}]}],\"materials\":[{\"pbrMetallicRoughness\":{\"baseColorTexture\":"
            "{\"index\":0}}}],\"textures\":[{\"source\":0}],\"images\":[{\"uri\":"
            "\"data:image/png;base64,%s\"}],\"accessors\":[{\"bufferView\":0,\"componentType\":5126,"
            "\"count\":3,\"type\":\"VEC3\",\"max\":[1,1,0],\"min\":[0,0,0]},{\"bufferView\":1,"
            "\"componentType\":5123,\"count\":3,\"type\":\"SCALAR\"}],\"bufferViews\":[{\"buffer\":0,"
            "\"byteLength\":36},{\"buffer\":0,\"byteOffset\":36,\"byteLength\":6}],\"buffers\":[{"
            "\"byteLength\":42,\"uri\":\"data:application/octet-stream;base64,%s\"}]}",
            image, buffer);
    em_assets assets;
    em_error err = {0};
    em_warn_silence(1);
    int rc = em_assets_import_memory(json, strlen(json), "gltf", "/nonexistent-emerald/m.gltf",
                                     &assets, &err);
    em_warn_silence(0);
    int images = rc == 0 && assets.models[0].triangle_count == 1 ? assets.image_count : -1;
    em_assets_free(&assets);
    free(json);
    free(buffer);
    free(image);
    return images;
}

static void test_embedded_bad_texture(void)
{
    char path[1024];
    size_t size;
    write_texture("small.png", 1, 2, 3);
    snprintf(path, sizeof path, "%s/small.png", folder);
    unsigned char *png = (unsigned char *)read_whole(path, &size);
    TAP_OK(png && embedded_png_images(png, size) == 1, "an embedded PNG is decoded");
    write_png_header("embedded-huge.png", 100000, 100000);
    snprintf(path, sizeof path, "%s/embedded-huge.png", folder);
    free(png);
    png = (unsigned char *)read_whole(path, &size);
    TAP_OK(png && embedded_png_images(png, size) == 0,
           "an embedded PNG claiming 100000x100000 is refused; the model still loads");
    free(png);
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
    test_bad_textures();
    test_bad_models();
    test_embedded_bad_texture();
    remove_temp_folder(folder);
    return tap_done();
}
