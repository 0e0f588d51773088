/* request: what a command line asks of `emerald render`, `path` and `sweep`, parsed
 * through the option table (options.h): the world to load, the batch to write, the
 * frames, and the render settings in command-line order, to be applied over the scene's
 * own [render] values once the scene is read. */
#ifndef EM_REQUEST_H
#define EM_REQUEST_H

#include <stdbool.h>

#include "emerald.h"
#include "framespec.h"
#include "option_table.h"

#define EM_SWEEP_MAX_SETS 8
#define EM_SWEEP_MAX_VALUES 64

/* One `sweep --set NAME=V1,V2,...`. */
typedef struct {
    const em_option *option;
    char name[64];
    char *values[EM_SWEEP_MAX_VALUES];
    int value_count;
    char *storage; /* the values' text, owned */
} em_sweep_set;

typedef struct em_request {
    const char *command; /* "render", "path" or "sweep" */
    unsigned command_bit;
    em_world_desc world;
    em_batch_desc batch;
    em_render_options shown_defaults; /* what --help prints as defaults */
    const char *frames;  /* NULL: the default (0, or every frame of an --orbit) */
    bool quiet, verbose, help;
    bool choose_gpu;
    int gpu_index;
    const char *dump_path;          /* path --dump */
    int shard_index, shard_count;   /* --shard K/N; shard_count 0: all */
    bool skip_existing;
    /* sweep */
    em_sweep_set sets[EM_SWEEP_MAX_SETS];
    int set_count;
    int repeat, warmup;
    const char *csv_path;
    /* the render settings of the command line, in order */
    struct {
        const em_option *option;
        const char *value;
    } settings[EM_MAX_SETTINGS];
    int setting_count;
} em_request;

/* Parses the arguments of command ("render", "path" or "sweep"); --help prints
 * help_intro, the command's options from the table, then help_footer. Returns -1 to go
 * on, or an exit status to stop with (0 after --help, 2 after a usage error, printed). */
int em_request_parse(const char *command, const char *help_intro, const char *help_footer,
                     int argc, char **argv, em_request *request);

/* The options of the render: the world's defaults, the scene's [render] lines, then the
 * command line's settings. Errors in [render] lines name FILE:LINE:COL (exit 3). */
int em_request_options(const em_request *request, const em_world *world,
                       em_render_options *options, em_error *err);

/* Checks what depends on the frame count: the output name. Returns 0 or 2 (printed). */
int em_request_check_output(const em_request *request, long frame_count);

/* Adds a render setting (a table row and its value) as if it came last on the command
 * line, checking it first. Errors: exit status 2. */
int em_request_add_setting(em_request *request, const em_option *option, const char *value,
                           em_error *err);

/* Everything before the GL context: the frame list (checked with the output name), the
 * world loaded, its options (defaults, the scene's [render], the command line) and the
 * world prepared with them. Returns 0, or an exit status after printing the error; on
 * failure nothing needs freeing. */
int em_request_load(const em_request *request, em_frame_spec *frames, em_world **world,
                    em_render_options *options);

void em_request_free(em_request *request);

#endif
