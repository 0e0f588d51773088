/* Every one of 1024 lights is shaded, through the real binary: a 32 x 32 grid of lights,
 * each just above the plane point under its own pixel of a 64 x 64 frame, with an
 * attenuation so steep that each light gives its pixel most of its brightness. Every
 * pixel under a light is checked against the sum of all 1024 lights (SCENE-FORMAT.md's
 * formula), so a renderer that drops, caps or misplaces any one light (the last one, a
 * tile's, one past a chunk) leaves a pixel far too dark. The test checks its own power
 * too: removing any one light from the expected sum changes that light's pixel by many
 * times the tolerance. */
#include <math.h>

#include "exr.h"
#include "render_util.h"
#include "tap.h"

#define SIZE 64
#define GRID 32 /* lights per row and column: one over every second pixel */
#define LIGHTS (GRID * GRID)
#define DISTANCE 10.0
#define FOV_DEGREES 60.0
#define LIGHT_COLOR 5.0
#define AMBIENT 0.05

static const char *folder;

typedef struct {
    double x, y, z;
} light;

static light lights[LIGHTS];
static double height, quadratic;

/* The point of the plane z = 0 under the centre of pixel (px, py), seen from (0, 0,
 * DISTANCE) looking at the origin with up +Y. */
static void plane_point(int px, int py, double *x, double *y)
{
    double half = DISTANCE * tan(FOV_DEGREES * M_PI / 360.0);
    *x = half * ((px + 0.5) / SIZE * 2 - 1);
    *y = half * (1 - (py + 0.5) / SIZE * 2);
}

static void pixel_of(int i, int *px, int *py)
{
    *px = 2 * (i % GRID);
    *py = 2 * (i / GRID);
}

/* Lights a quarter of their spacing above their pixels' points; the quadratic term makes
 * 1 + q h^2 = 11 under a light, so the light's own share of its pixel is about 85%. */
static void place_lights(void)
{
    double x0, y0, x1, y1;
    plane_point(0, 0, &x0, &y0);
    plane_point(2, 0, &x1, &y1);
    height = (x1 - x0) / 4;
    quadratic = 10.0 / (height * height);
    for (int i = 0; i < LIGHTS; i++) {
        int px, py;
        pixel_of(i, &px, &py);
        plane_point(px, py, &lights[i].x, &lights[i].y);
        lights[i].z = height;
    }
}

/* Diffuse light (no specular: the albedo's red is 0, and the specular intensity is the
 * stored red) reaching plane point p from every light but `without` (-1: all). */
static double light_sum(const double p[3], int without)
{
    double sum = 0;
    for (int i = 0; i < LIGHTS; i++) {
        if (i == without)
            continue;
        double d[3] = {lights[i].x - p[0], lights[i].y - p[1], lights[i].z - p[2]};
        double distance = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        double n_dot_l = fmax(d[2] / distance, 0);
        sum += n_dot_l * LIGHT_COLOR / (1 + quadratic * distance * distance);
    }
    return sum;
}

static void write_scene(void)
{
    write_text_file(folder, "floor.obj",
                    "mtllib floor.mtl\nv -50 -50 0\nv 50 -50 0\nv 50 50 0\nv -50 50 0\nvn 0 0 1\n"
                    "usemtl floor\nf 1//1 2//1 3//1\nf 1//1 3//1 4//1\n");
    write_text_file(folder, "floor.mtl", "newmtl floor\nKd 0 0.5 0.25\n");
    size_t size = 512 + (size_t)LIGHTS * 96;
    char *scene = malloc(size);
    int used = snprintf(scene, size,
                        "[camera]\nfov %g\nposition 0 0 %g\nlook_at 0 0 0\n"
                        "[render]\nattenuation 1 0 %.9g\nambient %g\n[lights]\n",
                        FOV_DEGREES, DISTANCE, quadratic, AMBIENT);
    for (int i = 0; i < LIGHTS; i++)
        used += snprintf(scene + used, size - (size_t)used, "%.9g %.9g %.9g | %g %g %g\n",
                         lights[i].x, lights[i].y, lights[i].z, LIGHT_COLOR, LIGHT_COLOR,
                         LIGHT_COLOR);
    snprintf(scene + used, size - (size_t)used, "[models]\nfloor.obj 0 0 0 | 0 0 0 | 1 | -1 0 | 0\n");
    write_text_file(folder, "grid.txt", scene);
    free(scene);
}

/* The beauty target is half float: 1/1000 of the value covers its rounding and that of
 * the position the shader reads. */
static double tolerance(double expected)
{
    return 1e-4 + 1e-3 * expected;
}

/* Checks G and B of every pixel under a light against the sum of all lights, with the
 * pixel's own position and albedo as the file holds them (the G-buffer rounds the albedo
 * to 8 bits; the place and colour of each pixel are not what is tested here). */
static void check_lit_pixels(const em_image *image)
{
    int wrong = 0, weak = 0, worst_light = -1;
    double worst = 0;
    for (int i = 0; i < LIGHTS; i++) {
        int px, py;
        pixel_of(i, &px, &py);
        double p[3] = {em_image_value(image, "P.X", px, py), em_image_value(image, "P.Y", px, py),
                       em_image_value(image, "P.Z", px, py)};
        double all = light_sum(p, -1), without = light_sum(p, i);
        static const char *const channels[2][2] = {{"G", "albedo.G"}, {"B", "albedo.B"}};
        for (int c = 0; c < 2; c++) {
            double albedo = em_image_value(image, channels[c][1], px, py);
            double expected = (AMBIENT + all) * albedo;
            double error = fabs(em_image_value(image, channels[c][0], px, py) - expected);
            if (!(error <= tolerance(expected))) {
                if (wrong++ < 5)
                    printf("# light %d at pixel (%d, %d): %s %.5f, expected %.5f\n", i, px, py,
                           channels[c][0], em_image_value(image, channels[c][0], px, py), expected);
            }
            if (!(error <= worst)) {
                worst = error;
                worst_light = i;
            }
            if ((all - without) * albedo < 10 * tolerance(expected))
                weak++;
        }
    }
    TAP_OK(weak == 0, "removing any one light changes its own pixel by over 10 times the "
           "tolerance (%d pixels where it would not)", weak);
    TAP_OK(wrong == 0, "all %d pixels under a light have the sum of all %d lights in G and B "
           "(%d channels off; worst error %.2g at light %d)", LIGHTS, LIGHTS, wrong, worst,
           worst_light);
}

static void test_grid(void)
{
    place_lights();
    write_scene();
    int rc = run_emerald("render %s/grid.txt -s %dx%d --ssao off -q --aov position,albedo "
                         "--exr-float -o %s/grid.exr", folder, SIZE, SIZE, folder);
    TAP_OK(rc == 0, "a plane under a grid of 1024 lights renders (exit %d)", rc);
    char path[1024];
    snprintf(path, sizeof path, "%s/grid.exr", folder);
    em_image image = {0};
    em_error err = {0};
    int read = em_exr_read(path, &image, &err);
    TAP_OK(read == 0 && image.width == SIZE && image.height == SIZE &&
               (em_image_find_channel(&image, "P.X") >= 0) && (em_image_find_channel(&image, "albedo.G") >= 0),
           "the EXR reads back at %dx%d with P and albedo: %s", SIZE, SIZE,
           read ? err.message : "ok");
    check_lit_pixels(&image); /* a file that did not read fails every pixel (NaN) */
    em_image_free(&image);
}

int main(void)
{
    folder = make_temp_folder();
    if (!folder) {
        TAP_OK(0, "cannot make a temporary folder");
        return tap_done();
    }
    test_grid();
    remove_temp_folder(folder);
    return tap_done();
}
