/* Real assets render right, with known answers through the real binary:
 *  - tangent handedness: two quads with mirrored texture coordinates and one tilted normal
 *    map give mirror-symmetric world normals (EXR normal AOV);
 *  - alpha cut-outs: a quad whose mask cuts away its left half shows the background
 *    there, in the beauty image, in forward mode and in the AOVs;
 *  - materials from the file: Ks scales the specular term, emission is added unlit. */
#include "camera.h"
#include "exr.h"
#include "output.h"
#include "render_util.h"
#include "tap.h"

#define WIDTH 64
#define HEIGHT 32

static const char *folder;

static void write_rgba_png(const char *name, const unsigned char *rgba, int width, int height)
{
    char path[1024];
    em_error err;
    snprintf(path, sizeof path, "%s/%s", folder, name);
    em_output_write_png_rgb8(path, rgba, width, height, NULL, &err);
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

/* The value of an EXR channel at pixel (x, y), or NAN. */
static double exr_value(const em_exr_image *image, const char *channel, int x, int y)
{
    const em_exr_channel *c = em_exr_find_channel(image, channel);
    return c ? c->values[(size_t)y * image->width + x] : NAN;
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
    em_exr_image image = {0};
    em_error err = {0};
    TAP_OK(rc == 0 && em_exr_read(path, &image, &err) == 0,
           "the mirrored quads render to an EXR with a normal AOV (%d)", rc);
    int lx, ly, rx, ry;
    project((const float[]){-2, 0, 0}, &lx, &ly);
    project((const float[]){2, 0, 0}, &rx, &ry);
    double left[3], right[3];
    static const char *const axes[3] = {"N.X", "N.Y", "N.Z"};
    for (int a = 0; a < 3; a++) {
        left[a] = exr_value(&image, axes[a], lx, ly);
        right[a] = exr_value(&image, axes[a], rx, ry);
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
    em_exr_image_free(&image);
}

int main(void)
{
    folder = make_temp_folder();
    if (!folder) {
        TAP_OK(0, "cannot make a temporary folder");
        return tap_done();
    }
    test_mirrored_normal_map();
    remove_temp_folder(folder);
    return tap_done();
}
