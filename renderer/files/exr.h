/* exr: multi-channel OpenEXR files through the OpenEXRCore C API: writing a frame's
 * beauty and AOV channels with camera metadata, and reading any scanline file back as
 * float planes (for `emerald compare` and the tests). */
#ifndef EM_EXR_H
#define EM_EXR_H

#include <stdbool.h>

#include "emerald.h"
#include "error.h"

/* What a channel holds, which decides its pixel type in the file (em_exr_precision). */
typedef enum {
    EM_EXR_COLOUR,  /* colour and other pictures: half, unless all are float */
    EM_EXR_DATA,    /* measurements (P, Z, motion): float, unless all are half */
    EM_EXR_UINT,    /* integer ids: UINT always (the values are whole numbers below 2^24) */
    EM_EXR_FLOAT32, /* bit patterns that must survive (Cryptomatte hashes): float always */
} em_exr_sample;

/* One channel to write: values[(y * width + x) * stride], top row first. */
typedef struct {
    const char *name; /* "R", "P.X", "AO.Y", ... */
    const float *values;
    int stride; /* floats from one pixel to the next */
    em_exr_sample sample;
} em_exr_plane;

typedef enum {
    EM_EXR_MIXED,     /* data channels float, colour channels half (the default) */
    EM_EXR_ALL_FLOAT, /* --exr-float */
    EM_EXR_ALL_HALF,  /* --exr-half */
} em_exr_precision;

/* A string attribute of the header ("emerald:ids", "cryptomatte/0a1b2c3/manifest"). */
typedef struct {
    const char *name;
    const char *value;
} em_exr_attribute;

#define EM_EXR_MAX_ATTRIBUTES 16
#define EM_EXR_MAX_PLANES_WRITTEN 64

typedef struct {
    const char *software; /* "emerald 0.1.0" */
    const char *scene;
    long frame;
    double time;
    float world_to_camera[16]; /* column-major, as GL and cglm keep them */
    float world_to_ndc[16];
    em_exr_attribute attributes[EM_EXR_MAX_ATTRIBUTES]; /* more strings; the caller keeps them */
    int attribute_count;
} em_exr_metadata;

typedef struct {
    int width, height;
    em_exr_precision precision;
    em_exr_compression compression;
} em_exr_format;

/* The pixel type a plane of this kind gets under this precision. */
int em_exr_pixel_type(em_exr_sample sample, em_exr_precision precision); /* EXR_PIXEL_* */

/* Writes planes to path atomically (temporary name, then rename). Channels are stored in
 * the order EXR requires (sorted by name). Errors: EM_EXIT_OUTPUT. */
int em_exr_write(const char *path, const em_exr_format *format, const em_exr_plane *planes,
                 int plane_count, const em_exr_metadata *metadata, em_error *err);

/* Whether this OpenEXRCore can write files so compressed (3.1 cannot write DWAA/DWAB). */
bool em_exr_can_compress(em_exr_compression compression);

/* Reads every channel of the first part of a scanline file as floats into image (the
 * em_image of emerald.h). Errors: EM_EXIT_INPUT naming the file. */
int em_exr_read(const char *path, em_image *image, em_error *err);

#endif
