/* scene: the scene-file parser, loader and model-path resolver.
 *
 * Owns: turning scene text into an em_scene (the grammar of SCENE-FORMAT.md: the original
 * engine's sections plus emerald's [camera] and [render]), validating every value with a
 * "FILE:LINE:COL: message" error, reading scene files, resolving model paths, and freeing
 * all of it.
 *
 * Memory: every pointer in an em_scene belongs to it and is released by em_scene_free. A
 * failed em_scene_parse or em_scene_load frees whatever it had built and leaves the scene
 * zeroed, so a failure leaks nothing and a later em_scene_free is harmless.
 *
 * No global mutable state: all parsing state lives in a scene_parser on the stack. */
#include "scene.h"

#include "util.h"

#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* The projection near plane that applies when [camera] sets far but not near; far is
 * checked against it so that a lone `far 0.05` cannot slip through. */
#define DEFAULT_NEAR_PLANE 0.1f
/* Tokens quoted in messages are cut to this many bytes to keep messages readable. */
#define QUOTE_LIMIT 80
/* The column reported when no single token is at fault (a count of fields, say). */
#define LINE_START_COLUMN 1

#define MODEL_FIELDS "path rx ry rz x y z scale anim_id anim_start n_lights"

typedef enum {
    SECTION_NONE,
    SECTION_ANIMATIONS,
    SECTION_CAMERA_ANIMATION,
    SECTION_LIGHTS,
    SECTION_MODELS,
    SECTION_FLAT,
    SECTION_CAMERA,
    SECTION_RENDER,
} scene_section;

typedef struct {
    const char *text; /* NUL-terminated, '|' removed */
    int column;       /* 1-based byte column in the original line */
} scene_token;

/* The tokens of the current line. The buffers are reused from line to line. */
typedef struct {
    char *chars;
    size_t chars_capacity;
    scene_token *items;
    int count;
    int bar_column; /* column of the line's first '|', 0 when it has none */
} token_list;

/* A path id used on some line; checked once the whole file is read, because paths may
 * be defined further down. */
typedef struct {
    int path_id;
    int line;
    int column;
} path_reference;

typedef struct {
    const char *file_name; /* for messages */
    em_scene *scene;
    em_error *err;
    int line_number;
    scene_section section;
    token_list tokens;
    /* The model whose attached-light lines are still being read: lights_expected > 0
     * while its light_count is short of n_lights. */
    int lights_expected;
    int lights_instance;
    int lights_column; /* column of that model's n_lights token */
    path_reference *references;
    int reference_count;
    int far_line, far_column; /* where [camera] far was set, 0 when it was not */
} scene_parser;

typedef enum { ANY_VALUE, POSITIVE, NON_NEGATIVE } value_range;

/* ---- errors ---------------------------------------------------------------------- */

static int fail_at(scene_parser *parser, int line, int column, const char *format, ...)
    __attribute__((format(printf, 4, 5)));

static int fail_at(scene_parser *parser, int line, int column, const char *format, ...)
{
    /* em_error_set takes no va_list, so the message is formatted here first. */
    char message[sizeof parser->err->message];
    va_list args;
    va_start(args, format);
    vsnprintf(message, sizeof message, format, args);
    va_end(args);
    return em_error_set(parser->err, EM_EXIT_INPUT, parser->file_name, line, column, "%s",
                        message);
}

#define fail(parser, column, ...) fail_at((parser), (parser)->line_number, (column), __VA_ARGS__)

static int fail_out_of_memory(scene_parser *parser)
{
    return fail(parser, LINE_START_COLUMN, "out of memory while reading the scene");
}

/* ---- small helpers --------------------------------------------------------------- */


static bool is_blank(char c)
{
    return c == ' ' || c == '\t';
}

/* ---- tokenizer ------------------------------------------------------------------- */

static int add_token(scene_parser *parser, const char *text, int column)
{
    token_list *list = &parser->tokens;
    scene_token *grown = em_array_grow(list->items, list->count, sizeof *grown);
    if (!grown)
        return fail_out_of_memory(parser);
    list->items = grown;
    list->items[list->count++] = (scene_token){text, column};
    return 0;
}

/* Splits one line at spaces and tabs. Every '|' is deleted first, as the original engine
 * did, so a '|' never separates tokens ("1|2" is the token "12"); it only decorates. */
static int tokenize_line(scene_parser *parser, const char *line, size_t length)
{
    token_list *list = &parser->tokens;
    /* Token bytes plus one NUL per token never exceed the line length plus one, so the
     * buffer is sized once and token pointers into it stay valid. */
    if (list->chars_capacity < length + 1) {
        char *grown = realloc(list->chars, length + 1);
        if (!grown)
            return fail_out_of_memory(parser);
        list->chars = grown;
        list->chars_capacity = length + 1;
    }
    list->count = 0;
    list->bar_column = 0;
    size_t used = 0;
    bool in_token = false;
    for (size_t i = 0; i < length; i++) {
        char c = line[i];
        int column = (int)i + 1;
        if (c == '|') {
            if (!list->bar_column)
                list->bar_column = column;
        } else if (is_blank(c)) {
            if (in_token)
                list->chars[used++] = '\0';
            in_token = false;
        } else if (c == '\0') {
            return fail(parser, column, "unexpected NUL byte (expected text)");
        } else {
            if (!in_token && add_token(parser, list->chars + used, column) != 0)
                return -1;
            in_token = true;
            list->chars[used++] = c;
        }
    }
    if (in_token)
        list->chars[used] = '\0';
    return 0;
}

/* ---- numbers --------------------------------------------------------------------- */

/* The whole token must be a number: strtof stopping early means trailing junk. */
static int parse_float(scene_parser *parser, const scene_token *token, float *value)
{
    const char *text = token->text;
    char *end = NULL;
    float parsed = strtof(text, &end);
    /* strtof skips leading white space; a token starting with, say, '\v' is no number. */
    if (end == text || *end != '\0' || isspace((unsigned char)text[0]))
        return fail(parser, token->column, "expected a number, found \"%.*s\"", QUOTE_LIMIT,
                    text);
    if (!isfinite(parsed))
        return fail(parser, token->column,
                    "not a finite number: \"%.*s\" (expected a finite number; nan, inf and "
                    "values beyond the float range are not allowed)",
                    QUOTE_LIMIT, text);
    *value = parsed;
    return 0;
}

/* Integers may be written as integral numbers ("2" or "2.0"); "1.5" is rejected. */
static int parse_integer(scene_parser *parser, const scene_token *token, const char *name,
                         int *value)
{
    const char *text = token->text;
    char *end = NULL;
    double parsed = strtod(text, &end);
    if (end == text || *end != '\0' || isspace((unsigned char)text[0]) || !isfinite(parsed) ||
        parsed != floor(parsed) || parsed < INT_MIN || parsed > INT_MAX)
        return fail(parser, token->column, "expected an integer for %s, found \"%.*s\"", name,
                    QUOTE_LIMIT, text);
    *value = (int)parsed;
    return 0;
}

static int parse_ranged_float(scene_parser *parser, const scene_token *token,
                              value_range range, const char *name, float *value)
{
    if (parse_float(parser, token, value) != 0)
        return -1;
    if (range == POSITIVE && !(*value > 0))
        return fail(parser, token->column, "%s must be > 0, found %g", name, (double)*value);
    if (range == NON_NEGATIVE && !(*value >= 0))
        return fail(parser, token->column, "%s must be >= 0, found %g", name, (double)*value);
    return 0;
}

static int parse_floats(scene_parser *parser, const scene_token *tokens, int count,
                        value_range range, const char *name, float *values)
{
    for (int i = 0; i < count; i++)
        if (parse_ranged_float(parser, &tokens[i], range, name, &values[i]) != 0)
            return -1;
    return 0;
}

static int expect_field_count(scene_parser *parser, int expected, const char *field_names)
{
    const token_list *list = &parser->tokens;
    if (list->count == expected)
        return 0;
    /* Too many: point at the first extra token. Too few: no token is at fault. */
    int column = list->count > expected ? list->items[expected].column : LINE_START_COLUMN;
    return fail(parser, column, "expected %d fields (%s), found %d", expected, field_names,
                list->count);
}

/* Reads an animation id; ids >= 0 are remembered and checked after the whole file. */
static int parse_path_id(scene_parser *parser, const scene_token *token, const char *name,
                         int *path_id)
{
    if (parse_integer(parser, token, name, path_id) != 0)
        return -1;
    if (*path_id < -1)
        return fail(parser, token->column,
                    "expected an animation id >= 0, or -1 for none, for %s, found %d", name,
                    *path_id);
    if (*path_id == -1)
        return 0;
    path_reference *grown = em_array_grow(parser->references, parser->reference_count, sizeof *grown);
    if (!grown)
        return fail_out_of_memory(parser);
    parser->references = grown;
    parser->references[parser->reference_count++] =
        (path_reference){*path_id, parser->line_number, token->column};
    return 0;
}

/* ---- [animations] ---------------------------------------------------------------- */

static int append_path(scene_parser *parser, float (*points)[3], int point_count,
                       float period)
{
    em_scene *scene = parser->scene;
    em_path *grown = em_array_grow(scene->paths, scene->path_count,
                                sizeof *grown);
    if (!grown)
        return fail_out_of_memory(parser);
    scene->paths = grown;
    scene->paths[scene->path_count++] =
        (em_path){.points = points, .point_count = point_count, .period = period,
                  .line = parser->line_number};
    return 0;
}

/* `x1 y1 z1 ... xN yN zN period`: N >= 4 points; the path's id is its index. */
static int handle_animation_line(scene_parser *parser)
{
    const scene_token *tokens = parser->tokens.items;
    int count = parser->tokens.count;
    if ((count - 1) % 3 != 0)
        return fail(parser, LINE_START_COLUMN,
                    "expected 3N+1 numbers (x y z of N >= 4 points, then the period), "
                    "found %d",
                    count);
    int point_count = (count - 1) / 3;
    if (point_count < 4)
        return fail(parser, LINE_START_COLUMN,
                    "a path needs at least 4 points (x y z each, then the period), found %d",
                    point_count);
    float (*points)[3] = malloc(sizeof *points * (size_t)point_count);
    if (!points)
        return fail_out_of_memory(parser);
    float period = 0;
    int status = 0;
    for (int i = 0; i < point_count && status == 0; i++)
        status = parse_floats(parser, &tokens[3 * i], 3, ANY_VALUE, "a coordinate", points[i]);
    if (status == 0)
        status = parse_ranged_float(parser, &tokens[count - 1], POSITIVE, "period", &period);
    if (status == 0)
        status = append_path(parser, points, point_count, period);
    if (status != 0)
        free(points);
    return status;
}

/* ---- [camera_animation] ---------------------------------------------------------- */

/* `move_id move_start look_id look_start`; only one such line in the whole file. */
static int handle_camera_animation_line(scene_parser *parser)
{
    em_camera_anim *animation = &parser->scene->camera_anim;
    if (animation->present)
        return fail(parser, LINE_START_COLUMN,
                    "a second [camera_animation] line; only one is allowed (the first is at "
                    "line %d)",
                    animation->line);
    if (expect_field_count(parser, 4, "move_id move_start look_id look_start") != 0)
        return -1;
    const scene_token *tokens = parser->tokens.items;
    em_camera_anim parsed = {.present = true, .line = parser->line_number};
    if (parse_path_id(parser, &tokens[0], "move_id", &parsed.move_path) != 0 ||
        parse_float(parser, &tokens[1], &parsed.move_start) != 0 ||
        parse_path_id(parser, &tokens[2], "look_id", &parsed.look_path) != 0 ||
        parse_float(parser, &tokens[3], &parsed.look_start) != 0)
        return -1;
    *animation = parsed;
    return 0;
}

/* ---- [lights] and attached lights ------------------------------------------------ */

static int parse_light(scene_parser *parser, const char *field_names, em_light_def *light)
{
    if (expect_field_count(parser, 6, field_names) != 0)
        return -1;
    const scene_token *tokens = parser->tokens.items;
    light->line = parser->line_number;
    if (parse_floats(parser, tokens, 3, ANY_VALUE, "a position", light->position) != 0)
        return -1;
    /* Colours are linear and unbounded, as in the original. */
    return parse_floats(parser, tokens + 3, 3, ANY_VALUE, "a colour", light->color);
}

/* `x y z r g b`: a free point light in world space. */
static int handle_light_line(scene_parser *parser)
{
    em_light_def light;
    if (parse_light(parser, "x y z r g b", &light) != 0)
        return -1;
    em_scene *scene = parser->scene;
    em_light_def *grown = em_array_grow(scene->lights, scene->light_count, sizeof *grown);
    if (!grown)
        return fail_out_of_memory(parser);
    scene->lights = grown;
    scene->lights[scene->light_count++] = light;
    return 0;
}

/* `ox oy oz r g b`: one of the n_lights lines after a model line, whatever the section. */
static int handle_attached_light_line(scene_parser *parser)
{
    em_light_def light;
    if (parse_light(parser, "ox oy oz r g b of an attached light", &light) != 0)
        return -1;
    em_instance_def *instance = &parser->scene->instances[parser->lights_instance];
    em_light_def *grown = em_array_grow(instance->lights, instance->light_count, sizeof *grown);
    if (!grown)
        return fail_out_of_memory(parser);
    instance->lights = grown;
    instance->lights[instance->light_count++] = light;
    if (instance->light_count == parser->lights_expected)
        parser->lights_expected = 0;
    return 0;
}

/* Reported at the model's line: its n_lights promised more lines than came. */
static int fail_missing_lights(scene_parser *parser, const char *interruption)
{
    const em_instance_def *instance = &parser->scene->instances[parser->lights_instance];
    return fail_at(parser, instance->line, parser->lights_column,
                   "model announces %d attached light lines (n_lights) but only %d follow "
                   "before %s",
                   parser->lights_expected, instance->light_count, interruption);
}

/* ---- [models] and [flat] --------------------------------------------------------- */

/* A later engine put `abs` or `rel` after the path: `abs` changes nothing, so it is
 * dropped here; `rel` needs terrain, which emerald does not have. */
static int remove_height_mode_word(scene_parser *parser)
{
    token_list *list = &parser->tokens;
    if (list->count < 2)
        return 0;
    const scene_token *word = &list->items[1];
    if (strcmp(word->text, "rel") == 0)
        return fail(parser, word->column, "unsupported: rel (terrain-relative height); "
                                          "expected abs or no word after the path");
    if (strcmp(word->text, "abs") == 0) {
        memmove(&list->items[1], &list->items[2],
                sizeof *list->items * (size_t)(list->count - 2));
        list->count--;
    }
    return 0;
}

static int parse_instance_numbers(scene_parser *parser, em_instance_def *instance,
                                  int *light_count)
{
    const scene_token *tokens = parser->tokens.items;
    if (parse_floats(parser, &tokens[1], 3, ANY_VALUE, "a rotation", instance->rotation) ||
        parse_floats(parser, &tokens[4], 3, ANY_VALUE, "a position", instance->position) ||
        parse_ranged_float(parser, &tokens[7], POSITIVE, "scale", &instance->scale) ||
        parse_path_id(parser, &tokens[8], "anim_id", &instance->anim_id) ||
        parse_float(parser, &tokens[9], &instance->anim_start) ||
        parse_integer(parser, &tokens[10], "n_lights", light_count))
        return -1;
    if (*light_count < 0)
        return fail(parser, tokens[10].column,
                    "expected a non-negative integer for n_lights, found %d", *light_count);
    return 0;
}

static int append_instance(scene_parser *parser, const em_instance_def *instance)
{
    em_scene *scene = parser->scene;
    em_instance_def *grown = em_array_grow(scene->instances, scene->instance_count, sizeof *grown);
    if (!grown)
        return fail_out_of_memory(parser);
    scene->instances = grown;
    scene->instances[scene->instance_count++] = *instance;
    return 0;
}

/* `path [abs] rx ry rz x y z scale anim_id anim_start n_lights`, then n_lights lines of
 * attached lights. */
static int handle_instance_line(scene_parser *parser, bool flat)
{
    if (remove_height_mode_word(parser) != 0 ||
        expect_field_count(parser, 11, MODEL_FIELDS " (with an optional abs after the path)"))
        return -1;
    const scene_token *path = &parser->tokens.items[0];
    em_instance_def instance = {
        .flat = flat, .line = parser->line_number, .path_column = path->column};
    int light_count = 0;
    if (parse_instance_numbers(parser, &instance, &light_count) != 0)
        return -1;
    instance.model_path = strdup(path->text);
    if (!instance.model_path)
        return fail_out_of_memory(parser);
    if (append_instance(parser, &instance) != 0) {
        free(instance.model_path);
        return -1;
    }
    if (light_count > 0) {
        parser->lights_expected = light_count;
        parser->lights_instance = parser->scene->instance_count - 1;
        parser->lights_column = parser->tokens.items[10].column;
    }
    return 0;
}

static int handle_model_line(scene_parser *parser)
{
    return handle_instance_line(parser, false);
}

static int handle_flat_line(scene_parser *parser)
{
    return handle_instance_line(parser, true);
}

/* ---- [camera] and [render]: `key values...` lines -------------------------------- */

typedef int (*setting_handler)(scene_parser *parser, const scene_token *values);

typedef struct {
    const char *key;
    int value_count;
    const char *usage; /* for the field-count message */
    setting_handler apply;
} setting_spec;

static int set_fov(scene_parser *parser, const scene_token *values)
{
    em_camera_def *camera = &parser->scene->camera;
    if (parse_float(parser, &values[0], &camera->fov_degrees) != 0)
        return -1;
    if (!(camera->fov_degrees > 0 && camera->fov_degrees < 180))
        return fail(parser, values[0].column,
                    "fov must be between 0 and 180 degrees (exclusive), found %g",
                    (double)camera->fov_degrees);
    camera->has_fov = true;
    return 0;
}

static int set_near(scene_parser *parser, const scene_token *values)
{
    em_camera_def *camera = &parser->scene->camera;
    camera->has_near = true;
    return parse_ranged_float(parser, &values[0], POSITIVE, "near", &camera->near_plane);
}

/* far > near is checked after the whole file: near may come later. */
static int set_far(scene_parser *parser, const scene_token *values)
{
    em_camera_def *camera = &parser->scene->camera;
    camera->has_far = true;
    parser->far_line = parser->line_number;
    parser->far_column = values[0].column;
    return parse_float(parser, &values[0], &camera->far_plane);
}

static int set_camera_position(scene_parser *parser, const scene_token *values)
{
    em_camera_def *camera = &parser->scene->camera;
    camera->has_position = true;
    return parse_floats(parser, values, 3, ANY_VALUE, "position", camera->position);
}

static int set_look_at(scene_parser *parser, const scene_token *values)
{
    em_camera_def *camera = &parser->scene->camera;
    camera->has_look_at = true;
    return parse_floats(parser, values, 3, ANY_VALUE, "look_at", camera->look_at);
}

static const setting_spec camera_settings[] = {
    {"fov", 1, "fov DEGREES", set_fov},
    {"near", 1, "near N", set_near},
    {"far", 1, "far F", set_far},
    {"position", 3, "position x y z", set_camera_position},
    {"look_at", 3, "look_at x y z", set_look_at},
};

/* A later line with the same key replaces the earlier value. */
static int handle_setting_line(scene_parser *parser, const setting_spec *specs, int spec_count,
                               const char *section_name, const char *key_list)
{
    const scene_token *key = &parser->tokens.items[0];
    for (int i = 0; i < spec_count; i++) {
        if (strcmp(specs[i].key, key->text) != 0)
            continue;
        if (expect_field_count(parser, specs[i].value_count + 1, specs[i].usage) != 0)
            return -1;
        return specs[i].apply(parser, key + 1);
    }
    return fail(parser, key->column, "unknown [%s] key \"%.*s\" (expected %s)", section_name,
                QUOTE_LIMIT, key->text, key_list);
}

static int handle_camera_line(scene_parser *parser)
{
    return handle_setting_line(parser, camera_settings,
                               (int)(sizeof camera_settings / sizeof camera_settings[0]),
                               "camera", "fov, near, far, position or look_at");
}

/* [render] lines are kept as they are: their keys and values belong to the command
 * line's option table (cli/options.c), which checks them with the scene's positions. */
static int handle_render_line(scene_parser *parser)
{
    const token_list *tokens = &parser->tokens;
    const scene_token *key = &tokens->items[0];
    if (tokens->count < 2)
        return fail(parser, key->column, "[render] %.*s: no value (expected `key values...`)",
                    QUOTE_LIMIT, key->text);
    if (tokens->count - 1 > EM_MAX_RENDER_VALUES)
        return fail(parser, tokens->items[EM_MAX_RENDER_VALUES + 1].column,
                    "[render] %.*s: more than %d values", QUOTE_LIMIT, key->text,
                    EM_MAX_RENDER_VALUES);
    em_scene *scene = parser->scene;
    em_render_entry *grown = em_array_grow(scene->render_entries, scene->render_entry_count,
                                           sizeof *grown);
    if (!grown)
        return fail_out_of_memory(parser);
    scene->render_entries = grown;
    em_render_entry *entry = &grown[scene->render_entry_count];
    memset(entry, 0, sizeof *entry);
    size_t length = 0;
    for (int i = 1; i < tokens->count; i++)
        length += strlen(tokens->items[i].text) + 1;
    entry->key = strdup(key->text);
    entry->value = malloc(length);
    if (!entry->key || !entry->value) {
        free(entry->key);
        free(entry->value);
        return fail_out_of_memory(parser);
    }
    entry->value[0] = '\0';
    for (int i = 1; i < tokens->count; i++) {
        if (i > 1)
            strcat(entry->value, ",");
        strcat(entry->value, tokens->items[i].text);
        entry->value_columns[i - 1] = tokens->items[i].column;
    }
    entry->value_count = tokens->count - 1;
    entry->line = parser->line_number;
    entry->key_column = key->column;
    scene->render_entry_count++;
    return 0;
}

/* ---- sections and lines ---------------------------------------------------------- */

typedef int (*line_handler)(scene_parser *parser);

static const line_handler section_handlers[] = {
    [SECTION_NONE] = NULL,
    [SECTION_ANIMATIONS] = handle_animation_line,
    [SECTION_CAMERA_ANIMATION] = handle_camera_animation_line,
    [SECTION_LIGHTS] = handle_light_line,
    [SECTION_MODELS] = handle_model_line,
    [SECTION_FLAT] = handle_flat_line,
    [SECTION_CAMERA] = handle_camera_line,
    [SECTION_RENDER] = handle_render_line,
};

static const struct {
    const char *name;
    scene_section section;
} known_sections[] = {
    {"animations", SECTION_ANIMATIONS}, {"camera_animation", SECTION_CAMERA_ANIMATION},
    {"lights", SECTION_LIGHTS},         {"models", SECTION_MODELS},
    {"flat", SECTION_FLAT},             {"camera", SECTION_CAMERA},
    {"render", SECTION_RENDER},
};

static bool name_is(const char *name, size_t length, const char *wanted)
{
    return strlen(wanted) == length && memcmp(name, wanted, length) == 0;
}

static int select_section(scene_parser *parser, const scene_token *header, const char *name,
                          size_t length)
{
    for (size_t i = 0; i < sizeof known_sections / sizeof known_sections[0]; i++) {
        if (name_is(name, length, known_sections[i].name)) {
            parser->section = known_sections[i].section;
            return 0;
        }
    }
    if (name_is(name, length, "terrain"))
        return fail(parser, header->column, "unsupported section [terrain] (heightmap terrain)");
    return fail(parser, header->column,
                "unknown section [%.*s] (expected animations, camera_animation, lights, "
                "models, flat, camera or render)",
                (int)(length < QUOTE_LIMIT ? length : QUOTE_LIMIT), name);
}

/* `[name]` alone on its line. */
static int handle_section_header(scene_parser *parser)
{
    if (parser->lights_expected > 0) {
        char interruption[64];
        snprintf(interruption, sizeof interruption, "the section header at line %d",
                 parser->line_number);
        return fail_missing_lights(parser, interruption);
    }
    const token_list *list = &parser->tokens;
    const scene_token *header = &list->items[0];
    size_t length = strlen(header->text);
    if (length < 2 || header->text[length - 1] != ']')
        return fail(parser, header->column,
                    "expected a section header like [models], found \"%.*s\"", QUOTE_LIMIT,
                    header->text);
    if (list->count > 1)
        return fail(parser, list->items[1].column,
                    "expected nothing after the section header %.*s, found \"%.*s\"",
                    QUOTE_LIMIT, header->text, QUOTE_LIMIT, list->items[1].text);
    return select_section(parser, header, header->text + 1, length - 2);
}

static int handle_data_line(scene_parser *parser)
{
    if (parser->lights_expected > 0)
        return handle_attached_light_line(parser);
    if (parser->section == SECTION_NONE)
        return fail(parser, parser->tokens.items[0].column,
                    "data line before any section (expected a section header like [models] "
                    "first)");
    return section_handlers[parser->section](parser);
}

static int handle_line(scene_parser *parser, const char *line, size_t length)
{
    if (tokenize_line(parser, line, length) != 0)
        return -1;
    const token_list *list = &parser->tokens;
    if (list->count == 0) {
        /* Blank lines are fine; a line of nothing but '|' is most likely a mangled one. */
        if (list->bar_column)
            return fail(parser, list->bar_column,
                        "line of only '|' characters (expected data, a comment or nothing)");
        return 0;
    }
    char first = list->items[0].text[0];
    if (first == '#')
        return 0;
    if (first == '[')
        return handle_section_header(parser);
    return handle_data_line(parser);
}

static int parse_lines(scene_parser *parser, const char *text, size_t length)
{
    size_t start = 0;
    /* Windows editors may start the file with a UTF-8 byte-order mark. */
    if (length >= 3 && memcmp(text, "\xEF\xBB\xBF", 3) == 0)
        start = 3;
    while (start < length) {
        const char *line = text + start;
        const char *newline = memchr(line, '\n', length - start);
        size_t line_length = newline ? (size_t)(newline - line) : length - start;
        start += line_length + 1;
        parser->line_number++;
        if (line_length > 0 && line[line_length - 1] == '\r')
            line_length--;
        if (line_length > INT_MAX)
            return fail(parser, LINE_START_COLUMN, "line too long");
        if (handle_line(parser, line, line_length) != 0)
            return -1;
    }
    return 0;
}

/* ---- checks that need the whole file --------------------------------------------- */

static int check_path_references(scene_parser *parser)
{
    int path_count = parser->scene->path_count;
    for (int i = 0; i < parser->reference_count; i++) {
        const path_reference *reference = &parser->references[i];
        if (reference->path_id < path_count)
            continue;
        if (path_count == 0)
            return fail_at(parser, reference->line, reference->column,
                           "animation id %d does not exist (the file defines no paths in "
                           "[animations])",
                           reference->path_id);
        return fail_at(parser, reference->line, reference->column,
                       "animation id %d does not exist (expected an id from 0 to %d: the "
                       "file defines %d path%s)",
                       reference->path_id, path_count - 1, path_count,
                       path_count == 1 ? "" : "s");
    }
    return 0;
}

static int check_far_plane(scene_parser *parser)
{
    const em_camera_def *camera = &parser->scene->camera;
    if (!camera->has_far)
        return 0;
    float near_plane = camera->has_near ? camera->near_plane : DEFAULT_NEAR_PLANE;
    if (camera->far_plane > near_plane)
        return 0;
    return fail_at(parser, parser->far_line, parser->far_column,
                   "far must be greater than near (%g%s), found %g", (double)near_plane,
                   camera->has_near ? "" : ", the default", (double)camera->far_plane);
}

static int finish_scene(scene_parser *parser)
{
    if (parser->lights_expected > 0)
        return fail_missing_lights(parser, "the end of the file");
    if (check_path_references(parser) != 0)
        return -1;
    return check_far_plane(parser);
}

/* ---- public API: parse, load, free ----------------------------------------------- */

/* The directory part of file_name: "." when it has none, "/" for a file in the root. */
static char *folder_of(const char *file_name)
{
    const char *slash = strrchr(file_name, '/');
    if (!slash)
        return strdup(".");
    size_t length = (size_t)(slash - file_name);
    while (length > 1 && file_name[length - 1] == '/')
        length--;
    if (length == 0)
        return strdup("/");
    return strndup(file_name, length);
}

static void free_parser(scene_parser *parser)
{
    free(parser->tokens.chars);
    free(parser->tokens.items);
    free(parser->references);
}

int em_scene_parse(const char *text, size_t length, const char *file_name, em_scene *scene,
                   em_error *err)
{
    memset(scene, 0, sizeof *scene);
    if (!file_name)
        file_name = "(scene)";
    if (!text)
        length = 0;
    scene_parser parser = {.file_name = file_name, .scene = scene, .err = err};
    scene->file_path = strdup(file_name);
    scene->folder = folder_of(file_name);
    int status = scene->file_path && scene->folder ? 0 : fail_out_of_memory(&parser);
    if (status == 0)
        status = parse_lines(&parser, text, length);
    if (status == 0)
        status = finish_scene(&parser);
    free_parser(&parser);
    if (status != 0)
        em_scene_free(scene);
    return status;
}

/* Reads all of a file, also one that cannot seek (a pipe). Returns 0 or an errno value. */
static int read_whole_file(const char *file_name, char **text, size_t *length)
{
    FILE *file = fopen(file_name, "rb");
    if (!file)
        return errno;
    size_t capacity = 0, used = 0;
    char *buffer = NULL;
    int error = 0;
    for (;;) {
        if (used == capacity) {
            size_t new_capacity = capacity ? capacity * 2 : 4096;
            char *grown = new_capacity > capacity ? realloc(buffer, new_capacity) : NULL;
            if (!grown) {
                error = ENOMEM;
                break;
            }
            buffer = grown;
            capacity = new_capacity;
        }
        size_t got = fread(buffer + used, 1, capacity - used, file);
        used += got;
        if (got == 0) {
            error = ferror(file) ? (errno ? errno : EIO) : 0;
            break;
        }
    }
    fclose(file);
    if (error) {
        free(buffer);
        return error;
    }
    *text = buffer;
    *length = used;
    return 0;
}

int em_scene_load(const char *file_name, em_scene *scene, em_error *err)
{
    memset(scene, 0, sizeof *scene);
    if (!file_name)
        return em_error_set(err, EM_EXIT_INPUT, NULL, 0, 0, "no scene file given");
    char *text = NULL;
    size_t length = 0;
    int error = read_whole_file(file_name, &text, &length);
    if (error)
        return em_error_set(err, EM_EXIT_INPUT, file_name, 0, 0, "cannot read: %s",
                            strerror(error));
    int status = em_scene_parse(text, length, file_name, scene, err);
    free(text);
    return status;
}

void em_scene_free(em_scene *scene)
{
    if (!scene)
        return;
    for (int i = 0; i < scene->path_count; i++)
        free(scene->paths[i].points);
    free(scene->paths);
    free(scene->lights);
    for (int i = 0; i < scene->instance_count; i++) {
        free(scene->instances[i].model_path);
        free(scene->instances[i].resolved_path);
        free(scene->instances[i].lights);
    }
    free(scene->instances);
    for (int i = 0; i < scene->render_entry_count; i++) {
        free(scene->render_entries[i].key);
        free(scene->render_entries[i].value);
    }
    free(scene->render_entries);
    free(scene->file_path);
    free(scene->folder);
    memset(scene, 0, sizeof *scene);
}

/* ---- model path resolution ------------------------------------------------------- */

/* One place a model file may be, and what that place is, for the not-found message. */
typedef struct {
    char *path;
    const char *place;
} path_candidate;

static char *join_path(const char *folder, const char *path)
{
    /* "." adds nothing, and keeps the scene-folder and current-folder candidates equal
     * when the scene lies in the current folder. */
    if (strcmp(folder, ".") == 0)
        return strdup(path);
    size_t folder_length = strlen(folder);
    bool has_slash = folder_length > 0 && folder[folder_length - 1] == '/';
    size_t size = folder_length + 1 + strlen(path) + 1;
    char *joined = malloc(size);
    if (joined)
        snprintf(joined, size, "%s%s%s", folder, has_slash ? "" : "/", path);
    return joined;
}

/* Adds a candidate unless the same path is already listed. Takes ownership of path. */
static int add_candidate(path_candidate *candidates, int *count, char *path, const char *place)
{
    if (!path)
        return -1;
    for (int i = 0; i < *count; i++) {
        if (strcmp(candidates[i].path, path) == 0) {
            free(path);
            return 0;
        }
    }
    candidates[(*count)++] = (path_candidate){path, place};
    return 0;
}

/* The search order of SCENE-FORMAT.md: scene folder, current folder, asset roots. */
static int list_candidates(const em_scene *scene, const char *path,
                           const char *const *asset_roots, int root_count,
                           path_candidate *candidates, int *count)
{
    if (path[0] == '/')
        return add_candidate(candidates, count, strdup(path), "absolute");
    const char *folder = scene->folder ? scene->folder : ".";
    if (add_candidate(candidates, count, join_path(folder, path), "scene folder") != 0 ||
        add_candidate(candidates, count, strdup(path), "current folder") != 0)
        return -1;
    for (int i = 0; i < root_count; i++)
        if (asset_roots[i] &&
            add_candidate(candidates, count, join_path(asset_roots[i], path), "asset root"))
            return -1;
    return 0;
}

static bool is_readable_file(const char *path)
{
    struct stat info;
    return stat(path, &info) == 0 && S_ISREG(info.st_mode) && access(path, R_OK) == 0;
}

static int fail_not_found(const em_scene *scene, const em_instance_def *instance,
                          const path_candidate *candidates, int count, em_error *err)
{
    char tried[768] = "";
    size_t used = 0;
    for (int i = 0; i < count && used < sizeof tried; i++) {
        int written = snprintf(tried + used, sizeof tried - used, "%s\"%s\" (%s)",
                               i ? ", " : "", candidates[i].path, candidates[i].place);
        if (written < 0)
            break;
        used += (size_t)written;
    }
    int column = instance->path_column > 0 ? instance->path_column : LINE_START_COLUMN;
    return em_error_set(err, EM_EXIT_INPUT, scene->file_path, instance->line, column,
                        "model file \"%s\" not found (expected a readable file); tried %s",
                        instance->model_path, tried);
}

/* Scenes made on Windows write model paths with backslashes. */
static char *portable_path(const char *path)
{
    char *converted = strdup(path);
    if (converted)
        em_portable_path(converted);
    return converted;
}

static int resolve_instance(const em_scene *scene, em_instance_def *instance,
                            const char *const *asset_roots, int root_count, em_error *err)
{
    char *path = portable_path(instance->model_path);
    path_candidate *candidates = calloc((size_t)root_count + 2, sizeof *candidates);
    int count = 0, status = -1;
    if (!path || !candidates ||
        list_candidates(scene, path, asset_roots, root_count, candidates, &count) != 0) {
        status = em_error_set(err, EM_EXIT_INPUT, scene->file_path, instance->line, 0,
                              "out of memory while resolving \"%s\"", instance->model_path);
    } else {
        for (int i = 0; i < count && status != 0; i++) {
            if (!is_readable_file(candidates[i].path))
                continue;
            free(instance->resolved_path);
            instance->resolved_path = candidates[i].path;
            candidates[i].path = NULL;
            status = 0;
        }
        if (status != 0)
            status = fail_not_found(scene, instance, candidates, count, err);
    }
    for (int i = 0; i < count; i++)
        free(candidates[i].path);
    free(candidates);
    free(path);
    return status;
}

int em_scene_resolve_paths(em_scene *scene, const char *const *asset_roots, int root_count,
                           em_error *err)
{
    if (!asset_roots || root_count < 0)
        root_count = 0;
    for (int i = 0; i < scene->instance_count; i++)
        if (resolve_instance(scene, &scene->instances[i], asset_roots, root_count, err) != 0)
            return -1;
    return 0;
}
