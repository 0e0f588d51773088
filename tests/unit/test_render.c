/* Rendering with known answers, through the real binary:
 *  - a plane facing one light: the centre pixel matches the lighting formula;
 *  - an occluded corner is darker than open floor with SSAO on, and equal with it off;
 *  - a normal-mapped plane: its shading follows the map's normal, in the right direction. */
#include <math.h>

#include "camera.h"
#include "output.h"
#include "render_util.h"
#include "tap.h"

#define SIZE 65 /* odd, so the centre pixel sits exactly on the optical axis */

static const char *folder;

/* A 100 x 100 quad in the XY plane facing +Z, u along +X and v along +Y. */
static const char PLANE_XY_OBJ[] =
    "mtllib %s\n"
    "v -50 -50 0\nv 50 -50 0\nv 50 50 0\nv -50 50 0\n"
    "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n"
    "usemtl surface\nf 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n";

static void write_plane(const char *obj_name, const char *mtl_name, const char *mtl_text)
{
    char obj[1024];
    snprintf(obj, sizeof obj, PLANE_XY_OBJ, mtl_name);
    write_text_file(folder, obj_name, obj);
    write_text_file(folder, mtl_name, mtl_text);
}

/* The lighting formula of SCENE-FORMAT.md for one light, camera on +Z at `eye`, for a
 * material of diffuse colour `kd` (grey) as the G-buffer stores it. */
static double shade(double kd, double shininess, const double normal[3],
                    const double light_position[3], double light_color, double eye_distance)
{
    double to_light[3] = {light_position[0], light_position[1], light_position[2]};
    double d = sqrt(to_light[0] * to_light[0] + to_light[1] * to_light[1] + to_light[2] * to_light[2]);
    double l[3] = {to_light[0] / d, to_light[1] / d, to_light[2] / d};
    double n_dot_l = normal[0] * l[0] + normal[1] * l[1] + normal[2] * l[2];
    double r[3];
    for (int i = 0; i < 3; i++)
        r[i] = 2 * n_dot_l * normal[i] - l[i];
    double v_dot_r = r[2]; /* view direction is +Z from the plane's centre */
    (void)eye_distance;
    double albedo = stored_albedo(kd);
    double specular = stored_specular(srgb_encode(kd)); /* kd's red, sRGB-encoded */
    double attenuation = 1.0 / (1.0 + 0.001 * d + 0.0008 * d * d);
    double diffuse = fmax(n_dot_l, 0);
    double highlight = specular * pow(fmax(v_dot_r, 0), shininess);
    return 0.05 * albedo + attenuation * (diffuse + highlight) * light_color * albedo;
}

static const char LIT_PLANE_SCENE[] =
    "[camera]\nposition 0 0 10\nlook_at 0 0 0\n"
    "[lights]\n3 0 4 | 0.8 0.8 0.8\n"
    "[models]\n%s 0 0 0 | 0 0 0 | 1 | -1 0 | 0\n";

/* Renders a scene file of the folder (SSAO off, extra options added) and reads the
 * centre pixel of the frame. */
static int centre_of_render(const char *scene_name, const char *extra, const char *png_name,
                            int centre[3])
{
    int rc = run_emerald("render %s/%s -s %dx%d --ssao off -q %s -o %s/%s", folder, scene_name,
                         SIZE, SIZE, extra, folder, png_name);
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", folder, png_name);
    test_image image;
    if (rc != 0 || read_png_rgb(path, &image))
        return -1;
    const unsigned char *p = pixel_at(&image, SIZE / 2, SIZE / 2);
    for (int c = 0; c < 3; c++)
        centre[c] = p[c];
    free(image.rgb);
    return 0;
}

/* The lit plane scene with the given model, rendered; its centre pixel. */
static int render_centre(const char *scene_name, const char *model, const char *png_name,
                         int centre[3])
{
    char scene[1024];
    snprintf(scene, sizeof scene, LIT_PLANE_SCENE, model);
    write_text_file(folder, scene_name, scene);
    return centre_of_render(scene_name, "", png_name, centre);
}

/* The 8-bit answer at the plane's centre for a surface normal (unit), with the light of
 * LIT_PLANE_SCENE and the camera 10 units in front. */
static double plane_answer(const double normal[3])
{
    double light[3] = {3, 0, 4};
    return srgb_encode(shade(0.5, 10.0, normal, light, 0.8, 10)) * 255;
}

static void test_plane_facing_light(void)
{
    write_plane("plane.obj", "plane.mtl", "newmtl surface\nKd 0.5 0.5 0.5\nKs 1 1 1\nNs 30\n");
    int centre[3];
    int rc = render_centre("plane.txt", "plane.obj", "plane.png", centre);
    TAP_OK(rc == 0, "the lit plane renders");
    double expected = plane_answer((const double[]){0, 0, 1});
    for (int c = 0; c < 3; c++)
        TAP_NEAR(centre[c], expected, 2.0, "centre pixel channel %d matches the Phong formula", c);
}

/* --camera-path takes the camera from another file: the plane scene looking away from the
 * plane's centre, given the camera of the known-answer test, gives its answer. */
static void test_camera_path_file(void)
{
    write_text_file(folder, "aside.txt",
                    "[camera]\nposition 0 0 10\nlook_at 30 0 0\n[lights]\n3 0 4 | 0.8 0.8 0.8\n"
                    "[models]\nplane.obj 0 0 0 | 0 0 0 | 1 | -1 0 | 0\n");
    write_text_file(folder, "camera.txt", "[camera]\nposition 0 0 10\nlook_at 0 0 0\n");
    char camera[1100];
    snprintf(camera, sizeof camera, "--camera-path %s/camera.txt", folder);
    int centre[3] = {-1, -1, -1};
    TAP_OK(centre_of_render("aside.txt", camera, "aside.png", centre) == 0, "--camera-path renders");
    TAP_NEAR(centre[1], plane_answer((const double[]){0, 0, 1}), 2.0,
             "the camera of the --camera-path file replaces the scene's");
}

/* 1024 lights of 0.8/1024 each at the same place must add up to the one light above: a
 * renderer that dropped or capped lights (the original kept 25) would be far darker. */
static void test_many_lights(void)
{
    size_t size = 128 + 1024 * 64 + 256;
    char *scene = malloc(size);
    int used = snprintf(scene, size, "[camera]\nposition 0 0 10\nlook_at 0 0 0\n[lights]\n");
    for (int i = 0; i < 1024; i++)
        used += snprintf(scene + used, size - (size_t)used, "3 0 4 | %.9g %.9g %.9g\n",
                         0.8 / 1024, 0.8 / 1024, 0.8 / 1024);
    snprintf(scene + used, size - (size_t)used, "[models]\nplane.obj 0 0 0 | 0 0 0 | 1 | -1 0 | 0\n");
    write_text_file(folder, "many.txt", scene);
    free(scene);
    int centre[3] = {-1, -1, -1};
    TAP_OK(centre_of_render("many.txt", "", "many.png", centre) == 0, "a scene with 1024 lights renders");
    TAP_NEAR(centre[1], plane_answer((const double[]){0, 0, 1}), 2.0,
             "1024 lights of 1/1024 add up to one light: none is dropped");
}

/* ---------------------------------------------------------------- normal map */

static void write_uniform_normal_map(const char *name, int r, int g, int b)
{
    unsigned char rgba[8 * 8 * 4];
    for (int i = 0; i < 8 * 8; i++) {
        rgba[4 * i] = (unsigned char)r;
        rgba[4 * i + 1] = (unsigned char)g;
        rgba[4 * i + 2] = (unsigned char)b;
        rgba[4 * i + 3] = 255;
    }
    char path[1024];
    em_error err;
    snprintf(path, sizeof path, "%s/%s", folder, name);
    em_output_write_png_rgb8(path, rgba, 8, 8, NULL, &err);
}

static double texel_normal_shade(int r, int g, int b)
{
    double n[3] = {r / 255.0 * 2 - 1, g / 255.0 * 2 - 1, b / 255.0 * 2 - 1};
    double length = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (int i = 0; i < 3; i++)
        n[i] /= length;
    return plane_answer(n);
}

static void test_normal_map(void)
{
    /* tangent-space (0.6, 0, 0.8): tilted towards +u = +X, where the light is */
    write_uniform_normal_map("towards.png", 204, 128, 230);
    write_uniform_normal_map("away.png", 51, 128, 230);
    write_plane("towards.obj", "towards.mtl",
                "newmtl surface\nKd 0.5 0.5 0.5\nKs 1 1 1\nNs 30\nmap_bump towards.png\n");
    write_plane("away.obj", "away.mtl",
                "newmtl surface\nKd 0.5 0.5 0.5\nKs 1 1 1\nNs 30\nmap_bump away.png\n");
    int flat[3], towards[3], away[3];
    int rc = render_centre("flat.txt", "plane.obj", "flat.png", flat) |
             render_centre("towards.txt", "towards.obj", "towards_frame.png", towards) |
             render_centre("away.txt", "away.obj", "away_frame.png", away);
    TAP_OK(rc == 0, "the normal-mapped planes render");
    TAP_NEAR(towards[1], texel_normal_shade(204, 128, 230), 2.0,
             "a map tilted towards the light shades as its normal says");
    TAP_NEAR(away[1], texel_normal_shade(51, 128, 230), 2.0,
             "a map tilted away from the light shades as its normal says");
    TAP_OK(towards[1] > flat[1] + 10 && away[1] < flat[1] - 10,
           "the map changes the shading: away %d < flat %d < towards %d", away[1], flat[1],
           towards[1]);
}

/* ---------------------------------------------------------------- SSAO */

static const char FLOOR_OBJ[] =
    "v -50 0 50\nv 50 0 50\nv 50 0 -50\nv -50 0 -50\nvn 0 1 0\nvt 0 0\n"
    "f 1/1/1 2/1/1 3/1/1\nf 1/1/1 3/1/1 4/1/1\n";

/* A closed 2-unit box standing on the floor, faces wound counter-clockwise seen from
 * outside, no normals: emerald generates flat ones. */
static const char BOX_OBJ[] =
    "v -1 0 -1\nv 1 0 -1\nv 1 2 -1\nv -1 2 -1\nv -1 0 1\nv 1 0 1\nv 1 2 1\nv -1 2 1\n"
    "f 1 4 3\nf 1 3 2\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 4 8 7\nf 4 7 3\n"
    "f 1 5 8\nf 1 8 4\nf 2 3 7\nf 2 7 6\n";

static const char CORNER_SCENE[] =
    "[camera]\nposition 6 5 8\nlook_at 0 0.5 0\n"
    "[render]\nambient 1\nssao_radius 1\n"
    "[models]\nfloor.obj 0 0 0 | 0 0 0 | 1 | -1 0 | 0\nbox.obj 0 0 0 | 0 0 0 | 1 | -1 0 | 0\n";

#define CORNER_W 320
#define CORNER_H 240

static void project(const float world[3], int *x, int *y)
{
    em_camera_params params = {{6, 5, 8}, {0, 0.5f, 0}, EM_DEFAULT_FOV_DEGREES, 0.1f, 1000.0f,
                               (float)CORNER_W / CORNER_H};
    em_camera camera;
    em_camera_build(&params, &camera);
    vec4 p = {world[0], world[1], world[2], 1}, clip;
    glm_mat4_mulv(camera.view_projection, p, clip);
    *x = (int)((clip[0] / clip[3] * 0.5 + 0.5) * CORNER_W);
    *y = (int)((1.0 - (clip[1] / clip[3] * 0.5 + 0.5)) * CORNER_H);
}

static int corner_pixels(const char *ssao, int *corner, int *open)
{
    char png[1024];
    snprintf(png, sizeof png, "%s/corner_%s.png", folder, ssao);
    if (run_emerald("render %s/corner.txt -s %dx%d --ssao %s -q -o %s", folder, CORNER_W,
                    CORNER_H, ssao, png))
        return -1;
    test_image image;
    if (read_png_rgb(png, &image))
        return -1;
    int cx, cy, ox, oy;
    project((float[]){1.04f, 0, 0.3f}, &cx, &cy); /* floor against the box's +X face */
    project((float[]){4.0f, 0, -2.5f}, &ox, &oy); /* floor far from anything */
    *corner = pixel_at(&image, cx, cy)[1];
    *open = pixel_at(&image, ox, oy)[1];
    free(image.rgb);
    return 0;
}

static void test_ssao_corner(void)
{
    write_text_file(folder, "floor.obj", FLOOR_OBJ);
    write_text_file(folder, "box.obj", BOX_OBJ);
    write_text_file(folder, "corner.txt", CORNER_SCENE);
    int corner_on, open_on, corner_off, open_off;
    TAP_OK(corner_pixels("on", &corner_on, &open_on) == 0, "the corner scene renders with SSAO");
    TAP_OK(corner_pixels("off", &corner_off, &open_off) == 0, "the corner scene renders without SSAO");
    /* compare in linear light, where the ambient term is albedo * AO */
    double ao_ratio = srgb_decode(corner_on / 255.0) / srgb_decode(open_on / 255.0);
    TAP_OK(ao_ratio < 0.85,
           "with SSAO the corner (%d) is darker than open floor (%d): linear ratio %.2f",
           corner_on, open_on, ao_ratio);
    TAP_NEAR(corner_off, open_off, 1.0, "without SSAO the corner and open floor are the same");
    TAP_NEAR(open_on, open_off, 8.0, "open floor is (nearly) unoccluded with SSAO");
}

int main(void)
{
    folder = make_temp_folder();
    if (!folder) {
        TAP_OK(0, "cannot make a temporary folder");
        return tap_done();
    }
    test_plane_facing_light();
    test_many_lights();
    test_camera_path_file();
    test_normal_map();
    test_ssao_corner();
    remove_temp_folder(folder);
    return tap_done();
}
