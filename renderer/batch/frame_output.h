/* frame_output: every file one rendered frame produces: the beauty image (PNG or EXR),
 * PNG AOV files beside it or AOV channels inside the EXR, and the contact sheet. All
 * buffers are allocated once, before the first frame. */
#ifndef EM_FRAME_OUTPUT_H
#define EM_FRAME_OUTPUT_H

#include <stdbool.h>

#include "aov.h"
#include "contact_sheet.h"
#include "cryptomatte.h"
#include "error.h"
#include "exr.h"
#include "frame.h"
#include "output.h"
#include "timer.h"
#include "writer.h"
#include "pipeline.h"
#include "scene.h"

typedef struct {
    const char *pattern;       /* -o */
    bool exr;                  /* the pattern ends in .exr */
    unsigned aovs;             /* bits by em_aov */
    em_exr_precision exr_precision;
    em_exr_compression exr_compression;
    const char *contact_sheet; /* pattern or file; NULL for none */
    int png_level;             /* zlib level of PNG files */
    em_png_filter png_filter;
    bool no_write;             /* render and read back, write nothing (benchmarks) */
} em_output_request;

typedef struct {
    em_output_request request;
    int width, height, bit_depth;
    void *pixels;              /* output target read-back */
    float *beauty;             /* HDR RGBA, for EXR */
    float *aov_values[EM_AOV_COUNT];
    em_contact_sheet sheet;
    bool sheet_written;
    struct em_file_id *inputs; /* files the output must never replace */
    int input_count;
    em_writer writer;          /* encodes and writes on its own thread */
    em_write_batch *batch;           /* the batch of the frame being written */
    /* a plain frame (no AOV, no sheet) read back asynchronously, committed to the writer
     * once the next frame is submitted */
    struct {
        bool active;
        int set;
        long row;
        char path[4096];
        em_png_text text;
        em_exr_metadata metadata;
        bool srgb;
        bool alpha;
    } pending;
    int next_set;
    em_timer *timer;           /* read-back, encode and write times go here; may be NULL */
    const char *id_manifest;   /* JSON (the caller's): the EXR's emerald:ids, PNG's .ids.json */
    const em_cryptomatte *crypto; /* the caller's, with --aov cryptomatte */
    float *crypto_values;         /* its layers: 4 floats a pixel each, layer after layer */
} em_frame_output;

int em_frame_output_init(em_frame_output *output, const em_output_request *request,
                         const em_render_options *options, em_error *err);

/* Records the input files (scene, models, textures) so that no output file ever
 * replaces one of them: such a write is an output error naming the file. */
int em_frame_output_protect(em_frame_output *output, const char *const *paths, int count,
                            em_error *err);

/* Whether the frame needs the G-buffer for what it writes (AOVs or a contact sheet). */
bool em_frame_output_needs_gbuffer(const em_frame_output *output);
/* Whether it writes an id, motion or Cryptomatte AOV (the geometry pass fills those
 * targets only then). */
bool em_frame_output_needs_ids(const em_frame_output *output);
/* Whether it writes id AOVs (which carry a manifest). */
bool em_frame_output_writes_ids(const em_frame_output *output);

/* Reads back the frame the pipeline just rendered and hands its files to the writer
 * thread; an error of an earlier frame's writing may come back here. */
int em_frame_output_write(em_frame_output *output, em_pipeline *pipeline,
                          const em_frame_state *state, const em_scene *scene,
                          const em_render_options *options, long frame, em_error *err);

/* Waits until every frame handed over is written; returns the first write error. */
int em_frame_output_finish(em_frame_output *output, em_pipeline *pipeline, em_error *err);

void em_frame_output_free(em_frame_output *output);

#endif
