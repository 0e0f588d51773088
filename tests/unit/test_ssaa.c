/* --ssaa N: a frame rendered at N times the size and box-filtered down in linear light.
 * Known answer: the demo frame at 320x180 with --ssaa 4 equals the same frame rendered
 * at 1280x720 and box-filtered to 320x180 by this test, to >= 40 dB PSNR (SSAO off, as
 * its noise tiles by pixel), for the beauty (EXR, linear) and the albedo AOV; the normal
 * AOV is not averaged: it is the 1280x720 render's sample (2, 2) of each 4x4 block. */
#include "exr.h"
#include "render_util.h"
#include "tap.h"

#define W 320
#define H 180
#define N 4

static const char *folder;

static int render(const char *options, const char *name, em_image *image)
{
    int rc = run_emerald("render scenes/demo.txt -f 60 --ssao off -q --aov albedo,normal %s "
                         "-o %s/%s",
                         options, folder, name);
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", folder, name);
    em_error err = {0};
    memset(image, 0, sizeof *image);
    return rc == 0 ? em_exr_read(path, image, &err) : -1;
}

static double clamp01(double x)
{
    return x < 0 ? 0 : x > 1 ? 1 : x;
}

/* PSNR (peak 1, values clamped to 0..1) of small's channel against big's box-filtered. */
static double psnr_filtered(const em_image *small, const em_image *big,
                            const char *channel)
{
    int si = em_image_find_channel(small, channel), bi = em_image_find_channel(big, channel);
    const em_image_channel *s = si >= 0 ? &small->channels[si] : NULL;
    const em_image_channel *b = bi >= 0 ? &big->channels[bi] : NULL;
    if (!s || !b || small->width != W || big->width != W * N)
        return 0;
    double squared = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            double sum = 0;
            for (int j = 0; j < N; j++)
                for (int i = 0; i < N; i++)
                    sum += b->values[(size_t)(y * N + j) * (W * N) + x * N + i];
            double d = clamp01(sum / (N * N)) - clamp01(s->values[(size_t)y * W + x]);
            squared += d * d;
        }
    double mse = squared / (W * H);
    return mse > 0 ? 10 * log10(1 / mse) : 200;
}

/* Largest difference of small's channel from big's sample (N/2, N/2) of each block. */
static double sampled_difference(const em_image *small, const em_image *big,
                                 const char *channel)
{
    int si = em_image_find_channel(small, channel), bi = em_image_find_channel(big, channel);
    const em_image_channel *s = si >= 0 ? &small->channels[si] : NULL;
    const em_image_channel *b = bi >= 0 ? &big->channels[bi] : NULL;
    if (!s || !b || small->width != W || big->width != W * N)
        return INFINITY;
    double worst = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            double d = s->values[(size_t)y * W + x] -
                       b->values[(size_t)(y * N + N / 2) * (W * N) + x * N + N / 2];
            worst = fmax(worst, fabs(d));
        }
    return worst;
}

/* The scene's [render] ssaa gives the frame --ssaa gives: a tilted triangle's edges. */
static void test_scene_key(void)
{
    write_text_file(folder, "tri.obj", "v -2 -1.3 0\nv 2.2 -0.4 0\nv 0.3 1.7 0\nvn 0 0 1\nf 1//1 2//1 3//1\n");
    const char *scene = "[camera]\nposition 0 0 6\nlook_at 0 0 0\n[lights]\n0 0 4 | 1 1 1\n"
                        "[models]\ntri.obj 0 0 0 | 0 0 0 | 1 | -1 0 | 0\n";
    char keyed[512];
    snprintf(keyed, sizeof keyed, "%s[render]\nssaa 3\n", scene);
    write_text_file(folder, "tri.txt", scene);
    write_text_file(folder, "tri_key.txt", keyed);
    int rc = run_emerald("render %s/tri_key.txt -s 48x32 --ssao off -q -o %s/key.png", folder, folder) |
             run_emerald("render %s/tri.txt -s 48x32 --ssao off --ssaa 3 -q -o %s/option.png", folder, folder) |
             run_emerald("render %s/tri.txt -s 48x32 --ssao off -q -o %s/none.png", folder, folder);
    char path[3][1024];
    const char *names[3] = {"key.png", "option.png", "none.png"};
    test_image images[3];
    int read = 0;
    for (int i = 0; i < 3; i++) {
        snprintf(path[i], sizeof path[i], "%s/%s", folder, names[i]);
        read |= read_png_rgb(path[i], &images[i]);
    }
    TAP_OK(rc == 0 && read == 0, "the triangle renders with [render] ssaa 3, --ssaa 3 and neither");
    if (rc || read)
        return;
    size_t bytes = (size_t)48 * 32 * 3;
    TAP_OK(memcmp(images[0].rgb, images[1].rgb, bytes) == 0, "[render] ssaa 3 is --ssaa 3");
    TAP_OK(memcmp(images[0].rgb, images[2].rgb, bytes) != 0, "and differs from no anti-aliasing");
    for (int i = 0; i < 3; i++)
        free(images[i].rgb);
}

int main(void)
{
    folder = make_temp_folder();
    if (!folder) {
        TAP_OK(0, "cannot make a temporary folder");
        return tap_done();
    }
    em_image small, big, plain;
    TAP_OK(render("-s 320x180 --ssaa 4 --exr-float", "small.exr", &small) == 0 &&
               small.width == W && small.height == H,
           "--ssaa 4 renders a 320x180 EXR");
    TAP_OK(render("-s 1280x720 --exr-float", "big.exr", &big) == 0, "the 1280x720 reference renders");
    TAP_OK(render("-s 320x180 --exr-float", "plain.exr", &plain) == 0, "the plain 320x180 frame renders");
    static const char *const beauty[] = {"R", "G", "B", "A"};
    for (int c = 0; c < 4; c++) {
        double psnr = psnr_filtered(&small, &big, beauty[c]);
        TAP_OK(psnr >= 40, "beauty %s: --ssaa 4 is the box-filtered 1280x720 frame (%.1f dB)",
               beauty[c], psnr);
    }
    double albedo = psnr_filtered(&small, &big, "albedo.G");
    TAP_OK(albedo >= 40, "albedo AOV: averaged in linear light (%.1f dB)", albedo);
    double without = psnr_filtered(&plain, &big, "G");
    TAP_OK(without < 40, "without --ssaa the frame is not the filtered one (%.1f dB)", without);
    TAP_NEAR(sampled_difference(&small, &big, "N.Y"), 0.0, 1e-3,
             "normal AOV: not averaged, the block's sample (2, 2)");
    TAP_OK(run_emerald("render scenes/demo.txt -s 32x18 --ssaa 5 -q -o %s/x.png 2>/dev/null",
                       folder) == 2,
           "--ssaa 5 is a usage error (exit 2)");
    test_scene_key();
    em_image_free(&small);
    em_image_free(&big);
    em_image_free(&plain);
    remove_temp_folder(folder);
    return tap_done();
}
