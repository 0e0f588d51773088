/* Every model in ../shared/models renders non-blank through the real binary, and the ones
 * with textures render textured. Skips (with a message) when ../shared is absent.
 *
 * "Textured" is checked with ambient light only and SSAO off: each pixel is then the
 * material's albedo itself, so an untextured material shows one colour per material and a
 * textured one shows many. */
#include <sys/stat.h>

#include "render_util.h"
#include "tap.h"

#define MODELS "../shared/models"
#define WIDTH 160
#define HEIGHT 120

typedef struct {
    const char *path; /* below MODELS */
    int textured;
} model_case;

static const model_case CASES[] = {
    {"spider/spider.obj", 1},
    {"wuson/WusonOBJ.obj", 0},
    {"duck/duck.dae", 1},
    {"teapots/teapots.DAE", 0},
    {"box-textured/BoxTextured.gltf", 1},
    {"emerald/cube/cube.obj", 0},
    {"emerald/sphere/sphere.obj", 0},
};

static const char *folder;

/* Covered pixels (not the black background) and distinct colours among them. */
static void measure(const test_image *image, double *coverage, int *colours)
{
    static unsigned char seen[1 << 15]; /* 5 bits per channel */
    memset(seen, 0, sizeof seen);
    long covered = 0;
    *colours = 0;
    for (int y = 0; y < image->height; y++)
        for (int x = 0; x < image->width; x++) {
            const unsigned char *p = pixel_at(image, x, y);
            if (p[0] == 0 && p[1] == 0 && p[2] == 0)
                continue;
            covered++;
            int key = (p[0] >> 3) << 10 | (p[1] >> 3) << 5 | (p[2] >> 3);
            if (!seen[key]) {
                seen[key] = 1;
                (*colours)++;
            }
        }
    *coverage = (double)covered / (image->width * image->height);
}

static int render_case(const model_case *c, const char *tag, const char *extra,
                       const char *render_section, test_image *image)
{
    char scene[2048], name[64], png[1024];
    snprintf(name, sizeof name, "%s.txt", tag);
    snprintf(scene, sizeof scene,
             "[render]\n%s\n[models]\n%s/%s/%s 0 0 0 | 0 0 0 | 1 | -1 0 | 0\n",
             render_section, getenv("PWD") ? getenv("PWD") : ".", MODELS, c->path);
    write_text_file(folder, name, scene);
    snprintf(png, sizeof png, "%s/%s.png", folder, tag);
    int rc = run_emerald("render %s/%s -s %dx%d -q %s -o %s", folder, name, WIDTH, HEIGHT,
                         extra, png);
    if (rc != 0)
        return rc;
    return read_png_rgb(png, image) ? -1 : 0;
}

static void test_model(const model_case *c, int index)
{
    char tag[32];
    test_image image;
    double coverage;
    int colours;

    snprintf(tag, sizeof tag, "lit%d", index);
    int rc = render_case(c, tag, "", "ambient 0.3", &image);
    TAP_OK(rc == 0, "%s renders (exit %d)", c->path, rc);
    if (rc == 0) {
        measure(&image, &coverage, &colours);
        TAP_OK(coverage > 0.02, "%s is not blank with SSAO on: %.1f%% of the frame covered",
               c->path, coverage * 100);
        free(image.rgb);
    }

    snprintf(tag, sizeof tag, "albedo%d", index);
    rc = render_case(c, tag, "--ssao off", "ambient 1", &image);
    if (rc != 0) {
        TAP_OK(0, "%s renders with ambient light only (exit %d)", c->path, rc);
        return;
    }
    measure(&image, &coverage, &colours);
    free(image.rgb);
    if (c->textured)
        TAP_OK(colours >= 16, "%s shows its texture: %d distinct albedo colours", c->path, colours);
    else
        TAP_OK(colours < 8, "%s has no texture: %d distinct albedo colours", c->path, colours);
}

int main(void)
{
    struct stat info;
    if (stat(MODELS, &info) != 0) {
        printf("1..0 # SKIP %s is absent (run from the repository root beside ../shared)\n", MODELS);
        return 0;
    }
    folder = make_temp_folder();
    if (!folder) {
        TAP_OK(0, "cannot make a temporary folder");
        return tap_done();
    }
    for (size_t i = 0; i < sizeof CASES / sizeof CASES[0]; i++)
        test_model(&CASES[i], (int)i);
    remove_temp_folder(folder);
    return tap_done();
}
