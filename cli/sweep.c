/* sweep: `emerald sweep SCENE --set NAME=V1,V2 ...`: renders the cartesian product of
 * the values of render options in one process (one GL context; a pipeline per
 * configuration), times each configuration's frames on the CPU clock and prints one CSV
 * row per configuration: median, min and max ms per frame and per pass. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "args.h"
#include "commands.h"
#include "context.h"
#include "output_file.h"
#include "render.h"

#define MAX_SETS 8
#define MAX_VALUES 64
#define MAX_ARGS 256

static const char SWEEP_HELP[] =
    "Usage: emerald sweep SCENE|MODEL --set NAME=V1,V2,... [--set ...] [options]\n"
    "\n"
    "Renders every combination of the values of the render options named by --set\n"
    "(any option of 'emerald render' that takes a value, without its dashes: size,\n"
    "ssao, ssao-samples, ssao-radius, mode, lights, light-cutoff, ...), in one process,\n"
    "writing no image, and prints one CSV row per combination: the option values, the\n"
    "frame count, then the median, min and max milliseconds per frame and per pass.\n"
    "Passes are timed on the CPU clock with a finish after each (--timings-sync).\n"
    "\n"
    "      --set NAME=V1,V2    the values of one option (repeatable, up to 8); values\n"
    "                          that hold commas are split at ';' instead:\n"
    "                          --set 'background=0,0,0;1,1,1'\n"
    "  -f, --frames SPEC       the frames of each combination (default 0)\n"
    "      --repeat N          times each combination's frames are timed (default 3)\n"
    "      --warmup N          untimed renders of its first frame before (default 1)\n"
    "      --csv FILE          write the table to FILE instead of standard output\n"
    "                          (folders created; renamed into place when complete)\n"
    "  -h, --help              show this help\n"
    "Any other option is passed to every render unchanged.\n"
    "\n"
    "Exit status: 0 done, 2 usage error, 3 bad scene/model, 4 cannot write, 5 no context.\n";

typedef struct {
    char name[64];
    char *values[MAX_VALUES];
    int value_count;
    char *storage;
} sweep_set;

typedef struct {
    const char *scene;
    sweep_set sets[MAX_SETS];
    int set_count;
    const char *passthrough[MAX_ARGS];
    int passthrough_count;
    int repeat, warmup;
    const char *csv_path;
    long combinations;
} sweep_request;

/* ---------------------------------------------------------------- arguments */

static int parse_set(const char *text, sweep_request *s)
{
    const char *equals = strchr(text, '=');
    if (!equals || equals == text || !equals[1] || equals - text >= 60)
        return em_usage_error("sweep", "--set %s: expected NAME=V1,V2,...", text);
    if (s->set_count == MAX_SETS)
        return em_usage_error("sweep", "at most %d --set options", MAX_SETS);
    sweep_set *set = &s->sets[s->set_count++];
    snprintf(set->name, sizeof set->name, "%.*s", (int)(equals - text), text);
    set->storage = strdup(equals + 1);
    if (!set->storage)
        return em_usage_error("sweep", "out of memory");
    /* values that hold commas themselves (background=0,0,0;1,1,1) are split at ';' */
    const char *separator = strchr(set->storage, ';') ? ";" : ",";
    for (char *value = strtok(set->storage, separator); value; value = strtok(NULL, separator)) {
        if (set->value_count == MAX_VALUES)
            return em_usage_error("sweep", "--set %s: at most %d values", set->name, MAX_VALUES);
        set->values[set->value_count++] = value;
    }
    return set->value_count ? 0 : em_usage_error("sweep", "--set %s: no values", text);
}

static int take_value(int argc, char **argv, int *i, const char **value)
{
    if (*i + 1 >= argc)
        return em_usage_error("sweep", "option %s needs a value", argv[*i]);
    *value = argv[++*i];
    return 0;
}

static int parse_option(int argc, char **argv, int *i, sweep_request *s)
{
    const char *arg = argv[*i], *value = NULL;
    if (strcmp(arg, "--set") == 0)
        return take_value(argc, argv, i, &value) || parse_set(value, s) ? EM_EXIT_USAGE : 0;
    if (strcmp(arg, "--repeat") == 0 || strcmp(arg, "--warmup") == 0) {
        bool repeat = arg[2] == 'r';
        if (take_value(argc, argv, i, &value) ||
            em_arg_int(arg, value, repeat ? 1 : 0, 10000, repeat ? &s->repeat : &s->warmup))
            return EM_EXIT_USAGE;
        return 0;
    }
    if (strcmp(arg, "--csv") == 0)
        return take_value(argc, argv, i, &s->csv_path) ? EM_EXIT_USAGE : 0;
    if (s->passthrough_count >= MAX_ARGS - 64)
        return em_usage_error("sweep", "too many options");
    s->passthrough[s->passthrough_count++] = arg;
    return 0;
}

/* Returns -1 to go on, or an exit status. */
static int parse_sweep_arguments(int argc, char **argv, sweep_request *s)
{
    memset(s, 0, sizeof *s);
    s->repeat = 3;
    s->warmup = 1;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "-h") == 0 || strcmp(argv[i], "--help") == 0) {
            fputs(SWEEP_HELP, stdout);
            return 0;
        }
        if (argv[i][0] != '-' || !argv[i][1]) {
            if (s->scene)
                return em_usage_error("sweep", "unexpected argument \"%s\"", argv[i]);
            s->scene = argv[i];
            continue;
        }
        int status = parse_option(argc, argv, &i, s);
        if (status)
            return status;
        /* an option of render that takes a value carries it along */
        if (s->passthrough_count && s->passthrough[s->passthrough_count - 1] == argv[i] &&
            em_render_option_takes_value(argv[i]) && i + 1 < argc)
            s->passthrough[s->passthrough_count++] = argv[++i];
    }
    if (!s->scene)
        return em_usage_error("sweep", "no scene file given");
    if (!s->set_count)
        return em_usage_error("sweep", "no --set NAME=V1,V2,... given");
    s->combinations = 1;
    for (int k = 0; k < s->set_count; k++)
        s->combinations *= s->sets[k].value_count;
    return -1;
}

/* ---------------------------------------------------------------- configurations */

/* The render command line of combination `index` (mixed-radix over the sets). */
static int build_render_argv(const sweep_request *s, long index, char options[][80],
                             const char **argv)
{
    int argc = 0;
    argv[argc++] = "render";
    argv[argc++] = s->scene;
    for (int k = 0; k < s->passthrough_count; k++)
        argv[argc++] = s->passthrough[k];
    for (int k = s->set_count - 1; k >= 0; k--) {
        const sweep_set *set = &s->sets[k];
        snprintf(options[k], 80, "--%s", set->name);
        argv[argc++] = options[k];
        argv[argc++] = set->values[index % set->value_count];
        index /= set->value_count;
    }
    argv[argc++] = "--no-write";
    argv[argc++] = "-q";
    argv[argc] = NULL;
    return argc;
}

static int parse_combination(const sweep_request *s, long index, em_render_request *request)
{
    char options[MAX_SETS][80];
    const char *argv[MAX_ARGS];
    int argc = build_render_argv(s, index, options, argv);
    int status = em_render_parse_arguments("render", argc, (char **)argv, request);
    return status < 0 ? 0 : (status == 0 ? EM_EXIT_USAGE : status);
}

/* ---------------------------------------------------------------- statistics */

static int compare_doubles(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static void print_stats(FILE *out, double *values, long count)
{
    qsort(values, (size_t)count, sizeof *values, compare_doubles);
    double median = count % 2 ? values[count / 2] : 0.5 * (values[count / 2 - 1] + values[count / 2]);
    fprintf(out, ",%.4f,%.4f,%.4f", median, values[0], values[count - 1]);
}

static void print_header(FILE *out, const sweep_request *s)
{
    for (int k = 0; k < s->set_count; k++)
        fprintf(out, "%s,", s->sets[k].name);
    fputs("frames,median_ms,min_ms,max_ms", out);
    for (int p = 0; p < EM_PASS_COUNT; p++)
        fprintf(out, ",%s_median_ms,%s_min_ms,%s_max_ms", em_pass_name((em_pass)p),
                em_pass_name((em_pass)p), em_pass_name((em_pass)p));
    fputc('\n', out);
}

static void print_row(FILE *out, const sweep_request *s, long index, const em_timing_log *log)
{
    long rest = index;
    char cells[MAX_SETS][80];
    for (int k = s->set_count - 1; k >= 0; k--) {
        snprintf(cells[k], sizeof cells[k], "%s", s->sets[k].values[rest % s->sets[k].value_count]);
        rest /= s->sets[k].value_count;
    }
    for (int k = 0; k < s->set_count; k++) /* a value with a comma is one quoted CSV cell */
        fprintf(out, strchr(cells[k], ',') ? "\"%s\"," : "%s,", cells[k]);
    double *values = malloc(sizeof *values * (size_t)(log->row_count ? log->row_count : 1));
    if (!values)
        return;
    fprintf(out, "%ld", log->row_count);
    for (long r = 0; r < log->row_count; r++)
        values[r] = log->rows[r].total_ms;
    print_stats(out, values, log->row_count);
    for (int p = 0; p < EM_PASS_COUNT; p++) {
        for (long r = 0; r < log->row_count; r++)
            values[r] = log->rows[r].pass_ms[p];
        print_stats(out, values, log->row_count);
    }
    fputc('\n', out);
    fflush(out);
    free(values);
}

/* ---------------------------------------------------------------- running */

static int run_combination(const sweep_request *s, long index, FILE *out)
{
    em_render_request request;
    int status = parse_combination(s, index, &request);
    if (status)
        return status;
    em_job job;
    if ((status = em_job_prepare(&request, &job)))
        return status;
    em_timing_log log;
    status = em_render_measure(&request, &job, s->warmup, s->repeat, &log);
    if (status == 0)
        print_row(out, s, index, &log);
    em_error err = {0};
    em_timing_log_close(&log, false, &err);
    em_job_free(&job);
    return status;
}

/* Every combination's options are checked before the first render. */
static int check_combinations(const sweep_request *s)
{
    for (long c = 0; c < s->combinations; c++) {
        em_render_request request;
        int status = parse_combination(s, c, &request);
        if (status)
            return status;
    }
    return 0;
}

static int run_sweep(const sweep_request *s, FILE *out)
{
    em_error err = {0};
    em_render_request first;
    parse_combination(s, 0, &first); /* checked already; it says which device */
    em_context context;
    em_context_options context_options = {first.gpu_index, 0};
    if (em_context_create(&context_options, &context, &err)) {
        em_error_print(&err);
        return err.exit_code;
    }
    print_header(out, s);
    int status = 0;
    for (long c = 0; c < s->combinations && status == 0; c++)
        status = run_combination(s, c, out);
    em_context_destroy(&context);
    return status;
}

int em_command_sweep(int argc, char **argv)
{
    sweep_request s;
    int status = parse_sweep_arguments(argc, argv, &s);
    if (status < 0 && (status = check_combinations(&s)) == 0) {
        em_output_file csv = {0};
        if (!s.csv_path || (status = em_output_file_open(&csv, s.csv_path)) == 0) {
            status = run_sweep(&s, s.csv_path ? csv.file : stdout);
            int closed = em_output_file_close(&csv, status == 0);
            status = status ? status : closed;
        }
    }
    for (int k = 0; k < s.set_count; k++)
        free(s.sets[k].storage);
    return status < 0 ? 0 : status;
}
