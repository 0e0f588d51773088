/* util: the small helpers every layer shares: files that appear complete or not at all
 * (a temporary name in the same folder, then rename), one growable-array rule, turning
 * image rows upside down, and portable paths. No GL, no libraries beyond libc. */
#ifndef EM_UTIL_H
#define EM_UTIL_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

#include "error.h"

#define EM_PATH_MAX 4096

/* ---- atomic files ---------------------------------------------------------------- */

/* The temporary name beside path ("path.tmpPID"), which only rename makes visible. */
void em_temp_path(const char *path, char *out, size_t size);

/* Renames temporary to path (removing the temporary on failure). Errors: EM_EXIT_OUTPUT
 * naming path. */
int em_commit_temp(const char *temporary, const char *path, em_error *err);

/* A text or binary file written under its temporary name: open, write through `file`,
 * then close with keep = true to rename it into place, or false to drop it. */
typedef struct {
    FILE *file;
    char path[EM_PATH_MAX];
    char temporary[EM_PATH_MAX + 32];
} em_atomic_file;

/* Creates path's missing folders and opens the temporary file. Errors: EM_EXIT_OUTPUT. */
int em_atomic_open(em_atomic_file *atomic, const char *path, const char *mode, em_error *err);

/* Closes; renames into place when keep and nothing failed, else removes the temporary.
 * Errors (only when keep): EM_EXIT_OUTPUT naming the path. */
int em_atomic_close(em_atomic_file *atomic, bool keep, em_error *err);

/* Writes size bytes to path atomically. */
int em_write_file_atomically(const char *path, const void *data, size_t size, em_error *err);

/* Creates every missing folder on the way to path's folder. */
int em_make_parent_folders(const char *path, em_error *err);

/* ---- growable arrays ------------------------------------------------------------- */

/* Returns items (count of them, each item_size bytes) with room for one more, growing
 * the allocation by doubling; the capacity follows from count alone, so an array that
 * only ever grows through this needs no capacity field. NULL when memory runs out
 * (items is then unchanged and still owned by the caller). */
void *em_array_grow(void *items, int count, size_t item_size);

/* ---- images and paths ------------------------------------------------------------ */

/* Turns height rows of row_bytes bytes upside down in place (GL's rows start at the
 * bottom, image files' at the top). */
void em_flip_rows(void *pixels, size_t row_bytes, int height);

/* Scenes and material files written on Windows use backslashes: turns them into '/'. */
void em_portable_path(char *path);

#endif
