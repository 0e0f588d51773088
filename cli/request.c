/* request: the command line of render, path and sweep through the option table. */
#include "request.h"

#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "args.h"

#define MAX_LONG_OPTIONS 128
#define ROW_CODE 256 /* getopt's code of table row i is ROW_CODE + i */

static unsigned command_bit(const char *command)
{
    if (strcmp(command, "path") == 0)
        return EM_CMD_PATH;
    if (strcmp(command, "sweep") == 0)
        return EM_CMD_SWEEP;
    if (strcmp(command, "info") == 0)
        return EM_CMD_INFO;
    return EM_CMD_RENDER;
}

static void set_defaults(const char *command, em_request *r)
{
    memset(r, 0, sizeof *r);
    r->command = command;
    r->command_bit = command_bit(command);
    r->batch.pattern = "frame_####.png";
    r->batch.exr_compression = EM_EXR_ZIP;
    r->batch.png_level = EM_PNG_DEFAULT_LEVEL;
    r->world.orbit_elevation_degrees = 20.0f;
    r->world.orbit_turns = 1.0f;
    r->repeat = 3;
    r->warmup = 1;
    em_render_options_defaults(&r->shown_defaults);
}

/* The getopt tables of a command, from the option table. */
typedef struct {
    struct option longs[MAX_LONG_OPTIONS];
    char shorts[64];
} getopt_tables;

static void make_tables(unsigned command, getopt_tables *t)
{
    int n = 0;
    size_t s = 0;
    t->shorts[s++] = ':';
    for (int i = 0; em_options[i].name && n < MAX_LONG_OPTIONS - 1; i++) {
        const em_option *o = &em_options[i];
        if (!(o->commands & command))
            continue;
        bool value = em_option_takes_value(o);
        t->longs[n++] = (struct option){o->name, value ? required_argument : no_argument, 0,
                                        ROW_CODE + i};
        if (o->short_name && s + 3 < sizeof t->shorts) {
            t->shorts[s++] = o->short_name;
            if (value)
                t->shorts[s++] = ':';
        }
    }
    t->longs[n] = (struct option){0, 0, 0, 0};
    t->shorts[s] = '\0';
}

static const em_option *row_of(int code)
{
    if (code >= ROW_CODE)
        return &em_options[code - ROW_CODE];
    for (const em_option *o = em_options; o->name; o++)
        if (o->short_name == code)
            return o;
    return NULL;
}

int em_request_add_setting(em_request *r, const em_option *option, const char *value,
                           em_error *err)
{
    char name[80];
    snprintf(name, sizeof name, "--%s", option->name);
    em_render_options scratch; /* checked now, replayed over the scene's values later */
    em_render_options_defaults(&scratch);
    if (em_option_apply(option, name, value, r, &scratch, err))
        return -1;
    if (r->setting_count == EM_MAX_SETTINGS)
        return em_error_set(err, EM_EXIT_USAGE, NULL, 0, 0, "more than %d render settings",
                            EM_MAX_SETTINGS);
    r->settings[r->setting_count].option = option;
    r->settings[r->setting_count].value = value;
    r->setting_count++;
    return 0;
}

/* One option of the command line: a setting is kept for later, the rest is applied. */
static int take(em_request *r, const em_option *option, const char *value)
{
    em_error err = {0};
    char name[80];
    snprintf(name, sizeof name, "--%s", option->name);
    int failed = option->target == EM_IN_OPTIONS
                     ? em_request_add_setting(r, option, value, &err)
                     : em_option_apply(option, name, value, r, NULL, &err);
    if (failed) {
        em_error_print(&err);
        return EM_EXIT_USAGE;
    }
    return 0;
}

static int parse_gpu_environment(em_request *r)
{
    const char *value = getenv("EMERALD_GPU");
    if (r->choose_gpu || !value || !*value)
        return 0;
    em_error err = {0};
    r->choose_gpu = true;
    if (em_arg_int("EMERALD_GPU", value, 0, 15, &r->gpu_index, &err)) {
        em_error_print(&err);
        return EM_EXIT_USAGE;
    }
    return 0;
}

static int parse_options(em_request *r, int argc, char **argv)
{
    getopt_tables tables;
    make_tables(r->command_bit, &tables);
    optind = 1;
    opterr = 0;
    int code;
    while ((code = getopt_long(argc, argv, tables.shorts, tables.longs, NULL)) != -1) {
        if (code == '?')
            return em_usage_error(r->command, "unknown option %s", argv[optind - 1]);
        if (code == ':')
            return em_usage_error(r->command, "option %s needs a value", argv[optind - 1]);
        const em_option *option = row_of(code);
        if (option->short_name == 'h') {
            r->help = true;
            return 0;
        }
        int status = take(r, option, optarg);
        if (status)
            return status;
    }
    return -1;
}

int em_request_parse(const char *command, const char *help_intro, const char *help_footer,
                     int argc, char **argv, em_request *r)
{
    set_defaults(command, r);
    int status = parse_options(r, argc, argv);
    if (r->help) {
        fputs(help_intro, stdout);
        em_options_print_help(r->command_bit, r);
        fputs(help_footer, stdout);
        return 0;
    }
    if (status >= 0)
        return status;
    r->world.quiet = r->quiet;
    if (parse_gpu_environment(r))
        return EM_EXIT_USAGE;
    if (optind >= argc)
        return em_usage_error(command, "no scene file given");
    if (optind + 1 < argc)
        return em_usage_error(command, "unexpected argument \"%s\"", argv[optind + 1]);
    if (r->command_bit == EM_CMD_PATH && !r->dump_path)
        return em_usage_error(command, "--dump FILE.csv is required");
    if (r->command_bit == EM_CMD_SWEEP && r->set_count == 0)
        return em_usage_error(command, "no --set NAME=V1,V2,... given");
    r->world.input_path = argv[optind];
    return -1;
}

/* ---------------------------------------------------------------- the scene's [render] */

/* The row of a [render] key: the long name with '-' for '_'. */
static const em_option *scene_key_row(const char *key)
{
    char name[80];
    snprintf(name, sizeof name, "%s", key);
    for (char *c = name; *c; c++)
        if (*c == '_')
            *c = '-';
    const em_option *option = em_option_find(name);
    return option && option->scene_key ? option : NULL;
}

/* Puts the scene line's place before a message of the option table (exit 3: bad input). */
static int at_line(em_error *err, const em_scene *scene, int line, int column)
{
    char message[sizeof err->message];
    snprintf(message, sizeof message, "%s", err->message);
    return em_error_set(err, EM_EXIT_INPUT, scene->file_path, line, column, "%s", message);
}

static int apply_scene_entry(const em_scene *scene, const em_render_entry *entry,
                             em_render_options *options, em_error *err)
{
    const em_option *option = scene_key_row(entry->key);
    if (!option) {
        char keys[256];
        em_options_scene_keys(keys, sizeof keys);
        return em_error_set(err, EM_EXIT_INPUT, scene->file_path, entry->line, entry->key_column,
                            "unknown [render] key \"%.80s\" (expected %s)", entry->key, keys);
    }
    int parts = em_option_parts(option);
    if (entry->value_count != parts)
        return em_error_set(err, EM_EXIT_INPUT, scene->file_path, entry->line, entry->key_column,
                            "[render] %s takes %d value%s, found %d", entry->key, parts,
                            parts == 1 ? "" : "s", entry->value_count);
    em_request scratch; /* [render] keys are settings: they touch options only */
    memset(&scratch, 0, sizeof scratch);
    if (em_option_apply(option, entry->key, entry->value, &scratch, options, err))
        return at_line(err, scene, entry->line, entry->value_columns[0]);
    return 0;
}

int em_request_options(const em_request *r, const em_world *world, em_render_options *options,
                       em_error *err)
{
    em_world_default_options(world, options);
    const em_scene *scene = em_world_scene(world);
    for (int i = 0; i < scene->render_entry_count; i++)
        if (apply_scene_entry(scene, &scene->render_entries[i], options, err))
            return -1;
    em_request scratch = *r; /* settings touch options only; checked when parsed */
    for (int i = 0; i < r->setting_count; i++) {
        char name[80];
        snprintf(name, sizeof name, "--%s", r->settings[i].option->name);
        if (em_option_apply(r->settings[i].option, name, r->settings[i].value, &scratch, options,
                            err))
            return -1;
    }
    return 0;
}

/* ---------------------------------------------------------------- output names */

int em_request_check_output(const em_request *r, long frame_count)
{
    if (r->command_bit != EM_CMD_RENDER)
        return 0;
    const char *pattern = r->batch.pattern;
    const char *dot = strrchr(pattern, '.');
    if (!dot || (strcmp(dot, ".png") != 0 && strcmp(dot, ".exr") != 0))
        return em_usage_error("render", "--output %s: the name must end in .png or .exr", pattern);
    if (frame_count > 1 && !em_pattern_has_number(pattern))
        return em_usage_error("render",
                              "--output %s has no '#' for the frame number, but %ld frames "
                              "are asked for",
                              pattern, frame_count);
    const char *sheet = r->batch.contact_sheet;
    const char *sheet_dot = sheet ? strrchr(sheet, '.') : NULL;
    if (sheet && (!sheet_dot || strcmp(sheet_dot, ".png") != 0))
        return em_usage_error("render", "--contact-sheet %s: the name must end in .png", sheet);
    if (r->batch.exr_float && r->batch.exr_half)
        return em_usage_error("render", "--exr-float and --exr-half exclude each other");
    if ((r->batch.aovs >> EM_AOV_CRYPTOMATTE & 1u) && strcmp(dot, ".exr") != 0)
        return em_usage_error("render", "--aov cryptomatte: Cryptomatte layers need EXR "
                                        "output (--output %s)", pattern);
    return 0;
}

void em_request_free(em_request *r)
{
    for (int k = 0; k < r->set_count; k++)
        free(r->sets[k].storage);
    r->set_count = 0;
}

/* ---------------------------------------------------------------- the world */

/* Whether the list names two different frames (`-f 1,1` is one frame, rendered once). */
static bool several_frames(const em_frame_spec *frames)
{
    long first = frames->frame_count ? em_frame_spec_at(frames, 0) : 0;
    for (long i = 1; i < frames->frame_count; i++)
        if (em_frame_spec_at(frames, i) != first)
            return true;
    return false;
}

static int parse_frames(const em_request *r, em_frame_spec *frames)
{
    char default_frames[32] = "0";
    if (r->world.orbit_frames > 0)
        snprintf(default_frames, sizeof default_frames, "0-%d", r->world.orbit_frames - 1);
    const char *spec = r->frames ? r->frames : default_frames;
    char message[256];
    if (em_frame_spec_parse(spec, frames, message, sizeof message))
        return em_usage_error(r->command, "--frames %s: %s", spec, message);
    return em_request_check_output(r, several_frames(frames) ? frames->frame_count : 1);
}

/* --up is for a model file; a scene that draws nothing is a mistake, not a black
 * sequence (`path` still follows its camera). */
static int check_input(const em_request *r, const em_world *world, em_error *err)
{
    const em_scene *scene = em_world_scene(world);
    if (!em_world_is_model(world) && r->up_given)
        return em_error_set(err, EM_EXIT_USAGE, NULL, 0, 0,
                            "--up: only for a model file; %s is a scene file, whose [models] "
                            "lines give each model's rotation", r->world.input_path);
    if (!em_world_is_model(world) && scene->instance_count == 0 && r->command_bit != EM_CMD_PATH)
        return em_error_set(err, EM_EXIT_INPUT, NULL, 0, 0,
                            "%s: the scene has no [models] and no [flat] instance: nothing to "
                            "render", scene->file_path);
    return 0;
}

int em_request_load(const em_request *r, em_frame_spec *frames, em_world **world,
                    em_render_options *options)
{
    memset(frames, 0, sizeof *frames);
    *world = NULL;
    int status = parse_frames(r, frames);
    if (status) { /* a usage error about the output names comes after the frames parsed */
        em_frame_spec_free(frames);
        return status;
    }
    em_error err = {0};
    if (em_world_load(&r->world, world, &err) == 0 && check_input(r, *world, &err) == 0 &&
        em_request_options(r, *world, options, &err) == 0 &&
        em_world_prepare(*world, options, &err) == 0)
        return 0;
    em_error_print(&err);
    em_world_destroy(*world);
    *world = NULL;
    em_frame_spec_free(frames);
    return err.exit_code;
}
