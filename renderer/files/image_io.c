/* image_io: the one float-image type (emerald.h em_image) and reading PNG and OpenEXR
 * files into it, for `emerald compare`, the golden suite and the tests. */
#include <errno.h>
#include <math.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "emerald.h"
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

float em_image_value(const em_image *image, const char *name, int x, int y)
{
    int c = em_image_find_channel(image, name);
    return c >= 0 ? image->channels[c].values[(size_t)y * image->width + x] : NAN;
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
        rc = em_exr_read(path, image, err);
    } else {
        rc = em_error_set(err, EM_EXIT_INPUT, path, 0, 0, "not a PNG or OpenEXR file");
    }
    fclose(file);
    return rc;
}
