/* The AOVs of issue 14 through the real binary, with known answers: id channels (UINT,
 * numbered in scene order, a manifest in the EXR header and beside PNG files, stable
 * false colours), motion vectors (P of frame N reprojected with frame N+1's worldToNDC
 * and model matrices), transparent frames, Cryptomatte layers, and the ssao AOV as the
 * box blur of ssao-raw everywhere.
 *
 * The scene: one model of two unit quads side by side (mesh "left" of material "red",
 * mesh "right" of material "blue"), instanced twice, one above the other, seen from 10
 * units in front. */
#include <math.h>
#include <murmurhash.h>
#include <openexr.h>

#include "cryptomatte.h"
#include "exr.h"
#include "job.h"
#include "render_util.h"
#include "tap.h"

#define SIZE 64

static const char *folder;

static const char PAIR_OBJ[] =
    "mtllib pair.mtl\n"
    "v -1.5 -0.5 0\nv -0.5 -0.5 0\nv -0.5 0.5 0\nv -1.5 0.5 0\n"
    "v 0.5 -0.5 0\nv 1.5 -0.5 0\nv 1.5 0.5 0\nv 0.5 0.5 0\nvn 0 0 1\n"
    "o left\nusemtl red\nf 1//1 2//1 3//1\nf 1//1 3//1 4//1\n"
    "o right\nusemtl blue\nf 5//1 6//1 7//1\nf 5//1 7//1 8//1\n";

/* Three quads, the outer two red, the middle one blue: three meshes, two materials. */
static const char TRIO_OBJ[] =
    "mtllib pair.mtl\n"
    "v -1.5 -0.5 0\nv -0.5 -0.5 0\nv -0.5 0.5 0\nv -1.5 0.5 0\n"
    "v -0.4 -0.5 0\nv 0.4 -0.5 0\nv 0.4 0.5 0\nv -0.4 0.5 0\n"
    "v 0.5 -0.5 0\nv 1.5 -0.5 0\nv 1.5 0.5 0\nv 0.5 0.5 0\nvn 0 0 1\n"
    "o left\nusemtl red\nf 1//1 2//1 3//1\nf 1//1 3//1 4//1\n"
    "o middle\nusemtl blue\nf 5//1 6//1 7//1\nf 5//1 7//1 8//1\n"
    "o right\nusemtl red\nf 9//1 10//1 11//1\nf 9//1 11//1 12//1\n";

/* The pair above, the trio below: a second model numbers its meshes and materials after
 * the first's. */
static const char MIXED_SCENE[] =
    "[camera]\nposition 0 0 10\nlook_at 0 0 0\n"
    "[lights]\n0 0 6 | 1 1 1\n"
    "[models]\npair.obj 0 0 0 | 0 1.2 0 | 1 | -1 0 | 0\ntrio.obj 0 0 0 | 0 -1.2 0 | 1 | -1 0 | 0\n";

static const char PAIR_MTL[] = "newmtl red\nKd 0.8 0.1 0.1\nnewmtl blue\nKd 0.1 0.1 0.8\n";

/* Instance 1 above (y = 1.2), instance 2 below (y = -1.2). */
static const char STILL_SCENE[] =
    "[camera]\nposition 0 0 10\nlook_at 0 0 0\n"
    "[lights]\n0 0 6 | 1 1 1\n"
    "[models]\npair.obj 0 0 0 | 0 1.2 0 | 1 | -1 0 | 0\npair.obj 0 0 0 | 0 -1.2 0 | 1 | -1 0 | 0\n";

/* The camera circles in the plane z = 10 looking at the origin, and instance 2 follows a
 * loop of its own: camera and model motion at once. */
static const char MOVING_SCENE[] =
    "[animations]\n2 0 10 | 0 2 10 | -2 0 10 | 0 -2 10 | 2\n"
    "0.8 -1.2 0 | 0 -0.4 0.5 | -0.8 -1.2 0 | 0 -2 -0.5 | 1\n"
    "[camera]\nposition 0 0 10\nlook_at 0 0 0\n"
    "[camera_animation]\n0 0 | -1 0\n"
    "[lights]\n0 0 6 | 1 1 1\n"
    "[models]\npair.obj 0 0 0 | 0 1.2 0 | 1 | -1 0 | 0\npair.obj 0 0 0 | 0 -1.2 0 | 1 | 1 0 | 0\n";

static int render(const char *scene, const char *arguments)
{
    return run_emerald("render %s/%s -s %dx%d --ssao off -q %s", folder, scene, SIZE, SIZE,
                       arguments);
}

static int load_exr(const char *name, em_image *image)
{
    char path[1024];
    em_error err = {0};
    snprintf(path, sizeof path, "%s/%s", folder, name);
    int rc = em_exr_read(path, image, &err);
    if (rc)
        printf("# %s\n", err.message);
    return rc;
}

/* -1 where the channel is missing: no id, motion or coverage is negative */
static float at(const em_image *image, const char *channel, int x, int y)
{
    float value = em_image_value(image, channel, x, y);
    return isnan(value) ? -1.0f : value;
}

/* exrheader lists channels as "    NAME, 32-bit unsigned integer, sampling 1 1". */
static int channel_type_is(const char *file, const char *channel, const char *type)
{
    char command[1024];
    snprintf(command, sizeof command, "exrheader %s/%s | grep -q -- '^ *%s, %s'", folder, file,
             channel, type);
    return system(command) == 0;
}

/* A string attribute of an EXR header, through OpenEXRCore (NULL when absent). */
static char *exr_string(const char *name, const char *attribute)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", folder, name);
    exr_context_t context = NULL;
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    if (exr_start_read(&context, path, &init) != EXR_ERR_SUCCESS)
        return NULL;
    int32_t length = 0;
    const char *value = NULL;
    char *copy = NULL;
    if (exr_attr_get_string(context, 0, attribute, &length, &value) == EXR_ERR_SUCCESS && value)
        copy = strndup(value, (size_t)length);
    exr_finish(&context);
    return copy;
}

static int exr_matrix(const char *name, const char *attribute, float out[16])
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", folder, name);
    exr_context_t context = NULL;
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    if (exr_start_read(&context, path, &init) != EXR_ERR_SUCCESS)
        return -1;
    exr_attr_m44f_t m;
    exr_result_t rc = exr_attr_get_m44f(context, 0, attribute, &m);
    exr_finish(&context);
    memcpy(out, m.m, sizeof m.m);
    return rc == EXR_ERR_SUCCESS ? 0 : -1;
}

static char *read_text(const char *name)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", folder, name);
    FILE *file = fopen(path, "r");
    if (!file)
        return NULL;
    static char text[65536];
    size_t n = fread(text, 1, sizeof text - 1, file);
    text[n] = 0;
    fclose(file);
    return text;
}

/* ---------------------------------------------------------------- ids */

/* Pixels: the quads' centres are at x = -1 and x = 1, y = +-1.2: 10 units away under a
 * vertical field of view of 58.31 degrees (half-height 5.58), 64 pixels across. */
enum { LEFT_X = 26, RIGHT_X = 37, TOP_Y = 25, BOTTOM_Y = 38 };

static void test_id_channels(void)
{
    TAP_OK(render("still.txt", "--aov instance,mesh,material -o ${T}/ids.exr") == 0,
           "--aov instance,mesh,material renders an EXR");
    TAP_OK(channel_type_is("ids.exr", "id.instance", "32-bit unsigned integer") &&
               channel_type_is("ids.exr", "id.mesh", "32-bit unsigned integer") &&
               channel_type_is("ids.exr", "id.material", "32-bit unsigned integer"),
           "id.instance, id.mesh, id.material are UINT channels");
    em_image image;
    if (load_exr("ids.exr", &image)) {
        TAP_OK(0, "the id EXR reads back");
        return;
    }
    struct { int x, y; float instance, mesh, material; const char *what; } known[] = {
        {LEFT_X, TOP_Y, 1, 1, 1, "instance 1, left quad: mesh 1, red (material 1)"},
        {RIGHT_X, TOP_Y, 1, 2, 2, "instance 1, right quad: mesh 2, blue (material 2)"},
        {LEFT_X, BOTTOM_Y, 2, 1, 1, "instance 2, left quad: mesh 1, material 1"},
        {RIGHT_X, BOTTOM_Y, 2, 2, 2, "instance 2, right quad: mesh 2, material 2"},
        {32, 32, 0, 0, 0, "between the quads: background, 0"},
        {2, 2, 0, 0, 0, "a corner: background, 0"},
    };
    for (size_t i = 0; i < sizeof known / sizeof known[0]; i++)
        TAP_OK(at(&image, "id.instance", known[i].x, known[i].y) == known[i].instance &&
                   at(&image, "id.mesh", known[i].x, known[i].y) == known[i].mesh &&
                   at(&image, "id.material", known[i].x, known[i].y) == known[i].material,
               "(%d,%d) %s: got %g %g %g", known[i].x, known[i].y, known[i].what,
               at(&image, "id.instance", known[i].x, known[i].y),
               at(&image, "id.mesh", known[i].x, known[i].y),
               at(&image, "id.material", known[i].x, known[i].y));
    em_image_free(&image);
    char *manifest = exr_string("ids.exr", "emerald:ids");
    TAP_OK(manifest && strstr(manifest, "{\"id\": 1, \"model\": ") &&
               strstr(manifest, "\"name\": \"pair.obj#2\"") &&
               strstr(manifest, "\"mesh\": \"left\"") && strstr(manifest, "\"mesh\": \"right\"") &&
               strstr(manifest, "\"material\": \"red\"") && strstr(manifest, "\"material\": \"blue\""),
           "the header's emerald:ids manifest names instances, meshes and materials: %s",
           manifest ? "yes" : "absent");
    TAP_OK(render("still.txt", "--aov instance,mesh,material -o ${T}/ids_#.png -f 7") == 0,
           "--aov instance,mesh,material renders PNG files");
    const char *json = read_text("ids_7.ids.json");
    TAP_OK(json && manifest && strcmp(json, manifest) == 0,
           "ids_7.ids.json beside the PNG holds the same manifest");
    free(manifest);
}

static void test_id_numbering(void)
{
    em_image image;
    if (render("mixed.txt", "--aov instance,mesh,material -o ${T}/mixed.exr") != 0 ||
        load_exr("mixed.exr", &image)) {
        TAP_OK(0, "two models render with id AOVs");
        return;
    }
    /* trio: meshes 3 (left), 4 (middle), 5 (right); materials: red 3, blue 4, red 3 */
    TAP_OK(at(&image, "id.mesh", LEFT_X, BOTTOM_Y) == 3 && at(&image, "id.mesh", 32, BOTTOM_Y) == 4 &&
               at(&image, "id.mesh", RIGHT_X + 2, BOTTOM_Y) == 5,
           "the second model's meshes follow the first's: 3 4 5 (got %g %g %g)",
           at(&image, "id.mesh", LEFT_X, BOTTOM_Y), at(&image, "id.mesh", 32, BOTTOM_Y),
           at(&image, "id.mesh", RIGHT_X + 2, BOTTOM_Y));
    TAP_OK(at(&image, "id.material", LEFT_X, BOTTOM_Y) == 3 &&
               at(&image, "id.material", 32, BOTTOM_Y) == 4 &&
               at(&image, "id.material", RIGHT_X + 2, BOTTOM_Y) == 3,
           "materials are numbered per material, not per mesh: 3 4 3 (got %g %g %g)",
           at(&image, "id.material", LEFT_X, BOTTOM_Y), at(&image, "id.material", 32, BOTTOM_Y),
           at(&image, "id.material", RIGHT_X + 2, BOTTOM_Y));
    em_image_free(&image);
}

static void test_id_pictures(void)
{
    test_image image;
    char path[1024];
    snprintf(path, sizeof path, "%s/ids_7.instance.png", folder);
    if (read_png_rgb(path, &image)) {
        TAP_OK(0, "ids_7.instance.png reads");
        return;
    }
    unsigned char one[3], two[3];
    em_id_colour(1, one);
    em_id_colour(2, two);
    const unsigned char *p1 = pixel_at(&image, LEFT_X, TOP_Y), *p2 = pixel_at(&image, LEFT_X, BOTTOM_Y);
    const unsigned char *p0 = pixel_at(&image, 2, 2);
    TAP_OK(memcmp(p1, one, 3) == 0 && memcmp(p2, two, 3) == 0,
           "instance pictures show each id's hash colour: (%d,%d,%d) and (%d,%d,%d)", p1[0],
           p1[1], p1[2], p2[0], p2[1], p2[2]);
    TAP_OK(p0[0] == 0 && p0[1] == 0 && p0[2] == 0 && memcmp(one, two, 3) != 0,
           "background is black, ids 1 and 2 differ");
    free(image.rgb);
}

/* ---------------------------------------------------------------- motion */

typedef struct {
    mat4 model[2];
} placement;

/* The instances' model matrices of a frame, by the world API. */
static int placements(const char *scene, long frame, placement *out)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", folder, scene);
    em_world_desc desc = {.input_path = path, .quiet = true};
    em_world *world = NULL;
    em_error err = {0};
    em_render_options options;
    if (em_world_load(&desc, &world, &err))
        return -1;
    em_world_default_options(world, &options);
    options.renderer.width = options.renderer.height = SIZE;
    int rc = em_world_prepare(world, &options, &err);
    if (rc == 0) {
        em_world_evaluate(world, frame, NULL);
        memcpy(out->model, world->state.instance_matrices, sizeof out->model);
    }
    em_world_destroy(world);
    return rc;
}

/* The largest difference between motion.X/Y of frame 0 and P of frame 0 carried to
 * frame 1 (model matrices of frame 1 after frame 0's inverse) and projected with frame
 * 1's worldToNDC, over the covered pixels; *covered counts them. */
static double reprojection_error(const em_image *image, const float ndc[16],
                                 const placement *now, const placement *next, int *covered)
{
    double worst = 0;
    *covered = 0;
    for (int y = 0; y < SIZE; y++)
        for (int x = 0; x < SIZE; x++) {
            int instance = (int)at(image, "id.instance", x, y);
            if (instance == 0)
                continue;
            vec4 p = {at(image, "P.X", x, y), at(image, "P.Y", x, y), at(image, "P.Z", x, y), 1};
            mat4 inverse, carry;
            glm_mat4_inv((vec4 *)now->model[instance - 1], inverse);
            glm_mat4_mul((vec4 *)next->model[instance - 1], inverse, carry);
            vec4 moved, clip;
            glm_mat4_mulv(carry, p, moved);
            glm_mat4_mulv((vec4 *)ndc, moved, clip);
            double to_x = (clip[0] / clip[3] * 0.5 + 0.5) * SIZE;
            double to_y = (0.5 - clip[1] / clip[3] * 0.5) * SIZE;
            double dx = to_x - (x + 0.5) - at(image, "motion.X", x, y);
            double dy = to_y - (y + 0.5) - at(image, "motion.Y", x, y);
            worst = fmax(worst, fmax(fabs(dx), fabs(dy)));
            ++*covered;
        }
    return worst;
}

static void test_motion(void)
{
    TAP_OK(render("moving.txt", "--aov position,instance,motion -f 0-1 -o ${T}/move_#.exr") == 0,
           "--aov motion renders frames 0 and 1");
    TAP_OK(channel_type_is("move_0.exr", "motion.X", "32-bit floating-point") &&
               channel_type_is("move_0.exr", "motion.Y", "32-bit floating-point"),
           "motion.X and motion.Y are float channels");
    em_image image;
    float ndc[16];
    placement now, next;
    if (load_exr("move_0.exr", &image) || exr_matrix("move_1.exr", "worldToNDC", ndc) ||
        placements("moving.txt", 0, &now) || placements("moving.txt", 1, &next)) {
        TAP_OK(0, "frame 0's channels, frame 1's worldToNDC and the model matrices");
        return;
    }
    int covered = 0;
    double worst = reprojection_error(&image, ndc, &now, &next, &covered);
    TAP_OK(covered > 100 && worst < 0.02,
           "motion is P reprojected into frame 1 (camera and model paths): worst %.4f px over %d pixels",
           worst, covered);
    double largest = 0;
    for (int y = 0; y < SIZE; y++)
        for (int x = 0; x < SIZE; x++)
            largest = fmax(largest, fabs(at(&image, "motion.X", x, y)) + fabs(at(&image, "motion.Y", x, y)));
    TAP_OK(largest > 2.0, "the motion is not trivially small: %.2f px", largest);
    TAP_OK(at(&image, "motion.X", 2, 2) == 0 && at(&image, "motion.Y", 2, 2) == 0,
           "background motion is 0");
    em_image_free(&image);
    /* the still scene: nothing moves, so nothing has motion */
    TAP_OK(render("still.txt", "--aov motion -o ${T}/still.exr") == 0 &&
               load_exr("still.exr", &image) == 0,
           "a still scene renders with --aov motion");
    TAP_NEAR(at(&image, "motion.X", LEFT_X, TOP_Y), 0.0, 1e-4, "a still scene: motion.X 0");
    em_image_free(&image);
}

/* ---------------------------------------------------------------- transparent frames */

static int load_png(const char *name, em_image *image)
{
    char path[1024];
    em_error err = {0};
    snprintf(path, sizeof path, "%s/%s", folder, name);
    return em_image_load(path, image, &err);
}

static void test_transparent(void)
{
    em_image image;
    TAP_OK(render("still.txt", "--transparent --background 1,0,0 -o ${T}/clear.png") == 0 &&
               load_png("clear.png", &image) == 0,
           "--transparent renders a PNG");
    TAP_OK(image.channel_count == 4 && at(&image, "A", LEFT_X, TOP_Y) == 1.0f &&
               at(&image, "A", 2, 2) == 0.0f,
           "the PNG is RGBA with alpha = coverage (1 on a quad, 0 in a corner)");
    TAP_OK(at(&image, "R", 2, 2) == 0.0f && at(&image, "G", 2, 2) == 0.0f &&
               at(&image, "R", LEFT_X, TOP_Y) > 0.2f,
           "uncovered pixels are RGBA 0 whatever --background says; the red quad is red");
    em_image_free(&image);
    TAP_OK(render("still.txt", "--background 1,0,0 -o ${T}/opaque.png") == 0 &&
               load_png("opaque.png", &image) == 0 && image.channel_count == 3 &&
               at(&image, "R", 2, 2) == 1.0f,
           "without --transparent: an RGB PNG over the background colour");
    em_image_free(&image);
    TAP_OK(render("still.txt", "--transparent --background 1,0,0 -o ${T}/clear.exr") == 0 &&
               load_exr("clear.exr", &image) == 0,
           "--transparent renders an EXR");
    TAP_OK(at(&image, "R", 2, 2) == 0.0f && at(&image, "A", 2, 2) == 0.0f &&
               at(&image, "A", LEFT_X, TOP_Y) == 1.0f && at(&image, "R", LEFT_X, TOP_Y) > 0.05f,
           "EXR colour is premultiplied: RGB 0 where A = 0, A 1 on the quads");
    em_image_free(&image);
}

/* ---------------------------------------------------------------- Cryptomatte */

/* The name whose manifest entry is the hex of value's bits ("" when none). */
static const char *decode(const char *manifest, float value, char *name, size_t size)
{
    uint32_t bits;
    memcpy(&bits, &value, sizeof bits);
    char hex[32];
    snprintf(hex, sizeof hex, "\":\"%08x\"", bits);
    const char *hit = manifest ? strstr(manifest, hex) : NULL;
    name[0] = 0;
    if (!hit)
        return name;
    const char *start = hit;
    while (start > manifest && start[-1] != '"')
        start--;
    snprintf(name, size, "%.*s", (int)(hit - start), start);
    return name;
}

static void test_cryptomatte(void)
{
    uint32_t bits;
    em_crypto_hash("hello", &bits);
    TAP_OK(bits == 0x248bfa47u, "MurmurHash3_x86_32(\"hello\", 0) = 248bfa47: %08x", bits);
    uint32_t raw[1]; /* a layer's key: the first 7 hex digits of its name's hash */
    lmmh_x86_32("CryptoObject", 12, 0, raw);
    char key[16];
    snprintf(key, sizeof key, "%07x", raw[0] >> 4);
    TAP_OK(render("still.txt", "--aov instance,cryptomatte -o ${T}/crypto.exr") == 0,
           "--aov cryptomatte renders an EXR");
    TAP_OK(channel_type_is("crypto.exr", "CryptoObject00.R", "32-bit floating-point") &&
               channel_type_is("crypto.exr", "CryptoMaterial00.A", "32-bit floating-point"),
           "CryptoObject00 and CryptoMaterial00 channels are 32-bit float");
    char attribute[128];
    snprintf(attribute, sizeof attribute, "cryptomatte/%s/name", key);
    char *name = exr_string("crypto.exr", attribute);
    snprintf(attribute, sizeof attribute, "cryptomatte/%s/hash", key);
    char *hash = exr_string("crypto.exr", attribute);
    snprintf(attribute, sizeof attribute, "cryptomatte/%s/conversion", key);
    char *conversion = exr_string("crypto.exr", attribute);
    snprintf(attribute, sizeof attribute, "cryptomatte/%s/manifest", key);
    char *objects = exr_string("crypto.exr", attribute);
    TAP_OK(name && strcmp(name, "CryptoObject") == 0 && hash && strcmp(hash, "MurmurHash3_32") == 0 &&
               conversion && strcmp(conversion, "uint32_to_float32") == 0 && objects,
           "cryptomatte/%s/{name,hash,conversion,manifest} for CryptoObject", key);
    lmmh_x86_32("CryptoMaterial", 14, 0, raw);
    snprintf(attribute, sizeof attribute, "cryptomatte/%07x/manifest", raw[0] >> 4);
    char *materials = exr_string("crypto.exr", attribute);
    em_image image;
    if (load_exr("crypto.exr", &image)) {
        TAP_OK(0, "the Cryptomatte EXR reads back");
        return;
    }
    int covered = 0, wrong_sum = 0, wrong_name = 0;
    char decoded[256], expected[64];
    for (int y = 0; y < SIZE; y++)
        for (int x = 0; x < SIZE; x++) {
            int instance = (int)at(&image, "id.instance", x, y);
            double sum = at(&image, "CryptoObject00.G", x, y) + at(&image, "CryptoObject00.A", x, y);
            double material_sum =
                at(&image, "CryptoMaterial00.G", x, y) + at(&image, "CryptoMaterial00.A", x, y);
            covered += instance > 0;
            wrong_sum += sum != (instance > 0) || material_sum != (instance > 0);
            if (instance == 0)
                continue;
            snprintf(expected, sizeof expected, "pair.obj#%d", instance);
            decode(objects, at(&image, "CryptoObject00.R", x, y), decoded, sizeof decoded);
            wrong_name += strcmp(decoded, expected) != 0;
            decode(materials, at(&image, "CryptoMaterial00.R", x, y), decoded, sizeof decoded);
            wrong_name += strcmp(decoded, x < SIZE / 2 ? "red" : "blue") != 0;
        }
    TAP_OK(covered > 100 && wrong_sum == 0,
           "coverage sums to 1 on each of %d covered pixels, 0 on the background (%d wrong)",
           covered, wrong_sum);
    TAP_OK(wrong_name == 0, "ids decode through the manifests to pair.obj#N and red/blue (%d wrong)",
           wrong_name);
    em_image_free(&image);
    free(name), free(hash), free(conversion), free(objects), free(materials);
    TAP_OK(render("still.txt", "--aov cryptomatte -o ${T}/crypto.png") == 2,
           "--aov cryptomatte with PNG output is a usage error");
}

/* The ssao AOV is the original's 4x4 box blur (offsets -2..1, clamped at the edges) of
 * ssao-raw at every pixel, the background beside a surface too, where it mixes in that
 * surface's AO (a frame without AO AOVs blurs only the covered pixels, which are all the
 * lighting reads). The demo's frame 0 with the hemisphere AO. */
static void test_ssao_blur(void)
{
    int rc = run_emerald("render scenes/demo.txt -f 0 -s 96x54 --ao hemisphere -q --exr-float "
                         "--aov ssao,ssao-raw -o %s/blur.exr", folder);
    em_image image = {0};
    TAP_OK(rc == 0 && load_exr("blur.exr", &image) == 0, "the demo renders with the AO AOVs");
    if (rc || !image.width)
        return;
    int wrong = 0, mixed_background = 0;
    float worst = 0;
    for (int y = 0; y < image.height; y++)
        for (int x = 0; x < image.width; x++) {
            double sum = 0;
            for (int dy = -1; dy <= 2; dy++) /* rows top first: GL's -2..1 upwards */
                for (int dx = -2; dx < 2; dx++) {
                    int sx = x + dx < 0 ? 0 : x + dx >= image.width ? image.width - 1 : x + dx;
                    int sy = y + dy < 0 ? 0 : y + dy >= image.height ? image.height - 1 : y + dy;
                    sum += em_image_value(&image, "AO_raw.Y", sx, sy);
                }
            float blurred = em_image_value(&image, "AO.Y", x, y);
            float error = fabsf(blurred - (float)(sum / 16));
            worst = fmaxf(worst, error);
            wrong += error > 2e-3f;
            mixed_background += em_image_value(&image, "A", x, y) == 0 && blurred < 0.999f;
        }
    TAP_OK(wrong == 0, "ssao is the 4x4 box blur of ssao-raw everywhere (%d pixels off, "
           "worst by %.4f)", wrong, worst);
    TAP_OK(mixed_background > 20, "background beside surfaces included: %d such pixels below 1",
           mixed_background);
    em_image_free(&image);
}

int main(void)
{
    folder = make_temp_folder();
    if (!folder) {
        TAP_OK(0, "cannot make a temporary folder");
        return tap_done();
    }
    setenv("T", folder, 1);
    write_text_file(folder, "pair.obj", PAIR_OBJ);
    write_text_file(folder, "pair.mtl", PAIR_MTL);
    write_text_file(folder, "still.txt", STILL_SCENE);
    write_text_file(folder, "moving.txt", MOVING_SCENE);
    write_text_file(folder, "trio.obj", TRIO_OBJ);
    write_text_file(folder, "mixed.txt", MIXED_SCENE);
    test_id_channels();
    test_id_numbering();
    test_id_pictures();
    test_motion();
    test_transparent();
    test_cryptomatte();
    test_ssao_blur();
    remove_temp_folder(folder);
    return tap_done();
}
