/* output: frame file names and image files. Every file is written to a temporary name
 * in the same folder and renamed into place, so a frame appears complete or not at all. */
#ifndef EM_OUTPUT_H
#define EM_OUTPUT_H

#include <png.h>
#include <stddef.h>

#include "emerald.h"
#include "error.h"

/* libpng reports errors by longjmp: its handlers keep the message here (the error
 * pointer of png_create_*_struct). Shared by every module that reads or writes PNG. */
typedef struct {
    char message[256];
} em_png_failure;
void em_png_on_error(png_structp png, png_const_charp message);
void em_png_on_warning(png_structp png, png_const_charp message);

/* Text stored in each PNG's tEXt chunks. */
typedef struct {
    const char *software;
    const char *scene;
    long frame;
    double time;
} em_png_text;

/* Replaces each run of '#' in pattern with the frame number zero-padded to the run's
 * length (a longer number is written in full). Returns -1 when out is too small. (The
 * same as emerald.h's em_frame_path.) */
int em_output_path(const char *pattern, long frame, char *out, size_t size);

/* The name of an AOV's PNG beside a frame: "out/f_0007.png" + "normal" ->
 * "out/f_0007.normal.png". Returns -1 when out is too small. */
int em_output_aov_path(const char *frame_path, const char *aov_name, char *out, size_t size);

typedef struct {
    const void *pixels; /* RGBA samples of bit_depth bits (native byte order), top row first */
    int width, height;
    int bit_depth;      /* 8 or 16 */
    int srgb;           /* values are sRGB-encoded (sRGB chunk) or linear (gAMA 1.0) */
    int level;          /* zlib level 0-9 */
    em_png_filter filter;
    int alpha;          /* an RGBA file (--transparent), else RGB with alpha dropped */
} em_png_image;

/* A growing byte array, reused from frame to frame. */
typedef struct {
    unsigned char *data;
    size_t size, capacity;
} em_byte_buffer;

/* Encodes an RGB PNG (alpha dropped; RGBA with image->alpha) into buffer (replacing its
 * contents). */
int em_output_encode_png(const em_png_image *image, const em_png_text *text,
                         em_byte_buffer *buffer, em_error *err);

/* Writes an RGB PNG (alpha dropped), atomically. */
int em_output_write_png(const char *path, const em_png_image *image, const em_png_text *text,
                        em_error *err);


/* Writes RGBA8 sRGB pixels (top row first) as an 8-bit RGB PNG, atomically. */
int em_output_write_png_rgb8(const char *path, const unsigned char *rgba, int width, int height,
                             const em_png_text *text, em_error *err);

#endif
