/* output_file: a text output file of the CLI (path --dump, sweep --csv) written as
 * frames are: its folders created as -o creates them, the text written under a
 * temporary name beside it and renamed into place only when complete, so that a failed
 * or interrupted run leaves no half-written file. */
#ifndef EM_OUTPUT_FILE_H
#define EM_OUTPUT_FILE_H

#include <stdbool.h>
#include <stdio.h>

typedef struct {
    FILE *file;
    char path[4096];
    char temporary[4200];
} em_output_file;

/* Opens PATH's temporary file, creating its folders. Returns 0, or EM_EXIT_OUTPUT after
 * printing the error. */
int em_output_file_open(em_output_file *out, const char *path);

/* Closes the file; renames it into place when keep is true and every write succeeded,
 * else removes it. Returns 0, or EM_EXIT_OUTPUT after printing the error (only when
 * keep is true). */
int em_output_file_close(em_output_file *out, bool keep);

#endif
