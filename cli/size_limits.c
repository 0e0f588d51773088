/* size_limits: the memory estimate of a render and the memory available (size_limits.h). */
#include "size_limits.h"

#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <sys/resource.h>
#include <unistd.h>

#define GIB (1024.0 * 1024.0 * 1024.0)

size_t em_limits_estimate_bytes(const em_render_options *options, const em_batch_desc *batch)
{
    em_renderer_desc renderer = em_renderer_desc_resolve(&options->renderer);
    size_t pixels = (size_t)renderer.width * (size_t)renderer.height;
    size_t sample = renderer.bit_depth == 16 ? 2 : 1;
    const char *dot = batch->pattern ? strrchr(batch->pattern, '.') : NULL;
    bool exr = dot && strcmp(dot, ".exr") == 0;
    size_t frame = exr ? 16 : 4 * sample; /* one read-back of the beauty image */
    size_t aovs = (size_t)__builtin_popcount(batch->aovs) + (options->frame.mode == EM_MODE_VIEW);
    size_t aov_file = exr ? 16 : 4;
    size_t per_pixel = em_renderer_bytes_per_pixel(&renderer, &options->frame)
                       + 2 * frame                                  /* pixel pack buffers */
                       + 4 * sample + (exr ? 16 + 16 * aovs : 0)     /* frame buffers */
                       + 2 * (frame + aovs * aov_file + 4 * sample); /* two writer batches */
    if (batch->contact_sheet)
        per_pixel += 4 * (1 + EM_AOV_COUNT);
    return pixels * per_pixel;
}

/* MemAvailable of /proc/meminfo in bytes, or SIZE_MAX where it cannot be read. */
static size_t meminfo_available(void)
{
    FILE *file = fopen("/proc/meminfo", "r");
    char line[256];
    unsigned long long kb = 0;
    bool found = false;
    while (file && !found && fgets(line, sizeof line, file))
        found = sscanf(line, "MemAvailable: %llu kB", &kb) == 1;
    if (file)
        fclose(file);
    return found ? (size_t)(kb * 1024) : SIZE_MAX;
}

/* What ulimit -v leaves of the address space, or SIZE_MAX without a limit. */
static size_t address_space_left(void)
{
    struct rlimit limit;
    if (getrlimit(RLIMIT_AS, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY)
        return SIZE_MAX;
    FILE *file = fopen("/proc/self/statm", "r");
    unsigned long pages = 0;
    if (file) {
        if (fscanf(file, "%lu", &pages) != 1)
            pages = 0;
        fclose(file);
    }
    size_t used = (size_t)pages * (size_t)sysconf(_SC_PAGESIZE);
    return limit.rlim_cur > used ? (size_t)(limit.rlim_cur - used) : 0;
}

/* Reads a number of bytes from a cgroup file ("max" is no limit). */
static size_t read_cgroup_bytes(const char *folder, const char *name)
{
    char path[4200];
    snprintf(path, sizeof path, "/sys/fs/cgroup%s/%s", folder, name);
    FILE *file = fopen(path, "r");
    unsigned long long value = 0;
    bool found = file && fscanf(file, "%llu", &value) == 1;
    if (file)
        fclose(file);
    return found ? (size_t)value : SIZE_MAX;
}

/* memory.max less memory.current of this process's cgroup (v2) and of every cgroup
 * above it (a Slurm job's limit sits a level or two up), the tightest; SIZE_MAX when
 * none is set. */
static size_t cgroup_left(void)
{
    FILE *file = fopen("/proc/self/cgroup", "r");
    char line[4096], folder[4096] = "";
    while (file && fgets(line, sizeof line, file))
        if (strncmp(line, "0::", 3) == 0)
            snprintf(folder, sizeof folder, "%s", line + 3);
    if (file)
        fclose(file);
    folder[strcspn(folder, "\n")] = '\0';
    size_t left = SIZE_MAX;
    for (;;) {
        size_t max = read_cgroup_bytes(folder, "memory.max");
        size_t current = read_cgroup_bytes(folder, "memory.current");
        if (max != SIZE_MAX && current != SIZE_MAX) {
            size_t here = max > current ? max - current : 0;
            left = here < left ? here : left;
        }
        char *slash = strrchr(folder, '/');
        if (!slash || folder[0] == '\0')
            break;
        *slash = '\0';
    }
    return left;
}

int em_limits_check_memory(const em_render_options *options, const em_batch_desc *batch)
{
    size_t needed = em_limits_estimate_bytes(options, batch);
    em_renderer_desc renderer = em_renderer_desc_resolve(&options->renderer);
    const struct {
        size_t bytes;
        const char *source;
    } available[] = {
        {meminfo_available(), "MemAvailable in /proc/meminfo"},
        {address_space_left(), "left under ulimit -v"},
        {cgroup_left(), "left under the cgroup's memory.max"},
    };
    for (int i = 0; i < 3; i++)
        if (needed > available[i].bytes) {
            fprintf(stderr, "emerald: error: --size %dx%d: the render targets and frame buffers "
                            "need about %.2f GiB, but %.2f GiB of memory is available (%s)\n",
                    renderer.width, renderer.height, (double)needed / GIB,
                    (double)available[i].bytes / GIB, available[i].source);
            return EM_EXIT_USAGE;
        }
    return 0;
}
