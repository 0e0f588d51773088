/* ao_check: `make ao-check`, the AO error table of issue 13 (a benchmark, not a test):
 * every case of ao_cases.c and every method against the ray-traced reference, as a
 * Markdown table; with AO_REAL=1 the real assets' cases too. Usage: ao_check [WIDTH
 * HEIGHT RAYS] (default 320 180 512). */
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "ao_cases.h"

/* AO_DUMP=FOLDER: one greyscale PGM per image (reference, each method), to look at. */
static void dump(const char *case_name, const char *what, const float *values, int width,
                 int height)
{
    const char *folder = getenv("AO_DUMP");
    if (!folder || !*folder)
        return;
    char path[1024];
    snprintf(path, sizeof path, "%s/%.4s-%s.pgm", folder, case_name, what);
    FILE *file = fopen(path, "wb");
    if (!file)
        return;
    fprintf(file, "P5\n%d %d\n255\n", width, height);
    for (int i = 0; i < width * height; i++) {
        float v = values[i] < 0 ? 0 : values[i] > 1 ? 1 : values[i];
        fputc((int)(v * 255.0f + 0.5f), file);
    }
    fclose(file);
}

static void row(const char *case_name, const char *method, const ao_metrics *m)
{
    printf("| %s | %s | %.3f | %.3f | %+.3f | %.3f | %+.3f (%d px) | %+.3f (%d px) |\n",
           case_name, method, m->mae, m->rmse, m->bias, m->pearson_r, m->crease_bias,
           m->crease_pixels, m->halo_bias, m->halo_pixels);
}

/* method, --ssao-resolution, the row's name */
static const char *const METHODS[][3] = {
    {"hemisphere", "full", "hemisphere"}, {"gtao", "full", "gtao"}, {"gtao", "half", "gtao half"}};
#define METHOD_COUNT ((int)(sizeof METHODS / sizeof METHODS[0]))

typedef struct {
    int width, height, rays;
    const char *folder; /* the renders' */
} check_setup;

/* One method's row of case c against its reference (traced from the first method's
 * G-buffer: every method renders the same one). 0, or 1 on a failure (printed). */
static int measure_method(const ao_case *c, int m, const check_setup *setup, float *reference)
{
    ao_gbuffer g;
    if (ao_case_render_at(c, METHODS[m][0], METHODS[m][1], setup->width, setup->height,
                          setup->folder, &g))
        return 1;
    if (m == 0 && ao_case_reference(c, &g, setup->rays, reference)) {
        ao_gbuffer_free(&g);
        return 1;
    }
    char name[128], dump_name[64], raw_name[80];
    snprintf(name, sizeof name, "%s (%g)", c->name, (double)c->radius);
    ao_metrics metrics;
    ao_measure(&g, reference, false, c->radius, &metrics);
    row(name, METHODS[m][2], &metrics);
    if (m == 0)
        dump(c->name, "reference", reference, setup->width, setup->height);
    snprintf(dump_name, sizeof dump_name, "%s-%s", METHODS[m][0], METHODS[m][1]);
    dump(c->name, dump_name, g.ao, setup->width, setup->height);
    snprintf(raw_name, sizeof raw_name, "%s-raw", dump_name);
    dump(c->name, raw_name, g.ao_raw, setup->width, setup->height);
    ao_gbuffer_free(&g);
    return 0;
}

/* Every method's row of case c. 0, or 1 on a failure. */
static int measure_case(const ao_case *c, const check_setup *setup)
{
    float *reference = malloc(sizeof(float) * (size_t)setup->width * (size_t)setup->height);
    int rc = reference ? 0 : 1;
    for (int m = 0; m < METHOD_COUNT && !rc; m++)
        rc = measure_method(c, m, setup, reference);
    free(reference);
    fflush(stdout);
    return rc;
}

int main(int argc, char **argv)
{
    check_setup setup = {argc > 3 ? atoi(argv[1]) : 320, argc > 3 ? atoi(argv[2]) : 180,
                         argc > 3 ? atoi(argv[3]) : 512, NULL};
    const char *real = getenv("AO_REAL");
    char folder[] = "/tmp/emerald-ao-check-XXXXXX";
    if (!mkdtemp(folder))
        return 4;
    setup.folder = folder;
    printf("AO against a ray-traced reference (%d rays per pixel), %dx%d, blurred AO\n\n",
           setup.rays, setup.width, setup.height);
    printf("| case (R) | method | MAE | RMSE | bias | r | crease bias (ref < 0.7) | halo |\n");
    printf("| --- | --- | --- | --- | --- | --- | --- | --- |\n");
    int rc = 0;
    for (int c = 0; c < AO_CASE_COUNT && !rc; c++)
        rc = measure_case(&AO_CASES[c], &setup);
    for (int c = 0; real && *real == '1' && c < AO_REAL_CASE_COUNT && !rc; c++)
        rc = measure_case(&AO_REAL_CASES[c], &setup);
    char command[128];
    snprintf(command, sizeof command, "rm -rf '%s'", folder);
    if (system(command) != 0)
        fprintf(stderr, "ao_check: could not remove %s\n", folder);
    return rc;
}
