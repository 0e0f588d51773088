/* util: atomic files, growable arrays, row flips and portable paths. */
#include "util.h"

#include <errno.h>
#include <limits.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* ---------------------------------------------------------------- atomic files */

void em_temp_path(const char *path, char *out, size_t size)
{
    snprintf(out, size, "%s.tmp%ld", path, (long)getpid());
}

int em_commit_temp(const char *temporary, const char *path, em_error *err)
{
    if (rename(temporary, path) == 0)
        return 0;
    int saved = errno;
    remove(temporary);
    return em_error_set(err, EM_EXIT_OUTPUT, path, 0, 0, "cannot rename into place: %s",
                        strerror(saved));
}

int em_make_parent_folders(const char *path, em_error *err)
{
    char folder[EM_PATH_MAX];
    snprintf(folder, sizeof folder, "%s", path);
    char *slash = strrchr(folder, '/');
    if (!slash || slash == folder)
        return 0;
    *slash = '\0';
    for (char *c = folder + 1;; c++) {
        if (*c != '/' && *c != '\0')
            continue;
        char saved = *c;
        *c = '\0';
        if (mkdir(folder, 0777) != 0 && errno != EEXIST)
            return em_error_set(err, EM_EXIT_OUTPUT, folder, 0, 0, "cannot create folder: %s",
                                strerror(errno));
        *c = saved;
        if (saved == '\0')
            break;
    }
    return 0;
}

int em_atomic_open(em_atomic_file *atomic, const char *path, const char *mode, em_error *err)
{
    memset(atomic, 0, sizeof *atomic);
    snprintf(atomic->path, sizeof atomic->path, "%s", path);
    em_temp_path(path, atomic->temporary, sizeof atomic->temporary);
    if (em_make_parent_folders(path, err))
        return -1;
    atomic->file = fopen(atomic->temporary, mode);
    if (!atomic->file)
        return em_error_set(err, EM_EXIT_OUTPUT, path, 0, 0, "cannot write: %s",
                            strerror(errno));
    return 0;
}

int em_atomic_close(em_atomic_file *atomic, bool keep, em_error *err)
{
    if (!atomic->file)
        return 0;
    bool failed = ferror(atomic->file) != 0;
    int saved = errno;
    if (fclose(atomic->file) != 0 && !failed) {
        failed = true;
        saved = errno;
    }
    atomic->file = NULL;
    if (!keep || failed) {
        remove(atomic->temporary);
        return keep ? em_error_set(err, EM_EXIT_OUTPUT, atomic->path, 0, 0, "cannot write: %s",
                                   strerror(saved))
                    : 0;
    }
    return em_commit_temp(atomic->temporary, atomic->path, err);
}

int em_write_file_atomically(const char *path, const void *data, size_t size, em_error *err)
{
    char temporary[EM_PATH_MAX + 32];
    em_temp_path(path, temporary, sizeof temporary);
    FILE *file = fopen(temporary, "wb");
    if (!file)
        return em_error_set(err, EM_EXIT_OUTPUT, path, 0, 0, "cannot write: %s", strerror(errno));
    bool failed = fwrite(data, 1, size, file) != size;
    int saved = errno;
    if (fclose(file) != 0 && !failed) {
        failed = true;
        saved = errno;
    }
    if (failed) {
        remove(temporary);
        return em_error_set(err, EM_EXIT_OUTPUT, path, 0, 0, "cannot write: %s", strerror(saved));
    }
    return em_commit_temp(temporary, path, err);
}

/* ---------------------------------------------------------------- arrays */

/* The capacity an array of count items has when it only grew through em_array_grow. */
static size_t implied_capacity(int count)
{
    if (count <= 0)
        return 0;
    size_t capacity = 8;
    while (capacity < (size_t)count)
        capacity *= 2;
    return capacity;
}

void *em_array_grow(void *items, int count, size_t item_size)
{
    size_t capacity = implied_capacity(count);
    if ((size_t)count < capacity)
        return items;
    if (count == INT_MAX)
        return NULL;
    size_t grown = capacity ? capacity * 2 : 8;
    if (grown > SIZE_MAX / item_size)
        return NULL;
    return realloc(items, grown * item_size);
}

/* ---------------------------------------------------------------- rows, paths */

void em_flip_rows(void *pixels, size_t row_bytes, int height)
{
    unsigned char *bytes = pixels;
    for (int y = 0; y < height / 2; y++) {
        unsigned char *top = bytes + (size_t)y * row_bytes;
        unsigned char *bottom = bytes + (size_t)(height - 1 - y) * row_bytes;
        for (size_t i = 0; i < row_bytes; i++) {
            unsigned char t = top[i];
            top[i] = bottom[i];
            bottom[i] = t;
        }
    }
}

void em_portable_path(char *path)
{
    for (char *c = path; *c; c++)
        if (*c == '\\')
            *c = '/';
}
