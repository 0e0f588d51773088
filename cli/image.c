/* image: channel pairing, the comparison metrics and the heat map of `emerald compare`
 * (images themselves are emerald.h's em_image). */
#include "image.h"

#include <errno.h>
#include <math.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>



/* ------------------------------------------------------------------ channel pairs */

static int add_pair(em_channel_pairs *pairs, int a, int b, em_error *err)
{
    for (int i = 0; i < pairs->count; i++)
        if (pairs->a[i] == a)
            return 0; /* named twice, e.g. "N,N.X": compared once */
    if (pairs->count == EM_IMAGE_MAX_COMPARE)
        return em_error_set(err, EM_EXIT_INPUT, NULL, 0, 0, "more than %d channels to compare",
                            EM_IMAGE_MAX_COMPARE);
    pairs->a[pairs->count] = a;
    pairs->b[pairs->count] = b;
    pairs->count++;
    return 0;
}

/* Pairs the channel called name; it must be in both images. */
static int pair_named(const em_image *a, const em_image *b, const char *name,
                      em_channel_pairs *pairs, em_error *err)
{
    int ia = em_image_find_channel(a, name), ib = em_image_find_channel(b, name);
    if (ia < 0 || ib < 0)
        return em_error_set(err, EM_EXIT_INPUT, NULL, 0, 0,
                            "channel mismatch: %s is only in the %s image", name,
                            ia < 0 ? "second" : "first");
    return add_pair(pairs, ia, ib, err);
}

static bool in_group(const char *name, const char *group, size_t length)
{
    return strncmp(name, group, length) == 0 && name[length] == '.' && name[length + 1];
}

/* Pairs every channel named GROUP.* of either image; each must be in both. The usual
 * suffixes come first in their usual order (EXR files sort channels by name, which would
 * put albedo.B before albedo.R), then the others in a's order. */
static int pair_group(const em_image *a, const em_image *b, const char *group,
                      em_channel_pairs *pairs, em_error *err)
{
    static const char *const USUAL[] = {"R", "G", "B", "A", "X", "Y", "Z"};
    size_t length = strlen(group);
    int found = 0;
    for (size_t u = 0; u < sizeof USUAL / sizeof USUAL[0]; u++)
        for (int c = 0; c < a->channel_count; c++)
            if (in_group(a->channels[c].name, group, length) &&
                strcmp(a->channels[c].name + length + 1, USUAL[u]) == 0 &&
                pair_named(a, b, a->channels[c].name, pairs, err))
                return -1;
    const em_image *images[2] = {a, b};
    for (int i = 0; i < 2; i++)
        for (int c = 0; c < images[i]->channel_count; c++)
            if (in_group(images[i]->channels[c].name, group, length)) {
                found++;
                if (pair_named(a, b, images[i]->channels[c].name, pairs, err))
                    return -1;
            }
    if (!found)
        return em_error_set(err, EM_EXIT_INPUT, NULL, 0, 0,
                            "no channel or channel group \"%s\" in either image", group);
    return 0;
}

static int pair_list(const em_image *a, const em_image *b, const char *list,
                     em_channel_pairs *pairs, em_error *err)
{
    for (const char *item = list;;) {
        const char *comma = strchr(item, ',');
        size_t length = comma ? (size_t)(comma - item) : strlen(item);
        char name[64];
        if (length == 0 || length >= sizeof name)
            return em_error_set(err, length ? EM_EXIT_INPUT : EM_EXIT_USAGE, NULL, 0, 0,
                                "--channels: %s item in \"%s\"",
                                length ? "too long an" : "an empty", list);
        memcpy(name, item, length);
        name[length] = '\0';
        int rc = em_image_find_channel(a, name) >= 0 || em_image_find_channel(b, name) >= 0
                     ? pair_named(a, b, name, pairs, err)
                     : pair_group(a, b, name, pairs, err);
        if (rc)
            return rc;
        if (!comma)
            return 0;
        item = comma + 1;
    }
}

/* R,G,B (and A) when both have them, else every channel of a that b has. */
static int pair_default(const em_image *a, const em_image *b, em_channel_pairs *pairs,
                        em_error *err)
{
    static const char *const RGBA[4] = {"R", "G", "B", "A"};
    bool rgb = true;
    for (int i = 0; i < 3; i++)
        rgb = rgb && em_image_find_channel(a, RGBA[i]) >= 0 &&
              em_image_find_channel(b, RGBA[i]) >= 0;
    for (int c = 0; !rgb && c < a->channel_count; c++) {
        int ib = em_image_find_channel(b, a->channels[c].name);
        if (ib >= 0 && add_pair(pairs, c, ib, err))
            return -1;
    }
    for (int i = 0; rgb && i < 4; i++) {
        int ia = em_image_find_channel(a, RGBA[i]), ib = em_image_find_channel(b, RGBA[i]);
        if (ia >= 0 && ib >= 0 && add_pair(pairs, ia, ib, err))
            return -1;
    }
    if (pairs->count == 0)
        return em_error_set(err, EM_EXIT_INPUT, NULL, 0, 0,
                            "channel mismatch: the images have no channel in common");
    return 0;
}

int em_image_pair_channels(const em_image *a, const em_image *b, const char *list,
                           em_channel_pairs *pairs, em_error *err)
{
    pairs->count = 0;
    if (a->width != b->width || a->height != b->height)
        return em_error_set(err, EM_EXIT_INPUT, NULL, 0, 0,
                            "size mismatch: %dx%d against %dx%d", a->width, a->height,
                            b->width, b->height);
    return list ? pair_list(a, b, list, pairs, err) : pair_default(a, b, pairs, err);
}

/* ------------------------------------------------------------------ metrics */

/* |x - y|, where two NaNs (or equal infinities) are equal and a NaN against anything
 * else is infinitely far off, so that a NaN can never pass a threshold. */
static double sample_difference(float x, float y)
{
    if (isnan(x) || isnan(y))
        return isnan(x) && isnan(y) ? 0.0 : INFINITY;
    if (x == y)
        return 0.0;
    return fabs((double)x - (double)y);
}

/* Sums over every pixel and channel; fills max, its place and pixel_max. */
static void accumulate(const em_image *a, const em_image *b, const em_channel_pairs *pairs,
                       em_image_diff *diff, double *sum, double *sum_squares)
{
    long pixels = (long)a->width * a->height;
    *sum = *sum_squares = 0;
    diff->max_abs = 0;
    diff->max_x = diff->max_y = 0;
    diff->max_channel = pairs->a[0];
    for (long i = 0; i < pixels; i++) {
        double worst = 0;
        for (int p = 0; p < pairs->count; p++) {
            double d = sample_difference(a->channels[pairs->a[p]].values[i],
                                         b->channels[pairs->b[p]].values[i]);
            *sum += d;
            *sum_squares += d * d;
            worst = d > worst ? d : worst;
            if (d > diff->max_abs) {
                diff->max_abs = d;
                diff->max_x = (int)(i % a->width);
                diff->max_y = (int)(i / a->width);
                diff->max_channel = pairs->a[p];
            }
        }
        diff->pixel_max[i] = (float)worst;
    }
}

int em_image_compare(const em_image *a, const em_image *b, const em_channel_pairs *pairs,
                     em_image_diff *diff, em_error *err)
{
    memset(diff, 0, sizeof *diff);
    diff->pixels = (long)a->width * a->height;
    diff->pixel_max = malloc(sizeof *diff->pixel_max * (size_t)diff->pixels);
    if (!diff->pixel_max)
        return em_error_set(err, EM_EXIT_INPUT, NULL, 0, 0, "out of memory");
    double sum, sum_squares;
    accumulate(a, b, pairs, diff, &sum, &sum_squares);
    double samples = (double)diff->pixels * pairs->count;
    double mse = sum_squares / samples;
    diff->mean_abs = sum / samples;
    diff->rmse = sqrt(mse);
    diff->psnr = mse > 0 ? 10.0 * log10(1.0 / mse) : INFINITY;
    double ssim = 0;
    for (int p = 0; p < pairs->count; p++)
        ssim += em_image_ssim(a->channels[pairs->a[p]].values, b->channels[pairs->b[p]].values,
                              a->width, a->height);
    diff->ssim = ssim / pairs->count;
    return 0;
}

long em_image_count_over(const em_image_diff *diff, double threshold)
{
    long over = 0;
    for (long i = 0; i < diff->pixels; i++)
        over += diff->pixel_max[i] > threshold;
    return over;
}

void em_image_diff_free(em_image_diff *diff)
{
    free(diff->pixel_max);
    diff->pixel_max = NULL;
}

/* ------------------------------------------------------------------ SSIM */

#define SSIM_TAPS 11
#define SSIM_SIGMA 1.5
#define SSIM_C1 (0.01 * 0.01) /* (K1 L)^2 with L = 1 */
#define SSIM_C2 (0.03 * 0.03) /* (K2 L)^2 */

/* The taps of the Gaussian used along a side of n pixels: all 11, or the middle n, so
 * that tiny images still get one window; normalised to sum 1. Returns the tap count. */
static int window_taps(int n, double taps[SSIM_TAPS])
{
    int count = n < SSIM_TAPS ? n : SSIM_TAPS;
    int first = (SSIM_TAPS - count) / 2;
    double total = 0;
    for (int k = 0; k < count; k++) {
        double offset = first + k - (SSIM_TAPS - 1) / 2.0;
        taps[k] = exp(-offset * offset / (2 * SSIM_SIGMA * SSIM_SIGMA));
        total += taps[k];
    }
    for (int k = 0; k < count; k++)
        taps[k] /= total;
    return count;
}

/* Horizontal pass: five planes (x, y, x^2, y^2, xy) of out_width x height weighted
 * sums, plane s at rows + s * out_width * height. */
static void filter_rows(const float *x, const float *y, int width, int height,
                        const double *taps, int count, double *rows)
{
    int out_width = width - count + 1;
    size_t plane = (size_t)out_width * (size_t)height;
    for (int r = 0; r < height; r++)
        for (int i = 0; i < out_width; i++) {
            double m[5] = {0};
            for (int k = 0; k < count; k++) {
                size_t at = (size_t)r * (size_t)width + (size_t)(i + k);
                double xv = x[at], yv = y[at];
                m[0] += taps[k] * xv;
                m[1] += taps[k] * yv;
                m[2] += taps[k] * xv * xv;
                m[3] += taps[k] * yv * yv;
                m[4] += taps[k] * xv * yv;
            }
            for (int s = 0; s < 5; s++)
                rows[s * plane + (size_t)r * (size_t)out_width + (size_t)i] = m[s];
        }
}

/* Vertical pass at one window position and the SSIM formula there. */
static double ssim_at(const double *rows, int out_width, int height, int i, int j,
                      const double *taps, int count)
{
    size_t plane = (size_t)out_width * (size_t)height;
    double m[5] = {0};
    for (int k = 0; k < count; k++)
        for (int s = 0; s < 5; s++)
            m[s] += taps[k] * rows[s * plane + (size_t)(j + k) * (size_t)out_width + (size_t)i];
    double mx = m[0], my = m[1];
    double vx = m[2] - mx * mx, vy = m[3] - my * my, cov = m[4] - mx * my;
    return ((2 * mx * my + SSIM_C1) * (2 * cov + SSIM_C2)) /
           ((mx * mx + my * my + SSIM_C1) * (vx + vy + SSIM_C2));
}

double em_image_ssim(const float *x, const float *y, int width, int height)
{
    double kx[SSIM_TAPS], ky[SSIM_TAPS];
    int tx = window_taps(width, kx), ty = window_taps(height, ky);
    int out_width = width - tx + 1, out_height = height - ty + 1;
    double *rows = malloc(sizeof *rows * 5 * (size_t)out_width * (size_t)height);
    if (!rows)
        return NAN;
    filter_rows(x, y, width, height, kx, tx, rows);
    double total = 0;
    for (int j = 0; j < out_height; j++)
        for (int i = 0; i < out_width; i++)
            total += ssim_at(rows, out_width, height, i, j, ky, ty);
    free(rows);
    return total / ((double)out_width * out_height);
}

/* ------------------------------------------------------------------ heat map */

static unsigned char to_byte(double v)
{
    return (unsigned char)lround((v < 0 ? 0 : v > 1 ? 1 : v) * 255.0);
}

void em_image_heat_color(double d, double threshold, double top, unsigned char rgb[3])
{
    double r = 0, g = 0, b = 0;
    if (d > 0 && d <= threshold) {
        b = 0.25 + 0.75 * d / threshold; /* even a tiny difference shows as dark blue */
    } else if (d > threshold) {
        double u = top > threshold ? (d - threshold) / (top - threshold) : 1.0;
        u = u >= 0 && u <= 1 ? u : 1.0; /* NaN (infinite top) counts as the top */
        r = 1;
        g = u < 0.5 ? 2 * u : 1;
        b = u < 0.5 ? 0 : 2 * u - 1;
    }
    rgb[0] = to_byte(r);
    rgb[1] = to_byte(g);
    rgb[2] = to_byte(b);
}

int em_image_write_heat_map(const char *path, const em_image_diff *diff, int width,
                            int height, double threshold, em_error *err)
{
    size_t pixels = (size_t)width * (size_t)height;
    unsigned char *rgba = malloc(pixels * 4);
    if (!rgba)
        return em_error_set(err, EM_EXIT_OUTPUT, path, 0, 0, "out of memory");
    for (size_t i = 0; i < pixels; i++) {
        em_image_heat_color(diff->pixel_max[i], threshold, diff->max_abs, rgba + 4 * i);
        rgba[4 * i + 3] = 255;
    }
    int rc = em_png_write_rgb8(path, rgba, width, height, err);
    free(rgba);
    return rc;
}
