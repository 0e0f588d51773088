/* The fuzz targets' inputs replayed without clang: every file of tests/fuzz/corpus/TARGET/
 * (the seeds) and tests/fuzz/regressions/TARGET/ (inputs that once crashed, or broke a
 * rule the target checks) goes through the target's entry point, compiled here by the
 * normal compiler under the name em_fuzz_TARGET. A target aborts on a broken rule, so a
 * regression shows as a crash of this test; under `make check SAN=1` ASan and UBSan watch
 * the same runs. EM_FUZZ_DIR names the folder when the test does not run from the
 * repository root. */
#include <dirent.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tap.h"

int em_fuzz_scene(const uint8_t *data, size_t size);
int em_fuzz_framespec(const uint8_t *data, size_t size);
int em_fuzz_model(const uint8_t *data, size_t size);

static const struct {
    const char *name;
    int (*run)(const uint8_t *data, size_t size);
} TARGETS[] = {
    {"scene", em_fuzz_scene},
    {"framespec", em_fuzz_framespec},
    {"model", em_fuzz_model},
};

static unsigned char *read_file(const char *path, size_t *size)
{
    FILE *file = fopen(path, "rb");
    if (!file)
        return NULL;
    size_t capacity = 4096, used = 0, got;
    unsigned char *data = malloc(capacity);
    while (data && (got = fread(data + used, 1, capacity - used, file)) > 0) {
        used += got;
        if (used == capacity) {
            unsigned char *grown = realloc(data, capacity *= 2);
            if (!grown)
                free(data);
            data = grown;
        }
    }
    fclose(file);
    *size = used;
    return data;
}

static int compare_names(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

/* The names of the plain files in folder, sorted so that runs are repeatable. */
static int list_files(const char *folder, char ***names)
{
    DIR *dir = opendir(folder);
    int count = 0;
    *names = NULL;
    if (!dir)
        return -1;
    for (struct dirent *entry; (entry = readdir(dir));) {
        if (entry->d_name[0] == '.')
            continue; /* ., .. and hidden files such as .gitkeep */
        char **grown = realloc(*names, sizeof **names * (size_t)(count + 1));
        if (!grown)
            break;
        *names = grown;
        (*names)[count++] = strdup(entry->d_name);
    }
    closedir(dir);
    if (count > 1) /* qsort wants a non-NULL array even for nothing */
        qsort(*names, (size_t)count, sizeof **names, compare_names);
    return count;
}

static void replay_folder(const char *root, int target, const char *kind)
{
    char folder[1024];
    snprintf(folder, sizeof folder, "%s/%s/%s", root, kind, TARGETS[target].name);
    char **names;
    int count = list_files(folder, &names), replayed = 0;
    for (int i = 0; i < count; i++) {
        char path[2048];
        size_t size = 0;
        snprintf(path, sizeof path, "%s/%s", folder, names[i]);
        unsigned char *data = read_file(path, &size);
        if (data) {
            printf("# %s: %s\n", TARGETS[target].name, path); /* names the culprit of a crash */
            fflush(stdout);
            replayed += TARGETS[target].run(data, size) == 0;
        }
        free(data);
        free(names[i]);
    }
    free(names);
    /* The seeds must be there; a target whose fuzzing never found anything has an empty
     * regressions folder (kept by a .gitkeep). */
    bool expected = strcmp(kind, "corpus") == 0 ? count > 0 : count >= 0;
    TAP_OK(expected && replayed == count, "fuzz_%s: all %d files of %s replay without a crash",
           TARGETS[target].name, count, folder);
}

int main(void)
{
    const char *root = getenv("EM_FUZZ_DIR");
    if (!root || !*root)
        root = "tests/fuzz";
    for (size_t t = 0; t < sizeof TARGETS / sizeof TARGETS[0]; t++) {
        replay_folder(root, (int)t, "corpus");
        replay_folder(root, (int)t, "regressions");
    }
    return tap_done();
}
