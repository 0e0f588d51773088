/* image: the comparison metrics on synthetic images with known answers (identical, a
 * constant offset, one changed pixel, constant planes for SSIM, NaNs), channel pairing,
 * PNG 8/16-bit and EXR loading, and the heat map colours. */
#include <math.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "exr.h"
#include "image.h"
#include "tap.h"

#define W 16
#define H 12

static const char *const RGB[] = {"R", "G", "B"};

/* A smooth, non-constant pattern in 0.2..0.7, different per channel. */
static float pattern(int x, int y, int c)
{
    return 0.2f + 0.5f * (float)((x * 7 + y * 3 + c * 5) % 17) / 16.0f;
}

static void make_rgb(em_image *image, float offset)
{
    em_error err = {0};
    if (em_image_init(image, W, H, RGB, 3, &err)) {
        printf("Bail out! %s\n", err.message);
        exit(1);
    }
    for (int c = 0; c < 3; c++)
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++)
                image->channels[c].values[y * W + x] = pattern(x, y, c) + offset;
}

/* Pairs the default channels and compares; fails the test on any error. */
static int compare(const em_image *a, const em_image *b, const char *list, em_image_diff *diff)
{
    em_error err = {0};
    em_channel_pairs pairs;
    if (em_image_pair_channels(a, b, list, &pairs, &err) ||
        em_image_compare(a, b, &pairs, diff, &err)) {
        printf("# %s\n", err.message);
        return -1;
    }
    return pairs.count;
}

static void test_identical(void)
{
    em_image a, b;
    make_rgb(&a, 0);
    make_rgb(&b, 0);
    em_image_diff diff;
    TAP_OK(compare(&a, &b, NULL, &diff) == 3, "identical: R,G,B are compared");
    TAP_OK(diff.mean_abs == 0 && diff.max_abs == 0 && diff.rmse == 0,
           "identical: mean, max and RMSE are 0");
    TAP_OK(isinf(diff.psnr) && diff.psnr > 0, "identical: PSNR is +inf");
    TAP_NEAR(diff.ssim, 1.0, 1e-12, "identical: SSIM is 1");
    TAP_OK(em_image_count_over(&diff, 0) == 0, "identical: no pixel over 0");
    em_image_diff_free(&diff);
    em_image_free(&a);
    em_image_free(&b);
}

static void test_constant_offset(void)
{
    const double d = 0.125; /* exact in binary: the differences are exactly d */
    em_image a, b;
    make_rgb(&a, 0);
    make_rgb(&b, (float)d);
    em_image_diff diff;
    compare(&a, &b, NULL, &diff);
    TAP_NEAR(diff.mean_abs, d, 1e-7, "offset 0.125: mean abs error 0.125");
    TAP_NEAR(diff.max_abs, d, 1e-7, "offset 0.125: max abs error 0.125");
    TAP_NEAR(diff.rmse, d, 1e-7, "offset 0.125: RMSE 0.125");
    TAP_NEAR(diff.psnr, -20 * log10(d), 1e-5, "offset 0.125: PSNR = -20 log10(0.125) = 18.06 dB");
    TAP_OK(diff.ssim < 1 && diff.ssim > 0.5, "offset 0.125: SSIM %.4f is below 1", diff.ssim);
    TAP_OK(em_image_count_over(&diff, 0.1) == W * H, "offset: every pixel is over 0.1");
    TAP_OK(em_image_count_over(&diff, 0.125) == 0, "offset: no pixel is over 0.125 itself");
    em_image_diff_free(&diff);
    em_image_free(&b);
    make_rgb(&b, -(float)d);
    compare(&a, &b, NULL, &diff);
    TAP_NEAR(diff.mean_abs, d, 1e-7, "offset -0.125: mean abs error 0.125 (absolute)");
    em_image_diff_free(&diff);
    em_image_free(&a);
    em_image_free(&b);
}

static void test_one_pixel(void)
{
    em_image a, b;
    make_rgb(&a, 0);
    make_rgb(&b, 0);
    b.channels[1].values[7 * W + 5] += 0.5f;
    b.channels[2].values[2 * W + 9] += 0.25f;
    em_image_diff diff;
    compare(&a, &b, NULL, &diff);
    TAP_NEAR(diff.max_abs, 0.5, 1e-6, "one pixel: max abs error 0.5");
    TAP_OK(diff.max_x == 5 && diff.max_y == 7 && diff.max_channel == 1,
           "one pixel: the max is at x 5, y 7, channel G (got %d, %d, %d)", diff.max_x,
           diff.max_y, diff.max_channel);
    TAP_NEAR(diff.mean_abs, 0.75 / (W * H * 3), 1e-8, "one pixel: mean = 0.75 / samples");
    TAP_NEAR(diff.rmse, sqrt((0.25 + 0.0625) / (W * H * 3)), 1e-7, "one pixel: RMSE");
    TAP_OK(em_image_count_over(&diff, 0.1) == 2, "two pixels are over 0.1");
    TAP_OK(em_image_count_over(&diff, 0.3) == 1, "one pixel is over 0.3 (share 1/192)");
    TAP_NEAR(diff.pixel_max[7 * W + 5], 0.5, 1e-6, "pixel_max holds the largest channel difference");
    TAP_OK(diff.pixel_max[0] == 0, "pixel_max is 0 where nothing changed");
    TAP_OK(diff.ssim < 1, "one pixel: SSIM %.6f is below 1", diff.ssim);
    em_image_diff_free(&diff);
    em_image_free(&a);
    em_image_free(&b);
}

/* Constant planes have no variance: SSIM is the luminance term alone,
 * (2 x y + C1) / (x^2 + y^2 + C1). */
static void test_ssim_known(void)
{
    float x[W * H], y[W * H], noisy[W * H];
    for (int i = 0; i < W * H; i++) {
        x[i] = 0.5f;
        y[i] = 0.25f;
        noisy[i] = pattern(i % W, i / W, 0);
    }
    double c1 = 0.01 * 0.01;
    TAP_NEAR(em_image_ssim(x, y, W, H), (2 * 0.5 * 0.25 + c1) / (0.25 + 0.0625 + c1), 1e-9,
             "SSIM of constant planes 0.5 and 0.25 is the luminance term");
    TAP_NEAR(em_image_ssim(noisy, noisy, W, H), 1.0, 1e-12, "SSIM of a pattern with itself is 1");
    TAP_NEAR(em_image_ssim(noisy, noisy, 4, 3), 1.0, 1e-12,
             "SSIM on a 4x3 image (smaller than the window) is 1 for identical planes");
    TAP_OK(em_image_ssim(noisy, x, W, H) < 0.5, "SSIM of a pattern against a flat plane is low");
}

static void test_nan(void)
{
    em_image a, b;
    make_rgb(&a, 0);
    make_rgb(&b, 0);
    a.channels[0].values[3] = b.channels[0].values[3] = NAN;
    em_image_diff diff;
    compare(&a, &b, NULL, &diff);
    TAP_OK(diff.max_abs == 0, "a NaN against a NaN counts as equal");
    em_image_diff_free(&diff);
    b.channels[0].values[3] = 0.5f;
    compare(&a, &b, NULL, &diff);
    TAP_OK(isinf(diff.max_abs) && em_image_count_over(&diff, 1e30) == 1,
           "a NaN against a number is infinitely far off, over any threshold");
    em_image_diff_free(&diff);
    em_image_free(&a);
    em_image_free(&b);
}

static void test_channel_pairs(void)
{
    static const char *const LAYERS_A[] = {"A", "B", "G", "N.X", "N.Y", "N.Z", "R", "Z"};
    static const char *const LAYERS_B[] = {"B", "G", "N.X", "N.Y", "R", "Z"};
    em_error err = {0};
    em_image a, b, rgb, small;
    em_image_init(&a, 4, 4, LAYERS_A, 8, &err);
    em_image_init(&b, 4, 4, LAYERS_B, 6, &err);
    em_image_init(&rgb, 4, 4, RGB, 3, &err);
    em_image_init(&small, 4, 3, RGB, 3, &err);
    em_channel_pairs pairs;
    TAP_OK(em_image_pair_channels(&a, &b, NULL, &pairs, &err) == 0 && pairs.count == 3 &&
               strcmp(a.channels[pairs.a[0]].name, "R") == 0 && pairs.b[2] == 0,
           "default: R,G,B in that order when both have them, A only when both do");
    TAP_OK(em_image_pair_channels(&a, &a, NULL, &pairs, &err) == 0 && pairs.count == 4,
           "default: R,G,B,A when both have A");
    TAP_OK(em_image_pair_channels(&a, &b, "Z", &pairs, &err) == 0 && pairs.count == 1 &&
               pairs.a[0] == 7 && pairs.b[0] == 5,
           "--channels Z: the channel by name");
    TAP_OK(em_image_pair_channels(&a, &a, "N", &pairs, &err) == 0 && pairs.count == 3,
           "--channels N: the group N.X, N.Y, N.Z");
    TAP_OK(em_image_pair_channels(&a, &a, "N,N.X,Z", &pairs, &err) == 0 && pairs.count == 4,
           "a channel named twice is compared once");
    TAP_OK(em_image_pair_channels(&a, &b, "N", &pairs, &err) == -1 &&
               err.exit_code == EM_EXIT_INPUT && strstr(err.message, "N.Z"),
           "--channels N: N.Z only in one image is a mismatch (%s)", err.message);
    TAP_OK(em_image_pair_channels(&a, &b, "albedo", &pairs, &err) == -1 &&
               err.exit_code == EM_EXIT_INPUT && strstr(err.message, "albedo"),
           "--channels albedo: in neither image (%s)", err.message);
    TAP_OK(em_image_pair_channels(&rgb, &small, NULL, &pairs, &err) == -1 &&
               err.exit_code == EM_EXIT_INPUT && strstr(err.message, "4x4 against 4x3"),
           "a size mismatch is an input error (%s)", err.message);
    static const char *const GREY[] = {"Y"};
    em_image grey;
    em_image_init(&grey, 4, 4, GREY, 1, &err);
    TAP_OK(em_image_pair_channels(&rgb, &grey, NULL, &pairs, &err) == -1 &&
               err.exit_code == EM_EXIT_INPUT,
           "RGB against grey: no channel in common (%s)", err.message);
    em_image_free(&grey);
    em_image_free(&a);
    em_image_free(&b);
    em_image_free(&rgb);
    em_image_free(&small);
}

static int write_png(const char *path, png_uint_32 format, const void *pixels, int w, int h)
{
    png_image png;
    memset(&png, 0, sizeof png);
    png.version = PNG_IMAGE_VERSION;
    png.width = (png_uint_32)w;
    png.height = (png_uint_32)h;
    png.format = format;
    return png_image_write_to_file(&png, path, 0, pixels, 0, NULL) ? 0 : -1;
}

static void test_png_loading(const char *folder)
{
    char path[512];
    em_error err = {0};
    em_image image;
    /* 16-bit linear RGB: the samples are stored as given, and read back as v / 65535. */
    const png_uint_16 deep[2 * 3 * 3] = {0, 32768, 65535, 1, 2, 3, 1000, 2000, 3000,
                                         65535, 65535, 65535, 0, 0, 0, 12345, 54321, 7};
    snprintf(path, sizeof path, "%s/deep.png", folder);
    TAP_OK(write_png(path, PNG_FORMAT_LINEAR_RGB, deep, 3, 2) == 0, "a 16-bit PNG is written");
    TAP_OK(em_image_load(path, &image, &err) == 0 && image.width == 3 && image.height == 2 &&
               image.channel_count == 3 && strcmp(image.channels[2].name, "B") == 0,
           "16-bit RGB PNG: 3x2, channels R G B (%s)", err.message);
    if (image.channel_count == 3) {
        TAP_NEAR(image.channels[1].values[0], 32768 / 65535.0, 1e-7, "16-bit: 32768 reads as 32768/65535");
        TAP_NEAR(image.channels[0].values[5], 12345 / 65535.0, 1e-7, "16-bit: 12345 at (2, 1) in R");
        TAP_NEAR(image.channels[2].values[0], 1.0, 1e-7, "16-bit: 65535 reads as 1");
    }
    em_image_free(&image);
    /* 8-bit grey: one channel Y, v / 255 (no sRGB decoding). */
    const unsigned char grey[4] = {0, 51, 204, 255};
    snprintf(path, sizeof path, "%s/grey.png", folder);
    write_png(path, PNG_FORMAT_GRAY, grey, 2, 2);
    TAP_OK(em_image_load(path, &image, &err) == 0 && image.channel_count == 1 &&
               strcmp(image.channels[0].name, "Y") == 0,
           "8-bit grey PNG: one channel Y");
    if (image.channel_count == 1)
        TAP_NEAR(image.channels[0].values[1], 0.2, 1e-7, "8-bit: 51 reads as 0.2 (no transfer curve)");
    em_image_free(&image);
    remove(path);
    snprintf(path, sizeof path, "%s/deep.png", folder);
    remove(path);
    TAP_OK(em_image_load("/nonexistent/x.png", &image, &err) == -1 &&
               err.exit_code == EM_EXIT_INPUT && strstr(err.message, "/nonexistent/x.png"),
           "a missing file: input error naming it (%s)", err.message);
    TAP_OK(em_image_load("Makefile", &image, &err) == -1 && err.exit_code == EM_EXIT_INPUT &&
               strstr(err.message, "not a PNG or OpenEXR"),
           "a text file: not a PNG or OpenEXR file");
}

static void test_exr_loading(const char *folder)
{
    float values[4 * 2 * 2];
    for (int i = 0; i < 16; i++)
        values[i] = 0.25f * (float)i - 1.0f; /* negative and above 1: EXR keeps them */
    const em_exr_plane planes[2] = {{"N.X", values, 2, EM_EXR_DATA}, {"N.Y", values + 1, 2, EM_EXR_DATA}};
    em_exr_format format = {4, 2, EM_EXR_ALL_FLOAT, EM_EXR_ZIP};
    em_exr_metadata metadata = {.software = "test", .scene = "none"};
    char path[512];
    snprintf(path, sizeof path, "%s/layers.exr", folder);
    em_error err = {0};
    em_image image;
    TAP_OK(em_exr_write(path, &format, planes, 2, &metadata, &err) == 0, "an EXR is written");
    TAP_OK(em_image_load(path, &image, &err) == 0 && image.width == 4 && image.height == 2 &&
               em_image_find_channel(&image, "N.Y") >= 0,
           "EXR: 4x2 with channels N.X, N.Y (%s)", err.message);
    int ny = em_image_find_channel(&image, "N.Y");
    if (ny >= 0)
        TAP_NEAR(image.channels[ny].values[7], values[15], 1e-6, "EXR: values kept as written");
    em_image_free(&image);
    remove(path);
}

static void test_heat_colors(void)
{
    unsigned char c[3];
    em_image_heat_color(0, 0.1, 0.5, c);
    TAP_OK(c[0] == 0 && c[1] == 0 && c[2] == 0, "heat map: 0 is black");
    em_image_heat_color(0.05, 0.1, 0.5, c);
    TAP_OK(c[0] == 0 && c[1] == 0 && c[2] > 100 && c[2] < 255, "heat map: under T is blue");
    em_image_heat_color(0.1, 0.1, 0.5, c);
    TAP_OK(c[0] == 0 && c[2] == 255, "heat map: T itself is full blue");
    em_image_heat_color(0.1001, 0.1, 0.5, c);
    TAP_OK(c[0] == 255 && c[1] < 5 && c[2] == 0, "heat map: just over T is red");
    em_image_heat_color(0.3, 0.1, 0.5, c);
    TAP_OK(c[0] == 255 && c[1] == 255 && c[2] < 5, "heat map: halfway to the max is yellow");
    em_image_heat_color(0.5, 0.1, 0.5, c);
    TAP_OK(c[0] == 255 && c[1] == 255 && c[2] == 255, "heat map: the max error is white");
    em_image_heat_color(INFINITY, 0.1, INFINITY, c);
    TAP_OK(c[0] == 255 && c[1] == 255 && c[2] == 255, "heat map: an infinite difference is white");
}

int main(void)
{
    char folder[] = "/tmp/emerald-image-XXXXXX";
    if (!mkdtemp(folder)) {
        printf("Bail out! mkdtemp failed\n");
        return 1;
    }
    test_identical();
    test_constant_offset();
    test_one_pixel();
    test_ssim_known();
    test_nan();
    test_channel_pairs();
    test_png_loading(folder);
    test_exr_loading(folder);
    test_heat_colors();
    rmdir(folder);
    return tap_done();
}
