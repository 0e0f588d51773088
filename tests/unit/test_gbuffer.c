/* The slim G-buffer (issue 12, shaders/gbuffer.glsl): world positions are reconstructed
 * from a linear view depth and the camera, normals stored octahedral. Known answer: a
 * floor plane y = 0 and a slanted wall 800 to 980 units away (near the far plane, where
 * a float32 hardware depth would be ~5e-4 relative off; its normal points to -z, the
 * folded half of the octahedron) seen from a known camera; for every
 * pixel the exact hit of the ray through its centre is worked out here in double
 * precision. The EXR's P, Z and N must match it: P within 1e-4 of the distance (and P.y
 * within 1e-4 of 0 on the floor), Z within 1e-4 relative, N within 0.01 degrees;
 * coverage exactly. With --ssaa 2 the same holds for each pixel's sample (1, 1). */
#include <math.h>
#include <stdbool.h>

#include "exr.h"
#include "render_util.h"
#include "tap.h"

#define SIZE 64
#define FOV_DEGREES 60.0
#define WALL_Z 890.0 /* the wall: z = WALL_Z - WALL_SLANT * x, |x| <= 300, 0 <= y <= 600 */
#define WALL_SLANT 0.3

static const char *folder;

static const double CAMERA[3] = {0, 3, -10}, TARGET[3] = {0, 0, 0};

/* A floor of 100 x 800 units and the wall behind it, its normal (-0.3, 0, -1) on no
 * axis of the octahedron. */
static const char SCENE_OBJ[] =
    "v -50 0 -20\nv 50 0 -20\nv 50 0 780\nv -50 0 780\n"
    "v -300 0 980\nv 300 0 800\nv 300 600 800\nv -300 600 980\nvn 0 1 0\nvn -0.3 0 -1\n"
    "o floor\nf 1//1 2//1 3//1\nf 1//1 3//1 4//1\n"
    "o wall\nf 5//2 6//2 7//2\nf 5//2 7//2 8//2\n";

static const char SCENE[] =
    "[camera]\nposition 0 3 -10\nlook_at 0 0 0\nfov 60\n"
    "[lights]\n0 5 5 | 1 1 1\n"
    "[models]\nscene.obj 0 0 0 | 0 0 0 | 1 | -1 0 | 0\n";

typedef struct {
    double forward[3], right[3], up[3];
} camera_axes;

static void normalise(double v[3])
{
    double length = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (int i = 0; i < 3; i++)
        v[i] /= length;
}

static camera_axes axes(void)
{
    camera_axes a;
    for (int i = 0; i < 3; i++)
        a.forward[i] = TARGET[i] - CAMERA[i];
    normalise(a.forward);
    /* right = forward x (0, 1, 0), up = right x forward */
    double *f = a.forward, *r = a.right;
    r[0] = -f[2], r[1] = 0, r[2] = f[0];
    normalise(r);
    a.up[0] = r[1] * f[2] - r[2] * f[1];
    a.up[1] = r[2] * f[0] - r[0] * f[2];
    a.up[2] = r[0] * f[1] - r[1] * f[0];
    return a;
}

/* What the ray through (sx, sy) (image coordinates of a SIZE x SIZE frame, rows down)
 * hits: 0 nothing, 1 floor, 2 wall; p the point, depth its distance along forward. */
static int hit(const camera_axes *a, double sx, double sy, double p[3], double *depth)
{
    double half = tan(FOV_DEGREES * M_PI / 360.0);
    double nx = sx / SIZE * 2 - 1, ny = 1 - sy / SIZE * 2, d[3];
    for (int i = 0; i < 3; i++)
        d[i] = a->forward[i] + a->right[i] * nx * half + a->up[i] * ny * half;
    int what = 0;
    double t = INFINITY;
    double floor_t = d[1] < 0 ? -CAMERA[1] / d[1] : INFINITY;
    double fx = CAMERA[0] + d[0] * floor_t, fz = CAMERA[2] + d[2] * floor_t;
    if (fabs(fx) <= 50 && fz >= -20 && fz <= 780)
        what = 1, t = floor_t;
    double wall_t = (WALL_Z - WALL_SLANT * CAMERA[0] - CAMERA[2]) / (d[2] + WALL_SLANT * d[0]);
    double wx = CAMERA[0] + d[0] * wall_t, wy = CAMERA[1] + d[1] * wall_t;
    if (wall_t > 0 && wall_t < t && fabs(wx) <= 300 && wy >= 0 && wy <= 600)
        what = 2, t = wall_t;
    for (int i = 0; i < 3; i++)
        p[i] = CAMERA[i] + d[i] * t;
    *depth = t; /* d has forward component 1 */
    return what;
}

typedef struct {
    int floor, wall, coverage_wrong;
    double floor_y;     /* largest |P.y| on the floor */
    double position;    /* largest |P - answer| / depth */
    double depth;       /* largest |Z - answer| / answer */
    double normal;      /* largest angle to the answer, degrees */
} errors;

static double value(const em_image *image, const char *channel, int x, int y)
{
    return em_image_value(image, channel, x, y);
}

/* sample: the offset of the sample read inside a pixel (0.5: its centre). */
static errors check(const em_image *image, double sample)
{
    camera_axes a = axes();
    errors e = {0};
    for (int y = 0; y < SIZE; y++)
        for (int x = 0; x < SIZE; x++) {
            double p[3], depth;
            int what = hit(&a, x + sample, y + sample, p, &depth);
            double n[3] = {value(image, "N.X", x, y), value(image, "N.Y", x, y),
                           value(image, "N.Z", x, y)};
            bool covered = n[0] != 0 || n[1] != 0 || n[2] != 0;
            if (covered != (what != 0)) {
                e.coverage_wrong++;
                continue;
            }
            if (!what)
                continue;
            what == 1 ? e.floor++ : e.wall++;
            double P[3] = {value(image, "P.X", x, y), value(image, "P.Y", x, y),
                           value(image, "P.Z", x, y)};
            double off = sqrt(pow(P[0] - p[0], 2) + pow(P[1] - p[1], 2) + pow(P[2] - p[2], 2));
            e.position = fmax(e.position, off / depth);
            if (what == 1)
                e.floor_y = fmax(e.floor_y, fabs(P[1]));
            e.depth = fmax(e.depth, fabs(value(image, "Z", x, y) - depth) / depth);
            double slant = sqrt(1 + WALL_SLANT * WALL_SLANT); /* the wall's (-0.3, 0, -1) */
            double expected = what == 1 ? n[1] : (-WALL_SLANT * n[0] - n[2]) / slant;
            double cosine = expected / sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
            e.normal = fmax(e.normal, acos(fmin(cosine, 1.0)) * 180 / M_PI);
        }
    return e;
}

static int render(const char *options, const char *name, em_image *image)
{
    int rc = run_emerald("render %s/scene.txt -s %dx%d --ssao off -q --exr-float "
                         "--aov position,depth,normal %s -o %s/%s",
                         folder, SIZE, SIZE, options, folder, name);
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", folder, name);
    em_error err = {0};
    memset(image, 0, sizeof *image);
    return rc == 0 ? em_exr_read(path, image, &err) : -1;
}

static void test_known_answer(const char *options, const char *what, double sample)
{
    em_image image;
    if (render(options, "frame.exr", &image)) {
        TAP_OK(0, "%s: the floor and wall render with position, depth and normal AOVs", what);
        return;
    }
    errors e = check(&image, sample);
    TAP_OK(e.coverage_wrong == 0 && e.floor > 500 && e.wall > 100,
           "%s: covered exactly where the rays hit (%d wrong; floor %d px, wall %d px)", what,
           e.coverage_wrong, e.floor, e.wall);
    TAP_OK(e.floor_y <= 1e-4, "%s: P.y on the floor within 1e-4 of 0: %.3g", what, e.floor_y);
    TAP_OK(e.position <= 1e-4,
           "%s: P on the pixel's camera ray, within 1e-4 of the distance (wall at 800-980): %.3g",
           what, e.position);
    TAP_OK(e.depth <= 1e-4, "%s: Z within 1e-4 relative of the distance along the view: %.3g",
           what, e.depth);
    TAP_OK(e.normal <= 0.01, "%s: N within 0.01 degrees of the planes' normals: %.5f", what,
           e.normal);
    em_image_free(&image);
}

int main(void)
{
    folder = make_temp_folder();
    if (!folder || write_text_file(folder, "scene.obj", SCENE_OBJ) ||
        write_text_file(folder, "scene.txt", SCENE)) {
        TAP_OK(0, "temporary scene");
        return tap_done();
    }
    test_known_answer("", "1 sample a pixel", 0.5);
    /* sample (1, 1) of the 2x2 block, counted from the top left: at 0.75 of the pixel */
    test_known_answer("--ssaa 2", "--ssaa 2", 0.75);
    remove_temp_folder(folder);
    return tap_done();
}
