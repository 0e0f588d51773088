/* writer: encoding and writing a frame's files on a worker thread while the next frame
 * renders. A frame's files (beauty, AOVs) are copied into a batch, which the worker
 * encodes (PNG) and writes (temporary name, then rename); two batches alternate, so at
 * most one frame is written while the next renders. Batch buffers grow to the largest
 * frame once and are reused: no allocation per frame after the first. */
#ifndef EM_WRITER_H
#define EM_WRITER_H

#include <pthread.h>
#include <stdbool.h>

#include "error.h"
#include "exr.h"
#include "output.h"

#define EM_BATCH_FILES 16
#define EM_EXR_MAX_PLANES 32

typedef struct {
    char path[4200];
    bool exr;
    em_png_image png;                 /* pixels point into buffer */
    em_png_text text;
    em_exr_format exr_format;
    em_exr_plane planes[EM_EXR_MAX_PLANES]; /* values point into buffer */
    int plane_count;
    em_exr_metadata metadata;
    void *buffer;
    size_t buffer_capacity;
} em_write_file;

typedef struct {
    em_write_file files[EM_BATCH_FILES];
    int file_count;
    long row;               /* the timing row of the frame, or -1 */
    double encode_seconds, write_seconds;
    int status;             /* 0, or -1 with err */
    em_error err;
    em_byte_buffer encoded; /* the worker's PNG bytes */
    enum { BATCH_FREE, BATCH_QUEUED, BATCH_DONE } state;
} em_write_batch;

/* What a finished batch reports back: its timing row and the worker's times. */
typedef struct {
    long row;
    double encode_seconds, write_seconds;
} em_write_report;

typedef struct {
    pthread_t thread;
    pthread_mutex_t lock;
    pthread_cond_t changed;
    em_write_batch batches[2];
    int next;      /* the batch the main thread fills next */
    bool stopping;
    bool started;
    /* the first batch with files: when the worker began it and how long it took (the
     * start-up stage first_write), under lock */
    bool first_written;
    double first_start, first_seconds;
} em_writer;

int em_writer_start(em_writer *writer, em_error *err);

/* A batch to fill, waiting for the worker if both are busy. If the batch had been
 * written before, *report says so (report->row >= 0); its error, if any, is returned. */
em_write_batch *em_writer_acquire(em_writer *writer, em_write_report *report, em_error *err);

/* Adds a PNG or EXR file to the batch, copying the pixels (turned upright when the
 * rows come bottom first, as from a GL read-back). */
int em_write_batch_add_png(em_write_batch *batch, const char *path, const em_png_image *image,
                     bool bottom_up, const em_png_text *text, em_error *err);
int em_write_batch_add_exr(em_write_batch *batch, const char *path, const em_exr_format *format,
                     const em_exr_plane *planes, int plane_count, bool bottom_up,
                     const em_exr_metadata *metadata, em_error *err);

void em_writer_submit(em_writer *writer, em_write_batch *batch);

/* Waits for every batch; reports[0..*count) say what finished. Returns the first
 * error. */
int em_writer_finish(em_writer *writer, em_write_report reports[2], int *count, em_error *err);

void em_writer_stop(em_writer *writer);

#endif
