/* texture_decode: texture files and encoded bytes to RGBA8 pixels (stb_image) with the
 * size limits of assets.h, and a model's textures decoded on worker threads (one per
 * core the process may run on) ahead of the material pass that uses them.
 *
 * Nothing here prints: a texture that cannot be used comes back with its warning's
 * text, and assets.c prints it where the serial material pass reaches that texture, so
 * warnings keep the order and the count they have without threads. */
#ifndef EM_TEXTURE_DECODE_H
#define EM_TEXTURE_DECODE_H

#include <pthread.h>
#include <stdbool.h>
#include <stddef.h>

typedef struct {
    unsigned char *pixels; /* RGBA8, top row first, as stored; NULL on failure */
    int width, height;
    bool has_alpha;        /* some texel's alpha is under 255 */
    char *problem;         /* on failure: the whole warning ("MODEL: texture X cannot ...") */
} em_decoded_image;

/* Reads a regular file and decodes it. what names it in the warning ("texture PATH"). */
void em_texture_decode_file(const char *model_path, const char *path, const char *what,
                            em_decoded_image *out);
/* Decodes encoded bytes (PNG, JPEG, TGA, ...), e.g. a texture embedded in a model. */
void em_texture_decode_bytes(const char *model_path, const char *what,
                             const unsigned char *bytes, size_t size, em_decoded_image *out);
/* Takes RGBA8 pixels, top row first (what an uncompressed embedded texture becomes). */
void em_texture_adopt_pixels(unsigned char *pixels, int width, int height,
                             em_decoded_image *out);
/* The problem as a warning of its own, for failures found outside the decoder. */
void em_texture_set_problem(em_decoded_image *out, const char *format, ...)
    __attribute__((format(printf, 2, 3)));
/* The problem of an image over the size limits: one wording for every kind of source. */
void em_texture_set_too_large(em_decoded_image *out, const char *model_path, const char *what,
                              long width, long height);
void em_decoded_image_free(em_decoded_image *image);

/* Checked on the header's size before decoding (EM_MAX_TEXTURE_SIDE, _BYTES). */
bool em_texture_size_allowed(long width, long height);

typedef struct {
    char *key;            /* the name the material pass looks it up by */
    char *what;           /* "texture PATH" or "embedded texture REF" */
    unsigned char *bytes; /* a copy of embedded encoded bytes; NULL: read the file `key` */
    size_t size;
    em_decoded_image result;
} em_decode_job;

#define EM_MAX_DECODE_THREADS 64

/* One model's textures: jobs added (each key once), decoded on threads between start and
 * wait, then taken by key. */
typedef struct {
    const char *model_path;
    em_decode_job *jobs;
    int count;
    pthread_t threads[EM_MAX_DECODE_THREADS];
    int thread_count;
    int next;             /* the next job a worker takes (under lock) */
    pthread_mutex_t lock;
    double finished;      /* em_wall_seconds when the last job was done */
    bool started;
} em_decode_batch;

void em_decode_batch_init(em_decode_batch *batch, const char *model_path);
/* A texture file (path as the material pass resolves it); false when out of memory. */
bool em_decode_batch_add_file(em_decode_batch *batch, const char *path);
/* Embedded encoded bytes, copied: the model's own copy may go before the decode ends. */
bool em_decode_batch_add_bytes(em_decode_batch *batch, const char *key, const char *what,
                               const void *bytes, size_t size);
/* Starts the workers (min(cores, jobs)); decodes on this thread if none can start. */
void em_decode_batch_start(em_decode_batch *batch);
/* Waits for every job (also when some were never started). */
void em_decode_batch_wait(em_decode_batch *batch);
/* After wait: the result for key, or NULL when it was not added. The caller may move
 * pixels out (setting them NULL); the problem stays for a later look-up of the key. */
em_decoded_image *em_decode_batch_find(em_decode_batch *batch, const char *key);
/* Waits, then frees every job and what is left of its result. */
void em_decode_batch_free(em_decode_batch *batch);

/* Worker threads a batch of `jobs` textures gets: the CPUs this process may run on
 * (sched_getaffinity, as nproc), at most jobs and EM_MAX_DECODE_THREADS. */
int em_decode_thread_count(int jobs);

#endif
