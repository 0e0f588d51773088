/* options: the command line's one declarative option table, in the manner of git's
 * parse-options. Each row names an option once: long and short name, kind, range or
 * choices, the field it sets, its help text, which commands take it, and whether it is a
 * render setting (applied over the scene's values) and a key of the scene's [render]
 * section. getopt parsing, --help (defaults included, read from the default request),
 * validation, `sweep --set` names and the [render] keys all come from the table. */
#ifndef EM_OPTIONS_TABLE_H
#define EM_OPTIONS_TABLE_H

#include <stdbool.h>
#include <stddef.h>

#include "emerald.h"

#define EM_MAX_SETTINGS 256

/* Which commands take an option. */
enum {
    EM_CMD_RENDER = 1 << 0,
    EM_CMD_PATH = 1 << 1,
    EM_CMD_SWEEP = 1 << 2,
    EM_CMD_INFO = 1 << 3,
};

typedef enum {
    EM_OPT_FLAG,    /* no value: sets a bool to true */
    EM_OPT_UNFLAG,  /* no value: sets a bool to false (--no-cull) */
    EM_OPT_STRING,  /* const char *, as given */
    EM_OPT_INT,     /* int within min..max */
    EM_OPT_FLOAT,   /* float within min..max */
    EM_OPT_ON_OFF,  /* bool */
    EM_OPT_CHOICE,  /* int: values[i] for the i-th word of choices (the index without values) */
    EM_OPT_SWITCH,  /* bool: values[i] != 0 for the i-th word of choices */
    EM_OPT_SIZE,    /* WxH: two ints, width then height */
    EM_OPT_COLOR,   /* R,G,B: three floats >= 0 */
    EM_OPT_CUSTOM,  /* parse() does it */
} em_option_kind;

/* Where an option's field lives. */
typedef enum {
    EM_IN_REQUEST,  /* em_request itself (offset from its start) */
    EM_IN_OPTIONS,  /* em_render_options: a setting, replayed over the scene's values */
} em_option_target;

struct em_request;
struct em_option;

typedef int (*em_option_parser)(const struct em_option *option, const char *name,
                                const char *value, void *field, struct em_request *request,
                                em_error *err);

typedef struct em_option {
    const char *name;        /* long name, without dashes */
    char short_name;         /* 0: none */
    em_option_kind kind;
    unsigned commands;       /* EM_CMD_* */
    em_option_target target;
    size_t offset;           /* of the field within its target */
    double min, max;         /* INT and FLOAT */
    const char *const *choices; /* CHOICE, SWITCH: NULL-terminated */
    const int *values;       /* CHOICE, SWITCH: what each word stores; NULL: its index */
    const char *value_name;  /* shown in the help: "N", "WxH"; NULL for flags */
    const char *section;     /* the help section it is listed under */
    const char *help;        /* lines separated by '\n' */
    bool show_default;       /* append "(default X)", X read from the default request */
    bool scene_key;          /* also a [render] key: the long name with '_' for '-' */
    em_option_parser parse;  /* CUSTOM */
    int parts;               /* values a [render] line gives (0: as the kind says) */
} em_option;

/* The values a [render] line of this key has: 3 for colours, parts, else 1. */
int em_option_parts(const em_option *option);

/* The table, terminated by a row with name NULL. */
extern const em_option em_options[];

/* The row of a long name ("ssao-samples"), or NULL. */
const em_option *em_option_find(const char *long_name);

/* Whether the option takes a value on the command line. */
bool em_option_takes_value(const em_option *option);

/* Sets the option's field from value (NULL for flags), naming `name` in messages (the
 * option "--ssao" or the scene key "ssao"). Settings go into options, the rest into the
 * request. Errors: err, exit status 2. */
int em_option_apply(const em_option *option, const char *name, const char *value,
                    struct em_request *request, em_render_options *options, em_error *err);

/* Prints the options of a command to stdout, by section, in table order. */
void em_options_print_help(unsigned command, const struct em_request *defaults);

/* The [render] keys, "ambient, attenuation, ..." (for messages). */
void em_options_scene_keys(char *out, size_t size);

#endif
