/* image: float-plane images, PNG/EXR loading, channel pairing, the comparison metrics and
 * the heat map. */
#include "image.h"

#include <errno.h>
#include <math.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "exr.h"
#include "output.h"

/* ------------------------------------------------------------------ images */

int em_image_init(em_image *image, int width, int height, const char *const *names,
                  int channel_count, em_error *err)
{
    memset(image, 0, sizeof *image);
    if (width < 1 || height < 1 || channel_count < 1)
        return em_error_set(err, EM_EXIT_INPUT, NULL, 0, 0, "empty image (%dx%d, %d channels)",
                            width, height, channel_count);
    image->channels = calloc((size_t)channel_count, sizeof *image->channels);
    if (!image->channels)
        return em_error_set(err, EM_EXIT_INPUT, NULL, 0, 0, "out of memory");
    image->width = width;
    image->height = height;
    image->channel_count = channel_count;
    for (int c = 0; c < channel_count; c++) {
        snprintf(image->channels[c].name, sizeof image->channels[c].name, "%s", names[c]);
        image->channels[c].values = calloc((size_t)width * (size_t)height, sizeof(float));
        if (!image->channels[c].values) {
            em_image_free(image);
            return em_error_set(err, EM_EXIT_INPUT, NULL, 0, 0,
                                "out of memory for a %dx%d image", width, height);
        }
    }
    return 0;
}

void em_image_free(em_image *image)
{
    for (int c = 0; c < image->channel_count; c++)
        free(image->channels[c].values);
    free(image->channels);
    memset(image, 0, sizeof *image);
}

int em_image_find_channel(const em_image *image, const char *name)
{
    for (int c = 0; c < image->channel_count; c++)
        if (strcmp(image->channels[c].name, name) == 0)
            return c;
    return -1;
}

/* Puts "PATH: " before an error that em_image_init set without a file. */
static int prefix_path(em_error *err, const char *path)
{
    char message[sizeof err->message];
    snprintf(message, sizeof message, "%s", err->message);
    return em_error_set(err, EM_EXIT_INPUT, path, 0, 0, "%s", message);
}

/* ------------------------------------------------------------------ PNG */


/* What decode_png fills; the caller's object, so that nothing it needs after a longjmp
 * lives in the function that called setjmp. */
typedef struct {
    int width, height, channels, depth;
    unsigned char *pixels;
    png_bytep *rows;
} png_pixels;

/* Expands palettes, low-bit grey and tRNS so that every file reads as 8- or 16-bit
 * grey, grey+alpha, RGB or RGBA, and reads all rows (interlaced files too). */
static int decode_png(png_structp png, png_infop info, FILE *file, png_pixels *out)
{
    if (setjmp(png_jmpbuf(png)))
        return -1;
    png_init_io(png, file);
    png_read_info(png, info);
    int color = png_get_color_type(png, info);
    if (color == PNG_COLOR_TYPE_PALETTE)
        png_set_palette_to_rgb(png);
    if (color == PNG_COLOR_TYPE_GRAY && png_get_bit_depth(png, info) < 8)
        png_set_expand_gray_1_2_4_to_8(png);
    if (png_get_valid(png, info, PNG_INFO_tRNS))
        png_set_tRNS_to_alpha(png);
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    out->width = (int)png_get_image_width(png, info);
    out->height = (int)png_get_image_height(png, info);
    out->channels = png_get_channels(png, info);
    out->depth = png_get_bit_depth(png, info);
    size_t row_bytes = png_get_rowbytes(png, info);
    out->pixels = malloc(row_bytes * (size_t)out->height);
    out->rows = malloc(sizeof *out->rows * (size_t)out->height);
    if (!out->pixels || !out->rows)
        png_error(png, "out of memory");
    for (int y = 0; y < out->height; y++)
        out->rows[y] = out->pixels + row_bytes * (size_t)y;
    png_read_image(png, out->rows);
    png_read_end(png, NULL);
    return 0;
}

/* Samples scaled to 0..1; 16-bit samples are stored big-endian. */
static int png_to_image(const png_pixels *pixels, em_image *image, const char *path,
                        em_error *err)
{
    static const char *const NAMES[4][4] = {
        {"Y"}, {"Y", "A"}, {"R", "G", "B"}, {"R", "G", "B", "A"}};
    int channels = pixels->channels;
    if (channels < 1 || channels > 4 || (pixels->depth != 8 && pixels->depth != 16))
        return em_error_set(err, EM_EXIT_INPUT, path, 0, 0, "unsupported PNG layout");
    if (em_image_init(image, pixels->width, pixels->height, NAMES[channels - 1], channels,
                      err))
        return prefix_path(err, path);
    size_t samples = (size_t)pixels->width * (size_t)pixels->height * (size_t)channels;
    for (size_t s = 0; s < samples; s++) {
        const unsigned char *p = pixels->pixels + (pixels->depth == 16 ? 2 * s : s);
        float value = pixels->depth == 16 ? (float)((p[0] << 8) | p[1]) / 65535.0f
                                          : (float)p[0] / 255.0f;
        image->channels[s % (size_t)channels].values[s / (size_t)channels] = value;
    }
    return 0;
}

static int load_png(const char *path, FILE *file, em_image *image, em_error *err)
{
    em_png_failure failure = {{0}};
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &failure, em_png_on_error,
                                             em_png_on_warning);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    png_pixels pixels = {0};
    int rc;
    if (!png || !info)
        rc = em_error_set(err, EM_EXIT_INPUT, path, 0, 0, "cannot read PNG: out of memory");
    else if (decode_png(png, info, file, &pixels))
        rc = em_error_set(err, EM_EXIT_INPUT, path, 0, 0, "cannot read PNG: %s",
                          failure.message);
    else
        rc = png_to_image(&pixels, image, path, err);
    png_destroy_read_struct(&png, &info, NULL);
    free(pixels.pixels);
    free(pixels.rows);
    return rc;
}

/* ------------------------------------------------------------------ EXR */

/* Copies the planes, so that em_image_free owns every pointer it frees. */
static int load_exr(const char *path, em_image *image, em_error *err)
{
    em_exr_image exr = {0};
    if (em_exr_read(path, &exr, err))
        return -1;
    int count = exr.channel_count;
    const char **names = calloc((size_t)(count > 0 ? count : 1), sizeof *names);
    int rc = names ? 0 : em_error_set(err, EM_EXIT_INPUT, path, 0, 0, "out of memory");
    for (int c = 0; rc == 0 && c < count; c++)
        names[c] = exr.channels[c].name;
    if (rc == 0 && em_image_init(image, exr.width, exr.height, names, count, err))
        rc = prefix_path(err, path);
    size_t size = (size_t)exr.width * (size_t)exr.height * sizeof(float);
    for (int c = 0; rc == 0 && c < count; c++)
        memcpy(image->channels[c].values, exr.channels[c].values, size);
    free(names);
    em_exr_image_free(&exr);
    return rc;
}

int em_image_load(const char *path, em_image *image, em_error *err)
{
    static const unsigned char EXR_MAGIC[4] = {0x76, 0x2f, 0x31, 0x01};
    memset(image, 0, sizeof *image);
    FILE *file = fopen(path, "rb");
    if (!file)
        return em_error_set(err, EM_EXIT_INPUT, path, 0, 0, "cannot read: %s", strerror(errno));
    unsigned char head[8] = {0};
    size_t got = fread(head, 1, sizeof head, file);
    int rc;
    if (ferror(file)) { /* a folder, say */
        rc = em_error_set(err, EM_EXIT_INPUT, path, 0, 0, "cannot read: %s", strerror(errno));
    } else if (got == sizeof head && png_sig_cmp(head, 0, sizeof head) == 0) {
        rewind(file);
        rc = load_png(path, file, image, err);
    } else if (got >= 4 && memcmp(head, EXR_MAGIC, 4) == 0) {
        rc = load_exr(path, image, err);
    } else {
        rc = em_error_set(err, EM_EXIT_INPUT, path, 0, 0, "not a PNG or OpenEXR file");
    }
    fclose(file);
    return rc;
}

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
    int rc = em_output_make_parent_folders(path, err);
    if (rc == 0)
        rc = em_output_write_png_rgb8(path, rgba, width, height, NULL, err);
    free(rgba);
    return rc;
}
