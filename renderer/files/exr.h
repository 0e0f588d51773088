/* exr: multi-channel OpenEXR files through the OpenEXRCore C API: writing a frame's
 * beauty and AOV channels with camera metadata, and reading any scanline file back as
 * float planes (for `emerald compare` and the tests). */
#ifndef EM_EXR_H
#define EM_EXR_H

#include <stdbool.h>

#include "emerald.h"
#include "error.h"

/* One channel to write: values[(y * width + x) * stride], top row first. */
typedef struct {
    const char *name; /* "R", "P.X", "AO.Y", ... */
    const float *values;
    int stride; /* floats from one pixel to the next */
} em_exr_plane;

typedef struct {
    const char *software; /* "emerald 0.1.0" */
    const char *scene;
    long frame;
    double time;
    float world_to_camera[16]; /* column-major, as GL and cglm keep them */
    float world_to_ndc[16];
} em_exr_metadata;

typedef struct {
    int width, height;
    bool half;             /* 16-bit half floats (default) or 32-bit floats */
    em_exr_compression compression;
} em_exr_format;

/* Writes planes to path atomically (temporary name, then rename). Channels are stored in
 * the order EXR requires (sorted by name). Errors: EM_EXIT_OUTPUT. */
int em_exr_write(const char *path, const em_exr_format *format, const em_exr_plane *planes,
                 int plane_count, const em_exr_metadata *metadata, em_error *err);

/* Reads every channel of the first part of a scanline file as floats into image (the
 * em_image of emerald.h). Errors: EM_EXIT_INPUT naming the file. */
int em_exr_read(const char *path, em_image *image, em_error *err);

#endif
