/* --ssao-resolution half against full (issue 12), through the real binary, on the AO
 * cases of tests/ao (cube and sphere on a floor, demo frame 0) with both methods:
 *  - the blurred AO of half is within a bound of full's: mean abs difference over the
 *    covered pixels <= HALF_MAE_BOUND (the max is printed);
 *  - no halo: pixels beside a nearer silhouette (tests/ao's definition) keep full's value,
 *    mean abs difference <= HALO_BOUND, since the upsample takes no texel off the pixel's
 *    own surface;
 *  - an open flat floor (nothing on it) stays 1 at half: no darkening from the upsample;
 *  - at half the term a pixel is lit with (the lighting pass upsamples it itself) is the
 *    ssao AOV's (a full-size target's) bit for bit: on tests/ao/white.txt, white and lit
 *    by ambient 1 alone, a covered pixel's red is its term.
 * No ray tracing: full resolution is the answer here; test_ao and make ao-check measure
 * both against the ray-traced reference. */
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>

#include "ao_cases.h"
#include "render_util.h"
#include "tap.h"

#define WIDTH 320
#define HEIGHT 180
#define HALF_MAE_BOUND 0.02
#define HALO_BOUND 0.03
#define OPEN_FLOOR_BOUND 0.02
#define OPEN_ABOVE 0.99 /* an open pixel, at full resolution */

typedef struct {
    int pixels, halo_pixels;
    double mae, max, halo_mae, halo_bias;
} half_error;

static void compare(const ao_gbuffer *full, const ao_gbuffer *half, float radius, half_error *e)
{
    memset(e, 0, sizeof *e);
    for (int y = 0; y < full->height; y++)
        for (int x = 0; x < full->width; x++) {
            int i = y * full->width + x;
            if (!full->covered[i])
                continue;
            double d = half->ao[i] - full->ao[i];
            e->pixels++;
            e->mae += fabs(d);
            e->max = fmax(e->max, fabs(d));
            if (full->ao[i] > OPEN_ABOVE && ao_beside_nearer_silhouette(full, x, y, radius)) {
                e->halo_pixels++;
                e->halo_mae += fabs(d);
                e->halo_bias += d;
            }
        }
    e->mae /= e->pixels > 0 ? e->pixels : 1;
    e->halo_mae /= e->halo_pixels > 0 ? e->halo_pixels : 1;
    e->halo_bias /= e->halo_pixels > 0 ? e->halo_pixels : 1;
}

static bool render_pair(const ao_case *c, const char *method, const char *folder,
                        ao_gbuffer *full, ao_gbuffer *half)
{
    memset(full, 0, sizeof *full);
    memset(half, 0, sizeof *half);
    bool ok = ao_case_render_at(c, method, "full", WIDTH, HEIGHT, folder, full) == 0 &&
              ao_case_render_at(c, method, "half", WIDTH, HEIGHT, folder, half) == 0;
    TAP_OK(ok, "%s, %s: renders at full and half resolution", c->name, method);
    return ok;
}

static void half_near_full(const ao_case *c, const char *method, const char *folder)
{
    ao_gbuffer full, half;
    if (render_pair(c, method, folder, &full, &half)) {
        half_error e;
        compare(&full, &half, c->radius, &e);
        TAP_OK(e.mae <= HALF_MAE_BOUND, "%s, %s: half vs full MAE %.4f <= %g (max %.3f, %d px)",
               c->name, method, e.mae, HALF_MAE_BOUND, e.max, e.pixels);
        /* full hemisphere's box blur crosses silhouettes: no halo-free answer to hold to */
        if (strcmp(method, "gtao") == 0)
            TAP_OK(e.halo_pixels > 50 && e.halo_mae <= HALO_BOUND,
                   "%s, %s: open pixels beside nearer silhouettes (%d px) keep full's AO at "
                   "half: mean abs difference %.4f <= %g (bias %+.4f)",
                   c->name, method, e.halo_pixels, e.halo_mae, HALO_BOUND, e.halo_bias);
    }
    ao_gbuffer_free(&full);
    ao_gbuffer_free(&half);
}

/* The cube case's floor alone, seen by the same camera. */
static bool write_floor_scene(const char *folder, char *path, size_t size)
{
    char root[1024];
    if (!getcwd(root, sizeof root))
        return false;
    snprintf(path, size, "%s/floor.txt", folder);
    FILE *file = fopen(path, "w");
    if (!file)
        return false;
    fprintf(file, "[lights]\n0 8 6 | 1 1 1\n\n[models]\n"
                  "%s/scenes/demo/floor.obj 0 0 0 | 0 0 0 | 1 | -1 0 | 0\n\n"
                  "[camera]\nposition 2.6 2.8 4.2\nlook_at 0 0.7 0\n",
            root);
    return fclose(file) == 0;
}

/* The most that half's AO falls below full's where full's says open (>= OPEN_ABOVE):
 * the floor but its far rim, which both resolutions darken alike (a grazing horizon). */
static double darkest_where_open(const ao_gbuffer *full, const ao_gbuffer *half, int *pixels)
{
    double darkening = 0;
    *pixels = 0;
    for (int i = 0; i < full->width * full->height; i++)
        if (full->covered[i] && full->ao[i] >= OPEN_ABOVE) {
            (*pixels)++;
            darkening = fmax(darkening, full->ao[i] - half->ao[i]);
        }
    return darkening;
}

static void open_floor_stays_open(const char *method, const char *folder)
{
    char path[1200];
    bool written = write_floor_scene(folder, path, sizeof path);
    TAP_OK(written, "an open floor scene");
    if (!written)
        return;
    ao_case floor_case = {"open floor", path, 0, 0.5f};
    ao_gbuffer full, half;
    if (render_pair(&floor_case, method, folder, &full, &half)) {
        int pixels;
        double darkening = darkest_where_open(&full, &half, &pixels);
        TAP_OK(pixels > WIDTH * HEIGHT / 4 && darkening <= OPEN_FLOOR_BOUND,
               "open floor, %s: half-resolution AO stays open where full's is: at most %.4f "
               "<= %g darker (%d px)", method, darkening, OPEN_FLOOR_BOUND, pixels);
    }
    ao_gbuffer_free(&full);
    ao_gbuffer_free(&half);
}

/* Covered pixels whose lit red differs from the ssao AOV, and those below open. */
static int lit_off_the_aov(const ao_gbuffer *g, int *occluded)
{
    int differing = 0;
    *occluded = 0;
    for (int i = 0; i < g->width * g->height; i++)
        if (g->covered[i]) {
            differing += g->lit[i] != g->ao[i];
            *occluded += g->ao[i] < OPEN_ABOVE;
        }
    return differing;
}

static void lit_term_is_the_aov(const char *method, const char *folder)
{
    static const ao_case white = {"white box", "tests/ao/white.txt", 0, 0.5f};
    ao_gbuffer half;
    int occluded = 0, differing = -1;
    if (ao_case_render_at(&white, method, "half", WIDTH, HEIGHT, folder, &half) == 0)
        differing = lit_off_the_aov(&half, &occluded);
    TAP_OK(differing == 0 && occluded > 500,
           "white box, %s at half: the term each pixel is lit with is the ssao AOV's, bit for "
           "bit (%d pixels differ; %d below %g)", method, differing, occluded, OPEN_ABOVE);
    ao_gbuffer_free(&half);
}

int main(void)
{
    char *folder = make_temp_folder();
    TAP_OK(folder != NULL, "temporary folder");
    if (!folder)
        return tap_done();
    static const char *const methods[] = {"hemisphere", "gtao"};
    for (int m = 0; m < 2; m++) {
        for (int c = 0; c < AO_CASE_COUNT; c++)
            if (strcmp(AO_CASES[c].name, "figure (wuson)") != 0) /* the slowest to load */
                half_near_full(&AO_CASES[c], methods[m], folder);
        open_floor_stays_open(methods[m], folder);
        lit_term_is_the_aov(methods[m], folder);
    }
    remove_temp_folder(folder);
    return tap_done();
}
