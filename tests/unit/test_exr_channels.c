/* EXR channels by name, with known answers, through the real binary: a tilted plane whose
 * normal (2, 3, 6) / 7, albedo (sRGB codes 203, 149, 89), place under each pixel and
 * lighting are all known and all different from channel to channel, rendered with
 * --aov position,normal,albedo,depth --exr-float and read back with em_exr_read. Every
 * channel is checked by its name at several pixels, so a writer that swaps R with B,
 * N.X with N.Y or P.Y with P.Z fails, and the test first checks that the answers of
 * each group differ by more than the tolerance, so that a swap cannot pass unseen. */
#include <math.h>

#include "exr.h"
#include "render_util.h"
#include "tap.h"

#define SIZE 65       /* odd: the centre pixel's ray passes exactly through LOOK_AT */
#define FOV_DEGREES 60.0

static const char *folder;

typedef struct {
    double x, y, z;
} vec;

static vec add(vec a, vec b) { return (vec){a.x + b.x, a.y + b.y, a.z + b.z}; }
static vec sub(vec a, vec b) { return (vec){a.x - b.x, a.y - b.y, a.z - b.z}; }
static vec scale(vec a, double s) { return (vec){a.x * s, a.y * s, a.z * s}; }
static double dot(vec a, vec b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static vec cross(vec a, vec b)
{
    return (vec){a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
static vec unit(vec a) { return scale(a, 1.0 / sqrt(dot(a, a))); }

/* The scene: the plane through LOOK_AT with normal NORMAL, the camera 7 units along the
 * normal, one light in front. Every component differs from the others. */
static const vec LOOK_AT = {1.5, -0.75, 2.25};
static const vec NORMAL = {2.0 / 7, 3.0 / 7, 6.0 / 7};
static const vec LIGHT = {2.5, 1.0, 5.0};
static const double LIGHT_COLOR[3] = {0.9, 0.8, 0.7};
/* Kd: these sRGB codes decoded (albedo_answer: as the G-buffer keeps them) */
static const int ALBEDO_CODE[3] = {203, 149, 89};
static const double NS = 3; /* shininess Ns / 3 = 1: a half-float normal moves it little */

static vec eye(void)
{
    return add(LOOK_AT, scale(NORMAL, 7.0));
}

/* The world point of the plane under pixel (px, py), from the camera of the scene: up +Y,
 * vertical field of view FOV_DEGREES, square image, row 0 at the top. */
static vec plane_point(int px, int py)
{
    vec forward = unit(sub(LOOK_AT, eye()));
    vec right = unit(cross(forward, (vec){0, 1, 0}));
    vec up = cross(right, forward);
    double t = tan(FOV_DEGREES * M_PI / 360.0);
    double nx = (px + 0.5) / SIZE * 2 - 1, ny = 1 - (py + 0.5) / SIZE * 2;
    vec ray = add(forward, add(scale(right, nx * t), scale(up, ny * t)));
    double along = dot(sub(LOOK_AT, eye()), NORMAL) / dot(ray, NORMAL);
    return add(eye(), scale(ray, along));
}

/* the material's Kd */
static double linear_albedo(int c)
{
    return srgb_decode(ALBEDO_CODE[c] / 255.0);
}

/* Kd as the G-buffer keeps it: what the albedo channels and the lighting read */
static double albedo_answer(int c)
{
    return stored_albedo(linear_albedo(c));
}

/* SCENE-FORMAT.md's lighting for one light: ambient 0.05, Phong with the specular
 * intensity of the stored red code, the original attenuation, no occlusion (SSAO off). */
static double lit(vec point, int c)
{
    vec to_light = sub(LIGHT, point);
    double d = sqrt(dot(to_light, to_light));
    vec l = scale(to_light, 1 / d);
    double n_dot_l = dot(NORMAL, l);
    vec reflected = sub(scale(NORMAL, 2 * n_dot_l), l);
    vec view = unit(sub(eye(), point));
    double specular = ALBEDO_CODE[0] / 255.0;
    double attenuation = 1.0 / (1.0 + 0.001 * d + 0.0008 * d * d);
    double highlight = specular * pow(fmax(dot(view, reflected), 0), NS / 3);
    double albedo = albedo_answer(c);
    return 0.05 * albedo + attenuation * (fmax(n_dot_l, 0) + highlight) * LIGHT_COLOR[c] * albedo;
}

/* A 40 x 40 quad through LOOK_AT, facing NORMAL, wound counter-clockwise seen from it. */
static void write_scene(void)
{
    vec a = unit(cross(NORMAL, (vec){0, 1, 0})), b = cross(NORMAL, a);
    char obj[2048];
    int used = snprintf(obj, sizeof obj, "mtllib tilted.mtl\n");
    static const int corner[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (int i = 0; i < 4; i++) {
        vec v = add(LOOK_AT, add(scale(a, 20.0 * corner[i][0]), scale(b, 20.0 * corner[i][1])));
        used += snprintf(obj + used, sizeof obj - (size_t)used, "v %.9g %.9g %.9g\n", v.x, v.y, v.z);
    }
    /* (a, b, NORMAL) is right-handed (b = N x a), so corners in +a, +b order run
     * counter-clockwise seen from the side NORMAL points to */
    snprintf(obj + used, sizeof obj - (size_t)used,
             "vn %.9g %.9g %.9g\nusemtl tilted\nf 1//1 2//1 3//1\nf 1//1 3//1 4//1\n", NORMAL.x,
             NORMAL.y, NORMAL.z);
    write_text_file(folder, "tilted.obj", obj);
    char mtl[256];
    snprintf(mtl, sizeof mtl, "newmtl tilted\nKd %.9g %.9g %.9g\nKs 1 1 1\nNs %g\n", linear_albedo(0),
             linear_albedo(1), linear_albedo(2), NS);
    write_text_file(folder, "tilted.mtl", mtl);
    vec e = eye();
    char scene[1024];
    snprintf(scene, sizeof scene,
             "[camera]\nfov %g\nposition %.9g %.9g %.9g\nlook_at %.9g %.9g %.9g\n"
             "[lights]\n%g %g %g | %g %g %g\n"
             "[models]\ntilted.obj 0 0 0 | 0 0 0 | 1 | -1 0 | 0\n",
             FOV_DEGREES, e.x, e.y, e.z, LOOK_AT.x, LOOK_AT.y, LOOK_AT.z, LIGHT.x, LIGHT.y,
             LIGHT.z, LIGHT_COLOR[0], LIGHT_COLOR[1], LIGHT_COLOR[2]);
    write_text_file(folder, "tilted.txt", scene);
}

typedef struct {
    const char *name;
    double expected;
} channel_answer;

/* The answer of every channel at pixel (px, py). */
static int answers_at(int px, int py, channel_answer out[14])
{
    vec p = plane_point(px, py);
    vec e = eye();
    double depth = dot(sub(p, e), unit(sub(LOOK_AT, e)));
    int n = 0;
    out[n++] = (channel_answer){"R", lit(p, 0)};
    out[n++] = (channel_answer){"G", lit(p, 1)};
    out[n++] = (channel_answer){"B", lit(p, 2)};
    out[n++] = (channel_answer){"A", 1.0};
    out[n++] = (channel_answer){"N.X", NORMAL.x};
    out[n++] = (channel_answer){"N.Y", NORMAL.y};
    out[n++] = (channel_answer){"N.Z", NORMAL.z};
    out[n++] = (channel_answer){"P.X", p.x};
    out[n++] = (channel_answer){"P.Y", p.y};
    out[n++] = (channel_answer){"P.Z", p.z};
    out[n++] = (channel_answer){"albedo.R", albedo_answer(0)};
    out[n++] = (channel_answer){"albedo.G", albedo_answer(1)};
    out[n++] = (channel_answer){"albedo.B", albedo_answer(2)};
    out[n++] = (channel_answer){"Z", depth};
    return n;
}

/* Tolerances: the normal and beauty targets are half floats (a normal comes back up to
 * 3e-4 short), so the beauty gets 0.2% of its value; the albedo is its stored code,
 * exactly, in float channels; positions and depths are exact to far better than 0.01. */
static double tolerance(const char *name, double expected)
{
    if (name[0] == 'P' || name[0] == 'Z')
        return 0.01;
    if (name[0] == 'N')
        return 2e-3;
    if (name[0] == 'a') /* albedo.* */
        return 1e-5;
    return 1e-3 + 2e-3 * fabs(expected);
}

/* Within each group (R G B, N.*, P.*, albedo.*) every pair of answers is further apart
 * than the sum of their tolerances: a swap of any two channels changes a value beyond it. */
static int groups_distinct(const channel_answer *a)
{
    static const int groups[4][3] = {{0, 1, 2}, {4, 5, 6}, {7, 8, 9}, {10, 11, 12}};
    for (int g = 0; g < 4; g++)
        for (int i = 0; i < 3; i++)
            for (int j = i + 1; j < 3; j++) {
                const channel_answer *x = &a[groups[g][i]], *y = &a[groups[g][j]];
                if (fabs(x->expected - y->expected) <=
                    tolerance(x->name, x->expected) + tolerance(y->name, y->expected))
                    return 0;
            }
    return 1;
}

static void check_pixel(const em_image *image, int px, int py)
{
    channel_answer answers[14];
    int count = answers_at(px, py, answers);
    TAP_OK(groups_distinct(answers), "pixel (%d, %d): the answers of R G B, N, P and albedo "
           "differ from channel to channel", px, py);
    for (int i = 0; i < count; i++) {
        double got = em_image_value(image, answers[i].name, px, py);
        TAP_NEAR(got, answers[i].expected, tolerance(answers[i].name, answers[i].expected),
                 "pixel (%d, %d): channel %s is %.4f", px, py, answers[i].name,
                 answers[i].expected);
    }
}

static void test_channels(void)
{
    write_scene();
    int rc = run_emerald("render %s/tilted.txt -s %dx%d --ssao off -q --aov "
                         "position,normal,albedo,depth --exr-float -o %s/tilted.exr",
                         folder, SIZE, SIZE, folder);
    TAP_OK(rc == 0, "the tilted plane renders to EXR with AOVs (exit %d)", rc);
    char path[1024];
    snprintf(path, sizeof path, "%s/tilted.exr", folder);
    em_image image = {0};
    em_error err = {0};
    int read = em_exr_read(path, &image, &err);
    TAP_OK(read == 0, "the EXR reads back: %s", read ? err.message : "ok");
    TAP_OK(image.width == SIZE && image.height == SIZE && image.channel_count == 14,
           "%dx%d with 14 channels (R G B A, N.*, P.*, albedo.*, Z): %dx%d, %d channels", SIZE,
           SIZE, image.width, image.height, image.channel_count);
    /* the centre (on LOOK_AT) and two pixels in opposite corners of the plane's image */
    static const int pixels[3][2] = {{SIZE / 2, SIZE / 2}, {10, 52}, {55, 8}};
    for (int i = 0; i < 3; i++)
        check_pixel(&image, pixels[i][0], pixels[i][1]);
    em_image_free(&image);
}

int main(void)
{
    folder = make_temp_folder();
    if (!folder) {
        TAP_OK(0, "cannot make a temporary folder");
        return tap_done();
    }
    test_channels();
    remove_temp_folder(folder);
    return tap_done();
}
