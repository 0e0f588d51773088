/* texture_lookup: the case-insensitive fallback for texture file names. */
#include "texture_lookup.h"

#include <dirent.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>

/* The folder part of path ("." when it has none) into folder. */
static void folder_of(const char *path, char *folder, size_t size)
{
    const char *slash = strrchr(path, '/');
    if (!slash)
        snprintf(folder, size, ".");
    else if (slash == path)
        snprintf(folder, size, "/");
    else
        snprintf(folder, size, "%.*s", (int)(slash - path), path);
}

/* The first regular file of folder named name but for letter case, in readdir's order
 * sorted out by taking the smallest name, so the choice does not depend on the file
 * system. */
static bool find_in_folder(const char *folder, const char *name, char *out, size_t size)
{
    DIR *dir = opendir(folder);
    if (!dir)
        return false;
    char best[1024] = "";
    struct dirent *entry;
    while ((entry = readdir(dir)) != NULL) {
        if (strcasecmp(entry->d_name, name) != 0 || strlen(entry->d_name) >= sizeof best)
            continue;
        char candidate[4096];
        struct stat info;
        snprintf(candidate, sizeof candidate, "%s/%s", folder, entry->d_name);
        if (stat(candidate, &info) == 0 && S_ISREG(info.st_mode) &&
            (!best[0] || strcmp(entry->d_name, best) < 0))
            snprintf(best, sizeof best, "%s", entry->d_name);
    }
    closedir(dir);
    if (!best[0])
        return false;
    return (size_t)snprintf(out, size, "%s/%s", folder, best) < size;
}

bool em_texture_case_insensitive(const char *path, const char *model_path, char *out,
                                 size_t size)
{
    struct stat info;
    if (stat(path, &info) == 0)
        return false;
    const char *slash = strrchr(path, '/');
    const char *name = slash ? slash + 1 : path;
    char folder[4096];
    folder_of(path, folder, sizeof folder);
    if (find_in_folder(folder, name, out, size))
        return true;
    folder_of(model_path, folder, sizeof folder);
    return find_in_folder(folder, name, out, size);
}
