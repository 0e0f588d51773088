/* Ambient occlusion against a ray-traced reference (issue 13), through the real binary:
 *  - the reference (tests/ao/ao_reference.c) matches the closed form of a floor beside a
 *    vertical face: 1 - (acos a - a sqrt(1 - a^2)) / pi, a = d / R;
 *  - `--ao gtao` on every case of tests/ao/ao_cases.c (cube and sphere on a floor, the
 *    Wuson figure, demo frame 0) meets issue 13's targets: MAE <= 0.03, crease bias within
 *    +-0.08, Pearson r >= 0.9, halo bias >= -0.02;
 *  - so does `--ao gtao --ssao-resolution half` (README, the ao-check table);
 *  - an overhang blocks only its own span of angles (shaders/gtao.frag.glsl): the
 *    figure's r at full size stays above what a height field there gives;
 *  - at half size, where no back faces are drawn, a ball's back is guessed from its
 *    curvature (shaders/ao_coverage.frag.glsl): the sphere's crease bias at half size is
 *    a hard target (+0.235 without the guess).
 * Low resolution and few rays keep it short; `make ao-check` prints the full table. */
#include <stdbool.h>
#include <string.h>

#include "ao_cases.h"
#include "render_util.h"
#include "tap.h"

#define WIDTH 320
#define HEIGHT 180
#define RAYS 100 /* 10 x 10 strata */
/* At half size two figures sit at their bounds (the figure's r 0.9005, the demo's MAE
 * 0.029 in ao-check), where 100 rays' noise in the reference decides (r 0.896): those
 * runs take ao-check's 512. */
#define RAYS_HALF 512

static void closed_form_matches_reference(void)
{
    ao_mesh mesh;
    /* the crate spans x, z in [-1, 1] and y in [0, 2]: its +Z face is 2 wide and 2 high,
     * an infinite wall for every ray of length R = 0.5 from the floor before its middle */
    bool loaded = ao_mesh_from_scene("tests/ao/cube.txt", 0, &mesh) == 0;
    TAP_OK(loaded, "the cube case's triangles load (%d)", loaded ? mesh.triangle_count : 0);
    if (!loaded)
        return;
    const float radius = 0.5f, up[3] = {0, 1, 0};
    const double distances[] = {0.01, 0.05, 0.1, 0.2, 0.3, 0.4, 0.49, 0.6};
    for (size_t i = 0; i < sizeof distances / sizeof distances[0]; i++) {
        float p[3] = {0.0f, 0.0f, 1.0f + (float)distances[i]};
        double traced = ao_visibility(&mesh, p, up, radius, 4096, (unsigned)i);
        TAP_NEAR(traced, ao_closed_form(distances[i], radius), 0.015,
                 "floor at d = %.2f R from a vertical face: ray traced %.3f, closed form %.3f",
                 distances[i] / radius, traced, ao_closed_form(distances[i], radius));
    }
    ao_mesh_free(&mesh);
}

static void gtao_meets_targets(const ao_case *c, bool half, const char *folder)
{
    ao_gbuffer g;
    const char *size = half ? "half" : "full", *name = c->name;
    bool rendered = ao_case_render_at(c, "gtao", size, WIDTH, HEIGHT, folder, &g) == 0;
    TAP_OK(rendered, "%s: renders with --ao gtao --ssao-resolution %s", name, size);
    if (!rendered)
        return;
    float *reference = malloc(sizeof(float) * (size_t)WIDTH * HEIGHT);
    bool traced = reference && ao_case_reference(c, &g, half ? RAYS_HALF : RAYS, reference) == 0;
    TAP_OK(traced, "%s: reference ray traced", c->name);
    if (traced) {
        ao_metrics m;
        ao_measure(&g, reference, false, c->radius, &m);
        TAP_OK(m.crease_pixels > 50 && m.halo_pixels > 50,
               "%s, %s: the frame has creases (%d px) and open pixels beside nearer "
               "silhouettes (%d px) to measure", name, size, m.crease_pixels, m.halo_pixels);
        TAP_OK(m.mae <= 0.03, "%s, %s: MAE %.4f <= 0.03", name, size, m.mae);
        TAP_OK(fabs(m.crease_bias) <= 0.08, "%s, %s: crease bias %+.3f within +-0.08", name,
               size, m.crease_bias);
        TAP_OK(m.pearson_r >= 0.9, "%s, %s: Pearson r %.4f >= 0.9", name, size, m.pearson_r);
        TAP_OK(m.halo_bias >= -0.02, "%s, %s: halo bias %+.3f >= -0.02", name, size,
               m.halo_bias);
        if (!half && strcmp(name, "figure (wuson)") == 0)
            TAP_OK(m.pearson_r >= 0.91,
                   "%s, full: Pearson r %.3f >= 0.91, as an overhang (the floor under the "
                   "belly) blocks only its own span (0.903 when it blocks as a height field)",
                   name, m.pearson_r);
    }
    free(reference);
    ao_gbuffer_free(&g);
}

int main(void)
{
    closed_form_matches_reference();
    char *folder = make_temp_folder();
    TAP_OK(folder != NULL, "temporary folder");
    if (folder) {
        for (int c = 0; c < AO_CASE_COUNT; c++) {
            gtao_meets_targets(&AO_CASES[c], false, folder);
            gtao_meets_targets(&AO_CASES[c], true, folder);
        }
        remove_temp_folder(folder);
    }
    return tap_done();
}
