/* Real assets render right, with known answers through the real binary:
 *  - tangent handedness: two quads with mirrored texture coordinates and one tilted normal
 *    map give mirror-symmetric world normals (EXR normal AOV);
 *  - alpha cut-outs: a quad whose mask cuts away its left half shows the background
 *    there, in the beauty image, in forward mode and in the AOVs;
 *  - materials from the file: Ks scales the specular term, emission is added unlit. */
#include "camera.h"
#include "exr.h"
#include "render_util.h"
#include "stb_image_write.h"
#include "tap.h"

#define WIDTH 64
#define HEIGHT 32

static const char *folder;

static void write_rgba_png(const char *name, const unsigned char *rgba, int width, int height)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", folder, name);
    stbi_write_png(path, width, height, 4, rgba, width * 4); /* keeps the alpha */
}

static void write_uniform_png(const char *name, int r, int g, int b)
{
    unsigned char rgba[8 * 8 * 4];
    for (int i = 0; i < 8 * 8; i++) {
        rgba[4 * i] = (unsigned char)r;
        rgba[4 * i + 1] = (unsigned char)g;
        rgba[4 * i + 2] = (unsigned char)b;
        rgba[4 * i + 3] = 255;
    }
    write_rgba_png(name, rgba, 8, 8);
}

/* The pixel (x, y) (top row first) a world point falls in, camera at (0, 0, 10) looking
 * at the origin, as the scenes below have it. */
static void project(const float world[3], int *x, int *y)
{
    em_camera_params params = {{0, 0, 10}, {0, 0, 0}, EM_DEFAULT_FOV_DEGREES, 0.1f, 1000.0f,
                               (float)WIDTH / HEIGHT};
    em_camera camera;
    em_camera_build(&params, &camera);
    vec4 p = {world[0], world[1], world[2], 1}, clip;
    glm_mat4_mulv(camera.view_projection, p, clip);
    *x = (int)((clip[0] / clip[3] * 0.5 + 0.5) * WIDTH);
    *y = (int)((1.0 - (clip[1] / clip[3] * 0.5 + 0.5)) * HEIGHT);
}

static const char SCENE[] = "[camera]\nposition 0 0 10\nlook_at 0 0 0\n"
                            "[lights]\n0 0 6 | 0.8 0.8 0.8\n"
                            "[models]\n%s 0 0 0 | 0 0 0 | 1 | -1 0 | 0\n";

static void write_scene(const char *scene_name, const char *model)
{
    char text[1024];
    snprintf(text, sizeof text, SCENE, model);
    write_text_file(folder, scene_name, text);
}

/* ---------------------------------------------------------------- tangent handedness */

/* Two 2 x 2 quads facing +Z: the left one with u along +X, the right one its mirror
 * image, u along -X (as a symmetric model mirrors half its texture). v is +Y on both. */
static const char MIRRORED_OBJ[] =
    "mtllib mirrored.mtl\n"
    "v -3 -1 0\nv -1 -1 0\nv -1 1 0\nv -3 1 0\n"
    "v 1 -1 0\nv 3 -1 0\nv 3 1 0\nv 1 1 0\n"
    "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n"
    "usemtl surface\n"
    "f 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n"
    "f 5/2/1 6/1/1 7/4/1\nf 5/2/1 7/4/1 8/3/1\n";

static void test_mirrored_normal_map(void)
{
    /* tangent space (0.36, 0.48, 0.8): tilted towards +u and +v */
    write_uniform_png("tilted.png", 173, 189, 230);
    write_text_file(folder, "mirrored.obj", MIRRORED_OBJ);
    write_text_file(folder, "mirrored.mtl",
                    "newmtl surface\nKd 0.5 0.5 0.5\nNs 30\nmap_bump tilted.png\n");
    write_scene("mirrored.txt", "mirrored.obj");
    int rc = run_emerald("render %s/mirrored.txt -s %dx%d --ssao off -q --aov normal -o %s/n.exr",
                         folder, WIDTH, HEIGHT, folder);
    char path[1024];
    snprintf(path, sizeof path, "%s/n.exr", folder);
    em_image image = {0};
    em_error err = {0};
    TAP_OK(rc == 0 && em_exr_read(path, &image, &err) == 0,
           "the mirrored quads render to an EXR with a normal AOV (%d)", rc);
    int lx, ly, rx, ry;
    project((const float[]){-2, 0, 0}, &lx, &ly);
    project((const float[]){2, 0, 0}, &rx, &ry);
    double left[3], right[3];
    static const char *const axes[3] = {"N.X", "N.Y", "N.Z"};
    for (int a = 0; a < 3; a++) {
        left[a] = em_image_value(&image, axes[a], lx, ly);
        right[a] = em_image_value(&image, axes[a], rx, ry);
    }
    double texel[3] = {173 / 255.0 * 2 - 1, 189 / 255.0 * 2 - 1, 230 / 255.0 * 2 - 1};
    double length = sqrt(texel[0] * texel[0] + texel[1] * texel[1] + texel[2] * texel[2]);
    TAP_NEAR(left[0], texel[0] / length, 0.02, "left quad: N.X is the map's u tilt");
    TAP_NEAR(left[1], texel[1] / length, 0.02, "left quad: N.Y is the map's v tilt");
    TAP_NEAR(right[0], -left[0], 0.02, "mirrored quad: N.X mirrored (%.3f, %.3f)", right[0],
             left[0]);
    TAP_NEAR(right[1], left[1], 0.02,
             "mirrored quad: N.Y equal, the bitangent follows the handedness (%.3f, %.3f)",
             right[1], left[1]);
    TAP_NEAR(right[2], left[2], 0.02, "mirrored quad: N.Z equal");
    em_image_free(&image);
}

/* ---------------------------------------------------------------- alpha cut-outs */

/* An 8 x 8 RGBA texture: white, the left half with alpha left_alpha and the right half
 * opaque; grey (left black, right white) when grey is set, for an OBJ map_d. */
static void write_half_mask(const char *name, int left_alpha, int grey)
{
    unsigned char rgba[8 * 8 * 4];
    for (int i = 0; i < 8 * 8; i++) {
        int left = i % 8 < 4;
        int value = grey ? (left ? 0 : 255) : 255;
        rgba[4 * i] = rgba[4 * i + 1] = rgba[4 * i + 2] = (unsigned char)value;
        rgba[4 * i + 3] = (unsigned char)(grey || !left ? 255 : left_alpha);
    }
    write_rgba_png(name, rgba, 8, 8);
}

/* A 4 x 2 quad facing +Z, u along +X: its left half is x < 0. */
static const char HALF_OBJ[] =
    "mtllib %s\n"
    "v -2 -1 0\nv 2 -1 0\nv 2 1 0\nv -2 1 0\n"
    "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n"
    "usemtl surface\nf 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n";

/* Renders scene_name to an EXR with the given options and reads it. */
static int render_exr(const char *scene_name, const char *options, const char *exr_name,
                      em_image *image)
{
    int rc = run_emerald("render %s/%s -s %dx%d --ssao off -q %s -o %s/%s", folder, scene_name,
                         WIDTH, HEIGHT, options, folder, exr_name);
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", folder, exr_name);
    em_error err = {0};
    memset(image, 0, sizeof *image);
    return rc == 0 ? em_exr_read(path, image, &err) : -1;
}

/* Coverage (A) and an AOV's value at x = -1 (left half) and x = +1 (right half). */
static void expect_left_half_cut(const char *scene_name, const char *what)
{
    int lx, ly, rx, ry;
    project((const float[]){-1, 0, 0}, &lx, &ly);
    project((const float[]){1, 0, 0}, &rx, &ry);
    static const struct {
        const char *options, *mode, *channel;
        double covered; /* value of channel on the quad (the background gives 0) */
    } runs[] = {
        {"--aov albedo,normal", "deferred", "A", 1.0},
        {"--mode forward", "forward", "A", 1.0},
        {"--aov albedo,normal", "normal AOV", "N.Z", 1.0},
    };
    for (size_t r = 0; r < sizeof runs / sizeof runs[0]; r++) {
        em_image image;
        char exr[256];
        snprintf(exr, sizeof exr, "%s-%zu.exr", scene_name, r);
        TAP_OK(render_exr(scene_name, runs[r].options, exr, &image) == 0, "%s (%s) renders",
               what, runs[r].mode);
        TAP_NEAR(em_image_value(&image, runs[r].channel, lx, ly), 0.0, 1e-3,
                 "%s (%s): the left half is cut away (%s)", what, runs[r].mode, runs[r].channel);
        TAP_NEAR(em_image_value(&image, runs[r].channel, rx, ry), runs[r].covered, 1e-3,
                 "%s (%s): the right half is drawn (%s)", what, runs[r].mode, runs[r].channel);
        em_image_free(&image);
    }
}

static void write_half_obj(const char *obj_name, const char *mtl_name, const char *mtl_text)
{
    char obj[1024];
    snprintf(obj, sizeof obj, HALF_OBJ, mtl_name);
    write_text_file(folder, obj_name, obj);
    write_text_file(folder, mtl_name, mtl_text);
}

static void test_obj_masks(void)
{
    write_half_mask("grey_mask.png", 0, 1);
    write_half_mask("alpha_diffuse.png", 0, 0);
    write_half_obj("map_d.obj", "map_d.mtl",
                   "newmtl surface\nKd 0.5 0.5 0.5\nKs 1 1 1\nNs 30\nmap_d grey_mask.png\n");
    write_scene("map_d.txt", "map_d.obj");
    expect_left_half_cut("map_d.txt", "an OBJ map_d (grey: its red cuts)");
    write_half_obj("alpha.obj", "alpha.mtl",
                   "newmtl surface\nKs 1 1 1\nNs 30\nmap_Kd alpha_diffuse.png\n"
                   "map_d alpha_diffuse.png\n");
    write_scene("alpha.txt", "alpha.obj");
    expect_left_half_cut("alpha.txt", "an OBJ map_d naming the diffuse map (its alpha cuts)");
}

/* ---------------------------------------------------------------- repeated pictures */

/* Two 2 x 2 quads facing +Z, at x -3..-1 (material left) and 1..3 (material right). */
static const char TWO_QUADS_OBJ[] =
    "mtllib repeats.mtl\n"
    "v -3 -1 0\nv -1 -1 0\nv -1 1 0\nv -3 1 0\n"
    "v 1 -1 0\nv 3 -1 0\nv 3 1 0\nv 1 1 0\n"
    "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n"
    "usemtl left\nf 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n"
    "usemtl right\nf 5/1/1 6/2/1 7/3/1\nf 5/1/1 7/3/1 8/4/1\n";

/* One picture under two file names is stored once (scene/assets.c), with the uses of
 * both: the left quad's diffuse map (sRGB) and the right quad's normal map (linear) are
 * the same texels (173, 189, 230), as in test_mirrored_normal_map. */
static void test_repeated_pictures(void)
{
    write_uniform_png("picture.png", 173, 189, 230);
    write_uniform_png("copy.png", 173, 189, 230);
    write_text_file(folder, "repeats.obj", TWO_QUADS_OBJ);
    write_text_file(folder, "repeats.mtl",
                    "newmtl left\nKd 1 1 1\nmap_Kd picture.png\n"
                    "newmtl right\nKd 0.5 0.5 0.5\nmap_bump copy.png\n");
    TAP_OK(run_emerald("info %s/repeats.obj | grep -q 'copy.png (the same pixels as .*picture.png)'",
                       folder) == 0,
           "info: the copy is the same pixels as the picture");
    TAP_OK(run_emerald("info %s/repeats.obj | grep -q '^textures: 2 images (1 with the same pixels "
                       "as another, stored once), 0 missing$'", folder) == 0,
           "info: two images, one stored once");
    write_scene("repeats.txt", "repeats.obj");
    em_image image;
    TAP_OK(render_exr("repeats.txt", "--aov albedo,normal", "repeats.exr", &image) == 0,
           "the quads sharing one picture render");
    int lx, ly, rx, ry;
    project((const float[]){-2, 0, 0}, &lx, &ly);
    project((const float[]){2, 0, 0}, &rx, &ry);
    TAP_NEAR(em_image_value(&image, "albedo.R", lx, ly), srgb_decode(173 / 255.0), 0.01,
             "left quad: the picture as its diffuse map (sRGB)");
    TAP_NEAR(em_image_value(&image, "albedo.G", rx, ry), 0.5, 0.01, "right quad: its Kd");
    double x = 173 / 255.0 * 2 - 1, y = 189 / 255.0 * 2 - 1;
    TAP_NEAR(em_image_value(&image, "N.X", rx, ry), x, 0.02,
             "right quad: the copy as its normal map, x (linear)");
    TAP_NEAR(em_image_value(&image, "N.Y", rx, ry), y, 0.02,
             "right quad: the copy as its normal map, y (linear)");
    em_image_free(&image);
}

/* ---------------------------------------------------------------- glTF */

/* The quad of HALF_OBJ as glTF 2.0, buffer in half.bin: positions, normals, uvs (v up in
 * OBJ is v down in glTF: the texture's top row is v = 0), indices; its one node is
 * node_json. The quad's front face (counter-clockwise) faces +Z. */
static void write_half_gltf_node(const char *node_json, const char *material_json,
                                 const char *textures_json)
{
    float positions[12] = {-2, -1, 0, 2, -1, 0, 2, 1, 0, -2, 1, 0};
    float normals[12] = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
    float uvs[8] = {0, 1, 1, 1, 1, 0, 0, 0};
    unsigned short indices[6] = {0, 1, 2, 0, 2, 3};
    char path[1024];
    snprintf(path, sizeof path, "%s/half.bin", folder);
    FILE *bin = fopen(path, "wb");
    if (bin) {
        fwrite(positions, sizeof positions, 1, bin);
        fwrite(normals, sizeof normals, 1, bin);
        fwrite(uvs, sizeof uvs, 1, bin);
        fwrite(indices, sizeof indices, 1, bin);
        fclose(bin);
    }
    char json[4096];
    snprintf(json, sizeof json,
             "{\"asset\":{\"version\":\"2.0\"},\"scene\":0,\"scenes\":[{\"nodes\":[0]}],"
             "\"nodes\":[%s],"
             "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0,\"NORMAL\":1,"
             "\"TEXCOORD_0\":2},\"indices\":3,\"material\":0}]}],"
             "\"materials\":[%s],"
             "%s,"
             "\"buffers\":[{\"uri\":\"half.bin\",\"byteLength\":140}],"
             "\"bufferViews\":[{\"buffer\":0,\"byteOffset\":0,\"byteLength\":48},"
             "{\"buffer\":0,\"byteOffset\":48,\"byteLength\":48},"
             "{\"buffer\":0,\"byteOffset\":96,\"byteLength\":32},"
             "{\"buffer\":0,\"byteOffset\":128,\"byteLength\":12}],"
             "\"accessors\":["
             "{\"bufferView\":0,\"componentType\":5126,\"count\":4,\"type\":\"VEC3\","
             "\"min\":[-2,-1,0],\"max\":[2,1,0]},"
             "{\"bufferView\":1,\"componentType\":5126,\"count\":4,\"type\":\"VEC3\"},"
             "{\"bufferView\":2,\"componentType\":5126,\"count\":4,\"type\":\"VEC2\"},"
             "{\"bufferView\":3,\"componentType\":5123,\"count\":6,\"type\":\"SCALAR\"}]}",
             node_json, material_json, textures_json);
    write_text_file(folder, "half.gltf", json);
}

static void write_half_gltf_with(const char *material_json, const char *textures_json)
{
    write_half_gltf_node("{\"mesh\":0}", material_json, textures_json);
}

/* ... with one texture, mask.png */
static void write_half_gltf(const char *material_json)
{
    write_half_gltf_with(material_json,
                         "\"textures\":[{\"source\":0}],\"images\":[{\"uri\":\"mask.png\"}]");
}

/* alphaMode MASK with alphaCutoff 0.6: the left half's alpha 0.55 is cut (the default
 * cut-off 0.5 would keep it). Metallic 0, roughness 0.5: a = 0.25, shininess
 * 2 / a^2 - 2 = 30, specular F0 0.04; base colour factor 0.5 times the white texture;
 * emissive factor (0.25, 0.5, 0) added unlit. */
static void test_gltf_material(void)
{
    write_half_mask("mask.png", 140, 0);
    write_half_gltf("{\"pbrMetallicRoughness\":{\"baseColorFactor\":[0.5,0.5,0.5,1],"
                    "\"baseColorTexture\":{\"index\":0},\"metallicFactor\":0,"
                    "\"roughnessFactor\":0.5},\"emissiveFactor\":[0.25,0.5,0],"
                    "\"alphaMode\":\"MASK\",\"alphaCutoff\":0.6}");
    write_scene("gltf.txt", "half.gltf");
    expect_left_half_cut("gltf.txt", "glTF alphaMode MASK, alphaCutoff 0.6");
    em_image image;
    TAP_OK(render_exr("gltf.txt", "--aov albedo,specular,shininess,emission", "pbr.exr",
                      &image) == 0,
           "the glTF quad renders with its material AOVs");
    int x, y;
    project((const float[]){1, 0, 0}, &x, &y);
    TAP_NEAR(em_image_value(&image, "albedo.G", x, y), 0.5, 0.01,
             "base colour factor 0.5 times the white texture");
    TAP_NEAR(em_image_value(&image, "shininess.Y", x, y), 30.0, 0.1,
             "roughness 0.5: shininess 2 / a^2 - 2 = 30");
    TAP_NEAR(em_image_value(&image, "specular.Y", x, y), 0.04, 0.005, "metallic 0: specular F0 0.04");
    TAP_NEAR(em_image_value(&image, "emission.R", x, y), 0.25, 0.002, "emission AOV: R factor");
    TAP_NEAR(em_image_value(&image, "emission.G", x, y), 0.5, 0.002, "emission AOV: G factor");
    em_image_free(&image);
}

/* Data maps are stored with just the channels read (gpu/gpu_scene.c); they must read
 * back what the file holds: a metallic-roughness map alone (green and blue kept), the
 * same image as the occlusion map too (red, green and blue kept), and beside a normal map
 * of its size (both in one texture, the normal's red and green first). Its texels: red
 * 30, green 128 (roughness), blue 64 (metallic), over a base colour of white x 0.5. */
static void test_gltf_data_maps(void)
{
    write_uniform_png("white.png", 255, 255, 255);
    write_uniform_png("mr.png", 30, 128, 64);
    write_uniform_png("flat.png", 128, 128, 255);
    double roughness = 128 / 255.0, metallic = 64 / 255.0;
    double a = roughness * roughness > 0.03 ? roughness * roughness : 0.03;
    double shininess = 2 / (a * a) - 2, specular = 0.04 + (0.5 - 0.04) * metallic;
    static const char *const materials[3][2] = {
        {"", "a metallic-roughness map (2 channels kept)"},
        {",\"occlusionTexture\":{\"index\":1}", "an ORM map, also the occlusion map (3 kept)"},
        {",\"normalTexture\":{\"index\":2}", "a metallic-roughness map beside a normal map"}};
    int x, y;
    project((const float[]){1, 0, 0}, &x, &y);
    for (int m = 0; m < 3; m++) {
        char material[512];
        snprintf(material, sizeof material,
                 "{\"pbrMetallicRoughness\":{\"baseColorFactor\":[0.5,0.5,0.5,1],"
                 "\"baseColorTexture\":{\"index\":0},"
                 "\"metallicRoughnessTexture\":{\"index\":1}}%s}", materials[m][0]);
        write_half_gltf_with(material,
                             "\"textures\":[{\"source\":0},{\"source\":1},{\"source\":2}],"
                             "\"images\":[{\"uri\":\"white.png\"},{\"uri\":\"mr.png\"},"
                             "{\"uri\":\"flat.png\"}]");
        write_scene("maps.txt", "half.gltf");
        em_image image;
        char exr[32];
        snprintf(exr, sizeof exr, "maps%d.exr", m);
        TAP_OK(render_exr("maps.txt", "--aov specular,shininess,normal", exr, &image) == 0,
               "the quad with %s renders", materials[m][1]);
        TAP_NEAR(em_image_value(&image, "N.Z", x, y), 1.0, 0.001,
                 "%s: the normal +Z (no normal map, or a flat one)", materials[m][1]);
        TAP_NEAR(em_image_value(&image, "shininess.Y", x, y), shininess, 0.05,
                 "%s: roughness from green, shininess %.2f", materials[m][1], shininess);
        TAP_NEAR(em_image_value(&image, "specular.Y", x, y), specular, 0.004,
                 "%s: metallic from blue, specular %.4f", materials[m][1], specular);
        em_image_free(&image);
    }
}

/* Two models whose materials read one normal map (the same picture, stored once) beside
 * different metallic-roughness maps: the normal map's texture cannot hold both, so each
 * quad keeps its own roughness (gpu_scene.c packs a pair only where its two images are
 * read only together). */
static void test_gltf_shared_normal_map(void)
{
    write_uniform_png("flat.png", 128, 128, 255);
    static const struct {
        const char *model, *mr_image;
        unsigned char roughness;
        float x;
    } quads[2] = {{"left.gltf", "mr.png", 128, -2.5f}, {"right.gltf", "mr2.png", 200, 2.5f}};
    char scene[512] = "[camera]\nposition 0 0 10\nlook_at 0 0 0\n[models]\n";
    for (int q = 0; q < 2; q++) {
        write_uniform_png(quads[q].mr_image, 30, quads[q].roughness, 0);
        char images[256], from[1024], to[1024];
        snprintf(images, sizeof images,
                 "\"textures\":[{\"source\":0},{\"source\":1}],"
                 "\"images\":[{\"uri\":\"flat.png\"},{\"uri\":\"%s\"}]", quads[q].mr_image);
        write_half_gltf_with("{\"pbrMetallicRoughness\":{\"metallicRoughnessTexture\":"
                             "{\"index\":1}},\"normalTexture\":{\"index\":0}}",
                             images);
        snprintf(from, sizeof from, "%s/half.gltf", folder);
        snprintf(to, sizeof to, "%s/%s", folder, quads[q].model);
        TAP_OK(rename(from, to) == 0, "%s written", quads[q].model);
        size_t used = strlen(scene);
        snprintf(scene + used, sizeof scene - used, "%s 0 0 0 | %g 0 0 | 0.5 | -1 0 | 0\n",
                 quads[q].model, (double)quads[q].x);
    }
    write_text_file(folder, "shared.txt", scene);
    em_image image;
    TAP_OK(render_exr("shared.txt", "--aov shininess", "shared.exr", &image) == 0,
           "two quads sharing a normal map, each with its own metallic-roughness map, render");
    for (int q = 0; q < 2; q++) {
        double roughness = quads[q].roughness / 255.0, a = roughness * roughness;
        double shininess = 2 / (a * a) - 2;
        int x, y;
        project((const float[]){quads[q].x, 0, 0}, &x, &y);
        TAP_NEAR(em_image_value(&image, "shininess.Y", x, y), shininess, 0.05 * shininess,
                 "%s: its own roughness %.3f, shininess %.2f", quads[q].model, roughness,
                 shininess);
    }
    em_image_free(&image);
}

/* glTF's doubleSided: a single-sided quad (the default) seen from behind is not drawn,
 * a double-sided one is, and so is an OBJ quad (the original drew every back face). A
 * node scaled by -1 along x turns the corners clockwise, which glTF says keeps the face
 * in front: seen from +Z the mirrored quad is drawn, and from behind it is not. */
static void test_gltf_sides(void)
{
    static const struct {
        const char *node, *material, *model, *what;
        float camera_z;
        double coverage;
    } cases[] = {
        {"{\"mesh\":0}", "{}", "half.gltf", "single-sided glTF quad, from the front", 10, 1},
        {"{\"mesh\":0}", "{}", "half.gltf", "single-sided glTF quad, from behind", -10, 0},
        {"{\"mesh\":0}", "{\"doubleSided\":true}", "half.gltf",
         "double-sided glTF quad, from behind", -10, 1},
        {"{\"mesh\":0,\"scale\":[-1,1,1]}", "{}", "half.gltf",
         "mirrored single-sided glTF quad, from the front", 10, 1},
        {"{\"mesh\":0,\"scale\":[-1,1,1]}", "{}", "half.gltf",
         "mirrored single-sided glTF quad, from behind", -10, 0},
        {NULL, NULL, "sides.obj", "OBJ quad, from behind", -10, 1},
    };
    write_half_obj("sides.obj", "sides.mtl", "newmtl surface\nKd 0.5 0.5 0.5\n");
    static const char *const modes[2] = {"--aov albedo", "--mode forward"};
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        if (cases[c].node)
            write_half_gltf_node(cases[c].node, cases[c].material, "\"images\":[]");
        char scene[512];
        snprintf(scene, sizeof scene,
                 "[camera]\nposition 0 0 %g\nlook_at 0 0 0\n[lights]\n0 0 6 | 0.8 0.8 0.8\n"
                 "[models]\n%s 0 0 0 | 0 0 0 | 1 | -1 0 | 0\n",
                 (double)cases[c].camera_z, cases[c].model);
        write_text_file(folder, "sides.txt", scene);
        for (int m = 0; m < 2; m++) {
            em_image image;
            TAP_OK(render_exr("sides.txt", modes[m], "sides.exr", &image) == 0, "%s renders (%s)",
                   cases[c].what, modes[m]);
            TAP_NEAR(em_image_value(&image, "A", WIDTH / 2, HEIGHT / 2), cases[c].coverage, 1e-3,
                     "%s: %s (%s)", cases[c].what, cases[c].coverage > 0 ? "drawn" : "culled",
                     modes[m]);
            em_image_free(&image);
        }
    }
}

/* A glTF occlusion map alone (no emission) darkens the lit image by its red channel:
 * without lights the quad shows ambient x albedo x occlusion, so the map (64 / 255)
 * scales it by exactly that. */
static void test_gltf_occlusion(void)
{
    write_uniform_png("occlusion.png", 64, 255, 255);
    static const char *const materials[2] = {
        "{\"pbrMetallicRoughness\":{\"baseColorFactor\":[0.5,0.5,0.5,1]}}",
        "{\"pbrMetallicRoughness\":{\"baseColorFactor\":[0.5,0.5,0.5,1]},"
        "\"occlusionTexture\":{\"index\":0}}"};
    double red[2] = {0, 0};
    int x, y;
    project((const float[]){1, 0, 0}, &x, &y);
    for (int m = 0; m < 2; m++) {
        write_half_gltf_with(materials[m], "\"textures\":[{\"source\":0}],"
                                           "\"images\":[{\"uri\":\"occlusion.png\"}]");
        write_text_file(folder, "dark.txt",
                        "[camera]\nposition 0 0 10\nlook_at 0 0 0\n"
                        "[models]\nhalf.gltf 0 0 0 | 0 0 0 | 1 | -1 0 | 0\n");
        em_image image;
        TAP_OK(render_exr("dark.txt", "", "dark.exr", &image) == 0, "the quad renders %s",
               m ? "with an occlusion map" : "without one");
        red[m] = em_image_value(&image, "R", x, y);
        em_image_free(&image);
    }
    TAP_NEAR(red[1] / (red[0] > 0 ? red[0] : 1), 64 / 255.0, 0.01,
             "the occlusion map scales the ambient light by its red (%.4f / %.4f)", red[1], red[0]);
}

/* ---------------------------------------------------------------- OBJ Ks and Ke */

/* Kd 0 and no lights: the beauty is the emission alone, in both modes. Ks 0: no specular
 * (the original took the diffuse colour's red instead); Ks 0.5 halves the original's. */
static void test_obj_factors(void)
{
    write_half_obj("ke.obj", "ke.mtl", "newmtl surface\nKd 0 0 0\nKs 0 0 0\nKe 0.5 0.25 0\n");
    write_text_file(folder, "ke.txt",
                    "[camera]\nposition 0 0 10\nlook_at 0 0 0\n"
                    "[models]\nke.obj 0 0 0 | 0 0 0 | 1 | -1 0 | 0\n");
    int x, y;
    project((const float[]){1, 0, 0}, &x, &y);
    const char *modes[2] = {"--aov specular", "--mode forward"};
    for (int m = 0; m < 2; m++) {
        em_image image;
        char exr[64];
        snprintf(exr, sizeof exr, "ke%d.exr", m);
        TAP_OK(render_exr("ke.txt", modes[m], exr, &image) == 0, "the Ke quad renders (%s)",
               modes[m]);
        TAP_NEAR(em_image_value(&image, "R", x, y), 0.5, 0.002, "Ke is added unlit: R (%s)", modes[m]);
        TAP_NEAR(em_image_value(&image, "G", x, y), 0.25, 0.002, "Ke is added unlit: G (%s)", modes[m]);
        if (m == 0)
            TAP_NEAR(em_image_value(&image, "specular.Y", x, y), 0.0, 1e-4, "Ks 0: no specular");
        em_image_free(&image);
    }
    write_half_obj("ks.obj", "ks.mtl", "newmtl surface\nKd 0.5 0.5 0.5\nKs 0.5 0.5 0.5\nNs 0\n");
    write_scene("ks.txt", "ks.obj");
    em_image image;
    TAP_OK(render_exr("ks.txt", "--aov specular,shininess", "ks.exr", &image) == 0,
           "the Ks 0.5 quad renders");
    TAP_NEAR(em_image_value(&image, "specular.Y", x, y), 0.5 * srgb_encode(0.5), 0.005,
             "Ks 0.5 scales the original's specular (the stored diffuse red)");
    TAP_NEAR(em_image_value(&image, "shininess.Y", x, y), 86.0 / 3.0, 0.05,
             "Ns 0: the original's 86 / 3");
    em_image_free(&image);
}

/* ---------------------------------------------------------------- model tone map */

/* Pixels of a PNG with red at 255 (the duck is yellow), or -1. */
static long clipped_pixels(const char *png_name)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", folder, png_name);
    test_image image;
    if (read_png_rgb(path, &image))
        return -1;
    long count = 0;
    for (int y = 0; y < image.height; y++)
        for (int x = 0; x < image.width; x++)
            count += pixel_at(&image, x, y)[0] == 255;
    free(image.rgb);
    return count;
}

/* A model render's default tone map keeps the light rig's highlights; the clamp of
 * --tonemap none (the scenes' default) clips them. */
static void test_model_tonemap(void)
{
    const char *duck = "../shared/models/duck/duck.dae";
    int rc = run_emerald("render %s -s 160x90 -q -o %s/duck_default.png", duck, folder) |
             run_emerald("render %s -s 160x90 -q --tonemap none -o %s/duck_none.png", duck,
                         folder);
    TAP_OK(rc == 0, "the duck renders with the default and with --tonemap none");
    long clamped = clipped_pixels("duck_none.png"), mapped = clipped_pixels("duck_default.png");
    TAP_OK(clamped > 200, "--tonemap none clips the duck's highlights (%ld pixels)", clamped);
    TAP_OK(mapped == 0, "a model render's default tone map clips none (%ld pixels)", mapped);
}

int main(void)
{
    folder = make_temp_folder();
    if (!folder) {
        TAP_OK(0, "cannot make a temporary folder");
        return tap_done();
    }
    test_mirrored_normal_map();
    test_obj_masks();
    test_gltf_material();
    test_gltf_data_maps();
    test_gltf_shared_normal_map();
    test_gltf_sides();
    test_gltf_occlusion();
    test_repeated_pictures();
    test_obj_factors();
    test_model_tonemap();
    remove_temp_folder(folder);
    return tap_done();
}
