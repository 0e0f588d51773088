/* sweep: `emerald sweep SCENE --set NAME=V1,V2 ...`: renders the cartesian product of
 * the values of render options in one process (one GL context; a renderer per
 * combination), times each combination's frames on the CPU clock and prints one CSV row
 * per combination: median, min and max ms per frame and per pass. The option names and
 * their checks are the option table's (options.c). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "args.h"
#include "commands.h"
#include "emerald.h"
#include "request.h"

static const char SWEEP_HELP[] =
    "Usage: emerald sweep SCENE|MODEL --set NAME=V1,V2,... [--set ...] [options]\n"
    "\n"
    "Renders every combination of the values of the render options named by --set\n"
    "(any option of 'emerald render' that takes a value, without its dashes: size,\n"
    "ssao, ssao-samples, ssao-radius, mode, lights, light-cutoff, ...), in one process,\n"
    "writing no image, and prints one CSV row per combination: the option values, the\n"
    "frame count, then the median, min and max milliseconds per frame and per pass.\n"
    "Passes are timed on the CPU clock with a finish after each (--timings-sync).\n"
    "The other options below are passed to every render unchanged.\n";

static const char SWEEP_FOOTER[] =
    "\n"
    "Exit status: 0 done, 2 usage error, 3 bad scene/model, 4 cannot write, 5 no context.\n";

static long combination_count(const em_request *s)
{
    long count = 1;
    for (int k = 0; k < s->set_count; k++)
        count *= s->sets[k].value_count;
    return count;
}

/* The value of set k in combination `index` (mixed radix, the last set fastest). */
static const char *value_of(const em_request *s, long index, int k)
{
    for (int j = s->set_count - 1; j > k; j--)
        index /= s->sets[j].value_count;
    return s->sets[k].values[index % s->sets[k].value_count];
}

/* The request of one combination: the sweep's options with the set values over them,
 * writing nothing, timed by the CPU clock. Returns 0 or 2 (printed). */
static int make_combination(const em_request *s, long index, em_request *r)
{
    *r = *s;
    r->set_count = 0; /* the storage stays the sweep's */
    em_error err = {0};
    for (int k = 0; k < s->set_count; k++) {
        const em_option *option = s->sets[k].option;
        char name[80];
        snprintf(name, sizeof name, "--%s", option->name);
        int failed = option->target == EM_IN_OPTIONS
                         ? em_request_add_setting(r, option, value_of(s, index, k), &err)
                         : em_option_apply(option, name, value_of(s, index, k), r, NULL, &err);
        if (failed) {
            em_error_print(&err);
            return EM_EXIT_USAGE;
        }
    }
    r->command = "render";
    r->command_bit = EM_CMD_RENDER;
    r->batch.no_write = true;
    r->batch.timings_sync = true;
    r->quiet = r->world.quiet = true;
    return 0;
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

static void print_header(FILE *out, const em_request *s, const em_batch *batch)
{
    for (int k = 0; k < s->set_count; k++)
        fprintf(out, "%s,", s->sets[k].name);
    fputs("frames,median_ms,min_ms,max_ms", out);
    for (int c = 0; c < em_batch_column_count(batch); c++) {
        const char *name = em_batch_column_name(batch, c);
        fprintf(out, ",%s_median_ms,%s_min_ms,%s_max_ms", name, name, name);
    }
    fputc('\n', out);
}

static void print_row(FILE *out, const em_request *s, long index, const em_batch *batch)
{
    for (int k = 0; k < s->set_count; k++)
        fprintf(out, "%s,", value_of(s, index, k));
    long rows = em_batch_row_count(batch);
    double *values = malloc(sizeof *values * (size_t)(rows ? rows : 1));
    if (!values)
        return;
    fprintf(out, "%ld", rows);
    for (int c = -1; c < em_batch_column_count(batch); c++) {
        for (long row = 0; row < rows; row++)
            values[row] = em_batch_row_ms(batch, row, c);
        print_stats(out, values, rows);
    }
    fputc('\n', out);
    fflush(out);
    free(values);
}

/* ---------------------------------------------------------------- running */

/* Renders the first frame `warmup` times untimed, then the frame list `repeat` times. */
static int measure(const em_request *r, const em_frame_spec *frames, em_world *world,
                   em_batch *batch, em_error *err)
{
    long first = em_frame_spec_at(frames, 0);
    for (long w = 0; w < r->warmup; w++)
        if (em_batch_render(batch, world, first, NULL, err))
            return -1;
    for (long k = 0; k < r->repeat; k++)
        for (long i = 0; i < frames->frame_count; i++)
            if (em_batch_render(batch, world, em_frame_spec_at(frames, i), NULL, err))
                return -1;
    return em_batch_finish(batch, true, err);
}

static int run_combination(const em_request *s, long index, em_device *device, FILE *out)
{
    em_request r;
    int status = make_combination(s, index, &r);
    em_frame_spec frames;
    em_world *world;
    em_render_options options;
    if (status || (status = em_request_load(&r, &frames, &world, &options)))
        return status;
    r.batch.keep_rows = r.repeat * frames.frame_count;
    r.batch.untimed_frames = r.warmup;
    em_error err = {0};
    em_renderer *renderer = NULL;
    em_batch *batch = NULL;
    if (em_renderer_create(device, world, &options.renderer, &renderer, &err) ||
        em_batch_create(renderer, world, &r.batch, &batch, &err) ||
        measure(&r, &frames, world, batch, &err)) {
        em_error_print(&err);
        status = err.exit_code ? err.exit_code : EM_EXIT_OUTPUT;
    } else {
        if (index == 0)
            print_header(out, s, batch);
        print_row(out, s, index, batch);
    }
    em_batch_destroy(batch);
    em_renderer_destroy(renderer);
    em_world_destroy(world);
    em_frame_spec_free(&frames);
    return status;
}

/* Every combination's options are checked before the first render. */
static int check_combinations(const em_request *s)
{
    for (long c = 0; c < combination_count(s); c++) {
        em_request r;
        int status = make_combination(s, c, &r);
        if (status)
            return status;
    }
    return 0;
}

static int run_sweep(const em_request *s, FILE *out)
{
    em_error err = {0};
    em_device *device;
    em_device_desc desc = {.choose_gpu = s->choose_gpu, .gpu_index = s->gpu_index};
    if (em_device_create(&desc, &device, &err)) {
        em_error_print(&err);
        return err.exit_code;
    }
    int status = 0;
    for (long c = 0; c < combination_count(s) && status == 0; c++)
        status = run_combination(s, c, device, out);
    em_device_destroy(device);
    return status;
}

int em_command_sweep(int argc, char **argv)
{
    em_request s;
    int status = em_request_parse("sweep", SWEEP_HELP, SWEEP_FOOTER, argc, argv, &s);
    if (status < 0 && (status = check_combinations(&s)) == 0) {
        em_error err = {0};
        em_atomic_file csv = {0};
        if (s.csv_path && em_atomic_open(&csv, s.csv_path, "w", &err)) {
            em_error_print(&err);
            status = err.exit_code;
        } else {
            status = run_sweep(&s, s.csv_path ? csv.file : stdout);
            if (s.csv_path && em_atomic_close(&csv, status == 0, &err) && status == 0) {
                em_error_print(&err);
                status = err.exit_code;
            }
        }
    }
    em_request_free(&s);
    return status < 0 ? 0 : status;
}
