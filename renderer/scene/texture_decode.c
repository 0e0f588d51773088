/* texture_decode: stb_image decoding with the size limits, on worker threads. */
#define _GNU_SOURCE /* sched_getaffinity, CPU_COUNT */
#include "texture_decode.h"

#include <errno.h>
#include <limits.h>
#include <sched.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "assets.h"
#include "stb_image.h"
#include "timing.h"
#include "util.h"

/* ---------------------------------------------------------------- one image */

void em_texture_set_problem(em_decoded_image *out, const char *format, ...)
{
    va_list args;
    va_start(args, format);
    int length = vsnprintf(NULL, 0, format, args);
    va_end(args);
    free(out->problem);
    out->problem = length >= 0 ? malloc((size_t)length + 1) : NULL;
    if (!out->problem)
        return;
    va_start(args, format);
    vsnprintf(out->problem, (size_t)length + 1, format, args);
    va_end(args);
}

bool em_texture_size_allowed(long width, long height)
{
    return width >= 1 && height >= 1 && width <= EM_MAX_TEXTURE_SIDE &&
           height <= EM_MAX_TEXTURE_SIDE &&
           (size_t)width * (size_t)height * 4 <= EM_MAX_TEXTURE_BYTES;
}

void em_texture_set_too_large(em_decoded_image *out, const char *model_path, const char *what,
                               long width, long height)
{
    em_texture_set_problem(out, "%s: %s is %ldx%ld, over the limit of %d per side and %zu MiB "
                                "decoded; using the default",
                           model_path, what, width, height, EM_MAX_TEXTURE_SIDE,
                           EM_MAX_TEXTURE_BYTES >> 20);
}

/* stb_image leaves its reason unset on some failures; a NULL must never reach printf.
 * The reason is per thread (the Debian build has STBI_THREAD_LOCAL). */
static const char *decode_failure(void)
{
    const char *reason = stbi_failure_reason();
    return reason && *reason ? reason : "corrupt or unsupported image";
}

/* A PNG's size straight from its IHDR chunk: stb_image's own header check refuses a very
 * large one as "unknown image type", which would hide the size limit from the message. */
static bool png_header_size(const unsigned char *bytes, size_t size, long *width, long *height)
{
    static const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    if (size < 24 || memcmp(bytes, signature, 8) != 0 || memcmp(bytes + 12, "IHDR", 4) != 0)
        return false;
    const unsigned char *field = bytes + 16;
    *width = (long)((uint32_t)field[0] << 24 | (uint32_t)field[1] << 16 |
                    (uint32_t)field[2] << 8 | field[3]);
    *height = (long)((uint32_t)field[4] << 24 | (uint32_t)field[5] << 16 |
                     (uint32_t)field[6] << 8 | field[7]);
    return true;
}

/* Scanned for alpha here, on the worker, not on the thread that waits for all of them.
 * The rows stay top first, as files store them, though GL's first row is its bottom one:
 * the meshes' texture coordinates are turned instead (assets.c, fill_vertex), once a
 * vertex, where turning the pixels was a copy of every texel (side by side, Sponza's
 * texture decode 0.93 -> 0.87 s; bench/README.md). */
void em_texture_adopt_pixels(unsigned char *pixels, int width, int height,
                             em_decoded_image *out)
{
    bool has_alpha = false;
    for (size_t i = 3; i < (size_t)width * height * 4 && !has_alpha; i += 4)
        has_alpha = pixels[i] < 255;
    out->pixels = pixels;
    out->width = width;
    out->height = height;
    out->has_alpha = has_alpha;
}

void em_texture_decode_bytes(const char *model_path, const char *what,
                             const unsigned char *bytes, size_t size, em_decoded_image *out)
{
    int width, height, channels;
    long png_width, png_height;
    if (size > INT_MAX) {
        em_texture_set_problem(out, "%s: %s is too large (%zu bytes); using the default",
                               model_path, what, size);
        return;
    }
    if (png_header_size(bytes, size, &png_width, &png_height) &&
        !em_texture_size_allowed(png_width, png_height)) {
        em_texture_set_too_large(out, model_path, what, png_width, png_height);
        return;
    }
    if (!stbi_info_from_memory(bytes, (int)size, &width, &height, &channels)) {
        em_texture_set_problem(out, "%s: %s cannot be decoded (%s); using the default",
                               model_path, what, decode_failure());
        return;
    }
    if (!em_texture_size_allowed(width, height)) {
        em_texture_set_too_large(out, model_path, what, width, height);
        return;
    }
    unsigned char *pixels = stbi_load_from_memory(bytes, (int)size, &width, &height, &channels, 4);
    if (!pixels) {
        em_texture_set_problem(out, "%s: %s cannot be decoded (%s); using the default",
                               model_path, what, decode_failure());
        return;
    }
    em_texture_adopt_pixels(pixels, width, height, out);
}

/* Only regular files are opened: opening a FIFO named by a material would block, and a
 * device could feed the read forever. */
void em_texture_decode_file(const char *model_path, const char *path, const char *what,
                            em_decoded_image *out)
{
    struct stat info;
    FILE *file = NULL;
    const char *problem = NULL;
    unsigned char *bytes = NULL;
    size_t size = 0;
    if (stat(path, &info) != 0)
        problem = strerror(errno);
    else if (!S_ISREG(info.st_mode))
        problem = "not a regular file";
    else if (!(file = fopen(path, "rb")))
        problem = strerror(errno);
    else if ((uintmax_t)info.st_size > INT_MAX)
        problem = "larger than 2 GiB";
    else if (!(bytes = malloc(info.st_size ? (size_t)info.st_size : 1)))
        problem = "out of memory";
    else if ((size = fread(bytes, 1, (size_t)info.st_size, file)) != (size_t)info.st_size)
        problem = "read error";
    if (file)
        fclose(file);
    if (problem)
        em_texture_set_problem(out, "%s: texture %s cannot be read (%s); using the default",
                               model_path, path, problem);
    else
        em_texture_decode_bytes(model_path, what, bytes, size, out);
    free(bytes);
}

void em_decoded_image_free(em_decoded_image *image)
{
    stbi_image_free(image->pixels);
    free(image->problem);
    memset(image, 0, sizeof *image);
}

/* ---------------------------------------------------------------- the batch */

int em_decode_thread_count(int jobs)
{
    int cores = 0;
    cpu_set_t set;
    if (sched_getaffinity(0, sizeof set, &set) == 0)
        cores = CPU_COUNT(&set);
    if (cores < 1)
        cores = (int)sysconf(_SC_NPROCESSORS_ONLN);
    if (cores < 1)
        cores = 1;
    if (cores > EM_MAX_DECODE_THREADS)
        cores = EM_MAX_DECODE_THREADS;
    return jobs < cores ? jobs : cores;
}

void em_decode_batch_init(em_decode_batch *batch, const char *model_path)
{
    memset(batch, 0, sizeof *batch);
    batch->model_path = model_path;
    pthread_mutex_init(&batch->lock, NULL);
}

em_decoded_image *em_decode_batch_find(em_decode_batch *batch, const char *key)
{
    for (int i = 0; i < batch->count; i++)
        if (strcmp(batch->jobs[i].key, key) == 0)
            return &batch->jobs[i].result;
    return NULL;
}

static bool add_job(em_decode_batch *batch, const char *key, const char *what,
                    const void *bytes, size_t size)
{
    if (batch->started || em_decode_batch_find(batch, key))
        return true;
    em_decode_job *jobs = em_array_grow(batch->jobs, batch->count, sizeof *jobs);
    if (!jobs)
        return false;
    batch->jobs = jobs;
    em_decode_job job = {strdup(key), strdup(what), NULL, size, {0}};
    if (bytes)
        job.bytes = malloc(size ? size : 1);
    if (!job.key || !job.what || (bytes && !job.bytes)) {
        free(job.key);
        free(job.what);
        free(job.bytes);
        return false;
    }
    if (bytes)
        memcpy(job.bytes, bytes, size);
    jobs[batch->count++] = job;
    return true;
}

bool em_decode_batch_add_file(em_decode_batch *batch, const char *path)
{
    char what[8300];
    snprintf(what, sizeof what, "texture %s", path);
    return add_job(batch, path, what, NULL, 0);
}

bool em_decode_batch_add_bytes(em_decode_batch *batch, const char *key, const char *what,
                               const void *bytes, size_t size)
{
    return add_job(batch, key, what, bytes, size);
}

static void run_job(const em_decode_batch *batch, em_decode_job *job)
{
    if (job->bytes)
        em_texture_decode_bytes(batch->model_path, job->what, job->bytes, job->size,
                                &job->result);
    else
        em_texture_decode_file(batch->model_path, job->key, job->what, &job->result);
    free(job->bytes); /* the encoded copy is done with */
    job->bytes = NULL;
}

/* Each worker takes the next job until none is left: results land in their job's slot,
 * so which thread decoded what changes nothing. */
static void *worker(void *argument)
{
    em_decode_batch *batch = argument;
    for (;;) {
        pthread_mutex_lock(&batch->lock);
        int index = batch->next < batch->count ? batch->next++ : -1;
        pthread_mutex_unlock(&batch->lock);
        if (index < 0)
            return NULL;
        run_job(batch, &batch->jobs[index]);
        double now = em_wall_seconds();
        pthread_mutex_lock(&batch->lock);
        if (now > batch->finished)
            batch->finished = now;
        pthread_mutex_unlock(&batch->lock);
    }
}

void em_decode_batch_start(em_decode_batch *batch)
{
    if (batch->started)
        return;
    batch->started = true;
    int wanted = em_decode_thread_count(batch->count);
    while (batch->thread_count < wanted &&
           pthread_create(&batch->threads[batch->thread_count], NULL, worker, batch) == 0)
        batch->thread_count++;
}

void em_decode_batch_wait(em_decode_batch *batch)
{
    batch->started = true;
    for (int i = 0; i < batch->thread_count; i++)
        pthread_join(batch->threads[i], NULL);
    batch->thread_count = 0;
    worker(batch); /* what no thread took: none, unless a thread could not start */
}

void em_decode_batch_free(em_decode_batch *batch)
{
    em_decode_batch_wait(batch);
    for (int i = 0; i < batch->count; i++) {
        em_decoded_image_free(&batch->jobs[i].result);
        free(batch->jobs[i].key);
        free(batch->jobs[i].what);
        free(batch->jobs[i].bytes);
    }
    free(batch->jobs);
    pthread_mutex_destroy(&batch->lock);
    memset(batch, 0, sizeof *batch);
}
