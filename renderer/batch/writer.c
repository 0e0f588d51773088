/* writer: the worker thread that encodes and writes frames. */
#include "writer.h"
#include "util.h"

#include <stdlib.h>
#include <string.h>

#include "timing.h"

/* ---------------------------------------------------------------- worker */

static int write_file(em_write_batch *batch, em_write_file *file)
{
    double start = em_wall_seconds();
    if (file->exr) {
        int status = em_exr_write(file->path, &file->exr_format, file->planes, file->plane_count,
                                  &file->metadata, &batch->err);
        batch->write_seconds += em_wall_seconds() - start;
        return status;
    }
    if (em_output_encode_png(&file->png, &file->text, &batch->encoded, &batch->err)) {
        em_error_set(&batch->err, EM_EXIT_OUTPUT, file->path, 0, 0, "cannot encode the PNG");
        return -1;
    }
    double encoded = em_wall_seconds();
    batch->encode_seconds += encoded - start;
    int status = em_write_file_atomically(file->path, batch->encoded.data, batch->encoded.size, &batch->err);
    batch->write_seconds += em_wall_seconds() - encoded;
    return status;
}

static void write_batch(em_write_batch *batch)
{
    batch->status = 0;
    batch->encode_seconds = batch->write_seconds = 0;
    for (int f = 0; f < batch->file_count && batch->status == 0; f++)
        batch->status = write_file(batch, &batch->files[f]);
}

static em_write_batch *queued_batch(em_writer *writer)
{
    for (int b = 0; b < 2; b++)
        if (writer->batches[(writer->next + b) % 2].state == BATCH_QUEUED)
            return &writer->batches[(writer->next + b) % 2];
    return NULL;
}

static void *work(void *argument)
{
    em_writer *writer = argument;
    pthread_mutex_lock(&writer->lock);
    for (;;) {
        em_write_batch *batch;
        while (!(batch = queued_batch(writer)) && !writer->stopping)
            pthread_cond_wait(&writer->changed, &writer->lock);
        if (!batch)
            break;
        pthread_mutex_unlock(&writer->lock);
        double start = em_wall_seconds();
        write_batch(batch); /* the main thread does not touch a queued batch */
        double end = em_wall_seconds();
        pthread_mutex_lock(&writer->lock);
        if (!writer->first_written && batch->file_count > 0) {
            writer->first_written = true;
            writer->first_start = start;
            writer->first_seconds = end - start;
        }
        batch->state = BATCH_DONE;
        pthread_cond_broadcast(&writer->changed);
    }
    pthread_mutex_unlock(&writer->lock);
    return NULL;
}

/* ---------------------------------------------------------------- main thread */

int em_writer_start(em_writer *writer, em_error *err)
{
    memset(writer, 0, sizeof *writer);
    pthread_mutex_init(&writer->lock, NULL);
    pthread_cond_init(&writer->changed, NULL);
    if (pthread_create(&writer->thread, NULL, work, writer) != 0)
        return em_error_set(err, EM_EXIT_OUTPUT, NULL, 0, 0, "cannot start the writer thread");
    writer->started = true;
    return 0;
}

/* Turns a written batch free again; returns its status. */
static int reclaim(em_write_batch *batch, em_write_report *report, em_error *err)
{
    report->row = batch->state == BATCH_DONE ? batch->row : -1;
    report->encode_seconds = batch->encode_seconds;
    report->write_seconds = batch->write_seconds;
    int status = batch->state == BATCH_DONE ? batch->status : 0;
    if (status)
        *err = batch->err;
    batch->state = BATCH_FREE;
    batch->file_count = 0;
    return status;
}

em_write_batch *em_writer_acquire(em_writer *writer, em_write_report *report, em_error *err)
{
    pthread_mutex_lock(&writer->lock);
    em_write_batch *batch = &writer->batches[writer->next];
    while (batch->state == BATCH_QUEUED)
        pthread_cond_wait(&writer->changed, &writer->lock);
    pthread_mutex_unlock(&writer->lock);
    if (reclaim(batch, report, err))
        return NULL;
    batch->row = -1;
    writer->next = (writer->next + 1) % 2;
    return batch;
}

static void *file_buffer(em_write_file *file, size_t bytes)
{
    if (bytes > file->buffer_capacity) {
        void *grown = realloc(file->buffer, bytes);
        if (!grown)
            return NULL;
        file->buffer = grown;
        file->buffer_capacity = bytes;
    }
    return file->buffer;
}

static em_write_file *next_file(em_write_batch *batch, const char *path, em_error *err)
{
    if (batch->file_count == EM_BATCH_FILES) {
        em_error_set(err, EM_EXIT_OUTPUT, path, 0, 0, "too many files for one frame");
        return NULL;
    }
    em_write_file *file = &batch->files[batch->file_count];
    snprintf(file->path, sizeof file->path, "%s", path);
    return file;
}

int em_write_batch_add_png(em_write_batch *batch, const char *path, const em_png_image *image,
                     bool bottom_up, const em_png_text *text, em_error *err)
{
    em_write_file *file = next_file(batch, path, err);
    if (!file)
        return -1;
    size_t bytes = (size_t)image->width * image->height * 4 * (image->bit_depth == 16 ? 2 : 1);
    void *pixels = file_buffer(file, bytes);
    if (!pixels)
        return em_error_set(err, EM_EXIT_OUTPUT, path, 0, 0, "out of memory");
    size_t row = bytes / (size_t)image->height;
    for (int y = 0; y < image->height; y++)
        memcpy((unsigned char *)pixels + (size_t)y * row,
               (const unsigned char *)image->pixels +
                   (size_t)(bottom_up ? image->height - 1 - y : y) * row,
               row);
    file->exr = false;
    file->png = *image;
    file->png.pixels = pixels;
    file->text = text ? *text : (em_png_text){0};
    batch->file_count++;
    return 0;
}

int em_write_batch_add_exr(em_write_batch *batch, const char *path, const em_exr_format *format,
                     const em_exr_plane *planes, int plane_count, bool bottom_up,
                     const em_exr_metadata *metadata, em_error *err)
{
    em_write_file *file = next_file(batch, path, err);
    if (!file)
        return -1;
    if (plane_count > EM_EXR_MAX_PLANES)
        return em_error_set(err, EM_EXIT_OUTPUT, path, 0, 0, "too many EXR channels");
    size_t pixels = (size_t)format->width * format->height;
    float *values = file_buffer(file, pixels * sizeof(float) * (size_t)plane_count);
    if (!values)
        return em_error_set(err, EM_EXIT_OUTPUT, path, 0, 0, "out of memory");
    size_t width = (size_t)format->width;
    for (int p = 0; p < plane_count; p++) { /* each channel packed on its own */
        float *plane = values + pixels * (size_t)p;
        for (int y = 0; y < format->height; y++) {
            size_t from = (size_t)(bottom_up ? format->height - 1 - y : y) * width;
            for (size_t x = 0; x < width; x++)
                plane[(size_t)y * width + x] = planes[p].values[(from + x) * (size_t)planes[p].stride];
        }
        file->planes[p] = (em_exr_plane){planes[p].name, plane, 1, planes[p].sample};
    }
    file->exr = true;
    file->exr_format = *format;
    file->plane_count = plane_count;
    file->metadata = *metadata;
    batch->file_count++;
    return 0;
}

void em_writer_submit(em_writer *writer, em_write_batch *batch)
{
    pthread_mutex_lock(&writer->lock);
    batch->state = BATCH_QUEUED;
    pthread_cond_broadcast(&writer->changed);
    pthread_mutex_unlock(&writer->lock);
}

int em_writer_finish(em_writer *writer, em_write_report reports[2], int *count, em_error *err)
{
    int status = 0;
    *count = 0;
    pthread_mutex_lock(&writer->lock);
    while (writer->batches[0].state == BATCH_QUEUED || writer->batches[1].state == BATCH_QUEUED)
        pthread_cond_wait(&writer->changed, &writer->lock);
    pthread_mutex_unlock(&writer->lock);
    for (int b = 0; b < 2; b++) {
        int slot = (writer->next + b) % 2; /* the older batch first */
        em_write_report report;
        if (reclaim(&writer->batches[slot], &report, err) && status == 0)
            status = -1;
        if (report.row >= 0)
            reports[(*count)++] = report;
    }
    return status;
}

void em_writer_stop(em_writer *writer)
{
    if (writer->started) {
        pthread_mutex_lock(&writer->lock);
        writer->stopping = true;
        pthread_cond_broadcast(&writer->changed);
        pthread_mutex_unlock(&writer->lock);
        pthread_join(writer->thread, NULL);
    }
    for (int b = 0; b < 2; b++) {
        for (int f = 0; f < EM_BATCH_FILES; f++)
            free(writer->batches[b].files[f].buffer);
        free(writer->batches[b].encoded.data);
    }
    pthread_mutex_destroy(&writer->lock);
    pthread_cond_destroy(&writer->changed);
    memset(writer, 0, sizeof *writer);
}
