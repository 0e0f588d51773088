/* output_file: text output files written under a temporary name (output_file.h). */
#include "output_file.h"

#include <errno.h>
#include <string.h>
#include <unistd.h>

#include "error.h"
#include "output.h"

int em_output_file_open(em_output_file *out, const char *path)
{
    memset(out, 0, sizeof *out);
    em_error err = {0};
    snprintf(out->path, sizeof out->path, "%s", path);
    snprintf(out->temporary, sizeof out->temporary, "%s.tmp%ld", path, (long)getpid());
    if (em_output_make_parent_folders(path, &err)) {
        em_error_print(&err);
        return EM_EXIT_OUTPUT;
    }
    if (!(out->file = fopen(out->temporary, "w"))) {
        fprintf(stderr, "emerald: error: %s: cannot write: %s\n", path, strerror(errno));
        return EM_EXIT_OUTPUT;
    }
    return 0;
}

int em_output_file_close(em_output_file *out, bool keep)
{
    if (!out->file)
        return 0;
    bool failed = ferror(out->file) != 0;
    failed |= fclose(out->file) != 0;
    out->file = NULL;
    if (keep && !failed && rename(out->temporary, out->path) == 0)
        return 0;
    int saved = errno;
    remove(out->temporary);
    if (!keep)
        return 0;
    fprintf(stderr, "emerald: error: %s: cannot write: %s\n", out->path, strerror(saved));
    return EM_EXIT_OUTPUT;
}
