/* output: file naming, folder creation and atomic PNG writing through libpng. */
#include "output.h"

#include "util.h"

#include <errno.h>
#include <png.h>
#include <zlib.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

bool em_pattern_has_number(const char *pattern)
{
    return strchr(pattern, '#') != NULL;
}

int em_frame_path(const char *pattern, long frame, char *out, size_t size)
{
    return em_output_path(pattern, frame, out, size);
}

int em_output_path(const char *pattern, long frame, char *out, size_t size)
{
    size_t used = 0;
    for (const char *c = pattern; *c;) {
        int written;
        if (*c == '#') {
            int width = 0;
            while (c[width] == '#')
                width++;
            written = snprintf(out + used, size - used, "%0*ld", width, frame);
            c += width;
        } else {
            written = snprintf(out + used, size - used, "%c", *c);
            c++;
        }
        if (written < 0 || (size_t)written >= size - used)
            return -1;
        used += (size_t)written;
    }
    if (used == 0 && size > 0)
        out[0] = '\0';
    return 0;
}

int em_output_aov_path(const char *frame_path, const char *aov_name, char *out, size_t size)
{
    const char *dot = strrchr(frame_path, '.');
    const char *slash = strrchr(frame_path, '/');
    if (!dot || (slash && dot < slash))
        dot = frame_path + strlen(frame_path);
    int n = snprintf(out, size, "%.*s.%s%s", (int)(dot - frame_path), frame_path, aov_name, dot);
    return n < 0 || (size_t)n >= size ? -1 : 0;
}


void em_png_on_error(png_structp png, png_const_charp message)
{
    em_png_failure *failure = png_get_error_ptr(png);
    snprintf(failure->message, sizeof failure->message, "%s", message);
    png_longjmp(png, 1);
}

void em_png_on_warning(png_structp png, png_const_charp message)
{
    (void)png;
    (void)message;
}

static int is_little_endian(void)
{
    const unsigned short probe = 1;
    return *(const unsigned char *)&probe == 1;
}

static void set_text(png_structp png, png_infop info, const em_png_text *text)
{
    char frame[32], time[32];
    snprintf(frame, sizeof frame, "%ld", text->frame);
    snprintf(time, sizeof time, "%.6g", text->time);
    png_text entries[4] = {
        {.compression = PNG_TEXT_COMPRESSION_NONE, .key = "Software", .text = (char *)text->software},
        {.compression = PNG_TEXT_COMPRESSION_NONE, .key = "Source", .text = (char *)text->scene},
        {.compression = PNG_TEXT_COMPRESSION_NONE, .key = "Frame", .text = frame},
        {.compression = PNG_TEXT_COMPRESSION_NONE, .key = "Time", .text = time},
    };
    png_set_text(png, info, entries, 4);
}

/* Encodes into an open file; returns 0 or -1 with failure->message set. */
static void append_bytes(png_structp png, png_bytep data, png_size_t length)
{
    em_byte_buffer *buffer = png_get_io_ptr(png);
    if (buffer->size + length > buffer->capacity) {
        size_t capacity = buffer->capacity ? buffer->capacity : 1 << 16;
        while (capacity < buffer->size + length)
            capacity *= 2;
        unsigned char *grown = realloc(buffer->data, capacity);
        if (!grown)
            png_error(png, "out of memory for the encoded image");
        buffer->data = grown;
        buffer->capacity = capacity;
    }
    memcpy(buffer->data + buffer->size, data, length);
    buffer->size += length;
}

/* With the defaults (level 1, the sub filter) zlib's run-length strategy: after the sub
 * filter, flat and smooth areas are runs of one byte. Against libpng's choice
 * (Z_FILTERED) on frames at 1280x720, deflate took 0.85-0.96 of the time for 0.80-0.99
 * of the size (spider, demo, Lantern, Sponza). Other filters and levels keep libpng's:
 * unfiltered rows have few runs (the demo's 1.32 times larger), and higher levels are
 * asked for their longer matches. */
static bool run_length_strategy(const em_png_image *image)
{
    return image->level == 1 && image->filter == EM_PNG_FILTER_SUB;
}

static int filter_flags(em_png_filter filter)
{
    switch (filter) {
    case EM_PNG_FILTER_NONE: return PNG_FILTER_NONE;
    case EM_PNG_FILTER_UP: return PNG_FILTER_UP;
    case EM_PNG_FILTER_AVERAGE: return PNG_FILTER_AVG;
    case EM_PNG_FILTER_PAETH: return PNG_FILTER_PAETH;
    case EM_PNG_FILTER_ADAPTIVE: return PNG_ALL_FILTERS;
    default: return PNG_FILTER_SUB;
    }
}

static void flush_nothing(png_structp png)
{
    (void)png;
}

static int encode_png(em_byte_buffer *buffer, const em_png_image *image, const em_png_text *text,
                      em_png_failure *failure)
{
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, failure, em_png_on_error,
                                              em_png_on_warning);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!png || !info) {
        png_destroy_write_struct(&png, &info);
        snprintf(failure->message, sizeof failure->message, "out of memory");
        return -1;
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return -1;
    }
    png_set_write_fn(png, buffer, append_bytes, flush_nothing);
    png_set_compression_level(png, image->level);
    if (run_length_strategy(image))
        png_set_compression_strategy(png, Z_RLE);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, filter_flags(image->filter));
    png_set_IHDR(png, info, (png_uint_32)image->width, (png_uint_32)image->height,
                 image->bit_depth, image->alpha ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_RGB,
                 PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    if (image->srgb)
        png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
    else
        png_set_gAMA(png, info, 1.0); /* linear values: a viewer must not decode them */
    if (text)
        set_text(png, info, text);
    png_write_info(png, info);
    if (!image->alpha)
        png_set_filler(png, 0, PNG_FILLER_AFTER); /* rows are RGBA; the file is RGB */
    size_t sample_bytes = image->bit_depth == 16 ? 2 : 1;
    if (sample_bytes == 2 && is_little_endian())
        png_set_swap(png); /* PNG stores 16-bit samples big-endian */
    const unsigned char *rows = image->pixels;
    for (int y = 0; y < image->height; y++)
        png_write_row(png, rows + (size_t)y * (size_t)image->width * 4 * sample_bytes);
    png_write_end(png, info);
    png_destroy_write_struct(&png, &info);
    return 0;
}

int em_output_encode_png(const em_png_image *image, const em_png_text *text,
                         em_byte_buffer *buffer, em_error *err)
{
    buffer->size = 0;
    em_png_failure failure = {{0}};
    if (encode_png(buffer, image, text, &failure))
        return em_error_set(err, EM_EXIT_OUTPUT, NULL, 0, 0, "cannot encode a PNG: %s",
                            failure.message);
    return 0;
}


int em_output_write_png(const char *path, const em_png_image *image, const em_png_text *text,
                        em_error *err)
{
    em_byte_buffer buffer = {0};
    int status = em_output_encode_png(image, text, &buffer, err);
    if (status == 0)
        status = em_write_file_atomically(path, buffer.data, buffer.size, err);
    free(buffer.data);
    return status;
}

int em_output_write_png_rgb8(const char *path, const unsigned char *rgba, int width, int height,
                             const em_png_text *text, em_error *err)
{
    em_png_image image = {rgba, width, height, 8, 1, EM_PNG_DEFAULT_LEVEL, EM_PNG_FILTER_SUB, 0};
    return em_output_write_png(path, &image, text, err);
}

int em_png_write_rgb8(const char *path, const unsigned char *rgba, int width, int height,
                      em_error *err)
{
    if (em_make_parent_folders(path, err))
        return -1;
    return em_output_write_png_rgb8(path, rgba, width, height, NULL, err);
}
