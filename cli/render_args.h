/* render_args: the command line of `emerald render`: its help text, option table and
 * the request it yields. Render settings are checked when parsed (so a bad value stops
 * everything before any work) and kept in command-line order, to be applied over the
 * scene's own [render]/[camera] values once the scene is read. */
#ifndef EM_RENDER_ARGS_H
#define EM_RENDER_ARGS_H

#include <stdbool.h>

#include "anim.h"
#include "frame_output.h"
#include "load.h"
#include "options.h"

#define EM_MAX_RENDER_SETTINGS 128
#define EM_MAX_COMMAND_LIGHTS 64

typedef struct {
    int code;          /* the option's getopt code */
    const char *value; /* its argument (NULL for flags) */
} em_render_setting;

typedef struct {
    const char *command;    /* "render" or "path": which help and options apply */
    const char *scene_path; /* a scene file, or a model file Assimp imports */
    const char *frames;     /* NULL: the default (0, or every frame of an --orbit) */
    const char *camera_path;
    em_output_request output;
    em_load_options load;
    int gpu_index; /* -1: automatic */
    bool quiet, verbose;
    em_render_setting settings[EM_MAX_RENDER_SETTINGS];
    int setting_count;
    /* camera and lights from the command line */
    bool has_camera_position, has_look_at;
    float camera_position[3], look_at[3];
    int orbit_frames; /* 0: no orbit */
    float orbit_elevation_degrees;
    float orbit_turns;
    em_path_options path_options;
    em_light_def lights[EM_MAX_COMMAND_LIGHTS];
    int light_count;
    bool z_up; /* --up z: the model's +Z is turned to +Y */
    bool up_given; /* --up was given: only for a model file */
    const char *dump_path; /* `emerald path --dump FILE` */
    /* which of the listed frames this process renders */
    int shard_index, shard_count; /* --shard K/N; shard_count 0: all */
    bool skip_existing;
    /* timing logs */
    const char *timings_path; /* --timings FILE.csv|FILE.jsonl */
    const char *trace_path;   /* --trace FILE.json */
    bool timings_sync;
} em_render_request;

/* Returns -1 to go on, or an exit status to stop with (0 after --help, 2 after an error,
 * which has been printed). */
int em_render_parse_arguments(const char *command, int argc, char **argv,
                              em_render_request *request);

/* Checks what depends on the frame count: the output name. Returns 0 or 2 (printed). */
int em_render_check_output(const em_render_request *request, long frame_count);

/* Whether ARG ("--size", "-s", ...) is an option of render followed by a value. */
bool em_render_option_takes_value(const char *arg);

/* Applies the command line's render settings over options (already validated). */
void em_render_apply_settings(const em_render_request *request, em_render_options *options);

#endif
