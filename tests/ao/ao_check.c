/* ao_check: `make ao-check`, the AO error table of issue 13 (a benchmark, not a test):
 * every case of ao_cases.c and every method against the ray-traced reference, as a
 * Markdown table. Usage: ao_check [WIDTH HEIGHT RAYS] (default 320 180 512). */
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

int main(int argc, char **argv)
{
    int width = argc > 3 ? atoi(argv[1]) : 320, height = argc > 3 ? atoi(argv[2]) : 180;
    int rays = argc > 3 ? atoi(argv[3]) : 512;
    /* method, --ssao-resolution, the row's name */
    static const char *const methods[][3] = {
        {"hemisphere", "full", "hemisphere"}, {"gtao", "full", "gtao"}, {"gtao", "half", "gtao half"}};
    const int method_count = sizeof methods / sizeof methods[0];
    char folder[] = "/tmp/emerald-ao-check-XXXXXX";
    if (!mkdtemp(folder))
        return 4;
    printf("AO against a ray-traced reference (%d rays per pixel), %dx%d, blurred AO\n\n",
           rays, width, height);
    printf("| case (R) | method | MAE | RMSE | bias | r | crease bias (ref < 0.7) | halo |\n");
    printf("| --- | --- | --- | --- | --- | --- | --- | --- |\n");
    int rc = 0;
    for (int c = 0; c < AO_CASE_COUNT && !rc; c++) {
        float *reference = malloc(sizeof(float) * (size_t)width * (size_t)height);
        char name[128];
        snprintf(name, sizeof name, "%s (%g)", AO_CASES[c].name, (double)AO_CASES[c].radius);
        for (int m = 0; m < method_count && !rc; m++) {
            ao_gbuffer g;
            if (!reference || ao_case_render_at(&AO_CASES[c], methods[m][0], methods[m][1], width,
                                                height, folder, &g)) {
                rc = 1;
                break;
            }
            if (m == 0 && ao_case_reference(&AO_CASES[c], &g, rays, reference))
                rc = 1;
            ao_metrics metrics;
            if (!rc) {
                ao_measure(&g, reference, false, AO_CASES[c].radius, &metrics);
                row(name, methods[m][2], &metrics);
                if (m == 0)
                    dump(AO_CASES[c].name, "reference", reference, width, height);
                char dump_name[64], raw_name[80];
                snprintf(dump_name, sizeof dump_name, "%s-%s", methods[m][0], methods[m][1]);
                dump(AO_CASES[c].name, dump_name, g.ao, width, height);
                snprintf(raw_name, sizeof raw_name, "%s-raw", dump_name);
                dump(AO_CASES[c].name, raw_name, g.ao_raw, width, height);
            }
            ao_gbuffer_free(&g);
        }
        free(reference);
        fflush(stdout);
    }
    char command[128];
    snprintf(command, sizeof command, "rm -rf '%s'", folder);
    if (system(command) != 0)
        fprintf(stderr, "ao_check: could not remove %s\n", folder);
    return rc;
}
