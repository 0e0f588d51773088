/* compare: `emerald compare A B`: golden-image comparison in the manner of OpenImageIO's
 * idiff: the metrics of renderer/image.h, pass/warn/fail thresholds, a heat map of the
 * differences, text or JSON figures, and the exit status scripts test. */
#include "commands.h"

#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "args.h"
#include "error.h"
#include "image.h"

static const char COMPARE_HELP[] =
    "Usage: emerald compare A B [options]\n"
    "\n"
    "Compares two images (PNG 8/16-bit, scaled to 0..1 with no transfer conversion, or\n"
    "OpenEXR) of the same size, channel by channel, and prints the figures: mean abs\n"
    "error, max abs error (and where), RMSE, PSNR (peak 1.0; inf when identical), SSIM\n"
    "(Wang et al. 2004: Gaussian 11x11 window, sigma 1.5, K1 0.01, K2 0.03, L 1; the\n"
    "mean over the compared channels) and the pixels whose largest channel difference\n"
    "is over the threshold T.\n"
    "\n"
    "Pass, warn or fail:\n"
    "      --fail T           per-pixel threshold T (default 1e-6)\n"
    "      --fail-percent P   fail when more than P% of the pixels are over T (default 0)\n"
    "      --hard-fail T      fail when any pixel is over T (default: no such limit)\n"
    "      --warn T           per-pixel warning threshold (default: the --fail T)\n"
    "      --warn-percent P   warn when more than P% of the pixels are over the warning\n"
    "                         threshold (default 0); without --warn or --warn-percent\n"
    "                         there is no warning check\n"
    "\n"
    "Channels and output:\n"
    "      --channels LIST    channels to compare: names or group prefixes, e.g.\n"
    "                         R,G,B or N (N.X,N.Y,N.Z), albedo, P, AO, Z (default: R,G,B\n"
    "                         and A when both have them, else every channel in common)\n"
    "      --diff OUT.png     write a heat map of each pixel's largest difference:\n"
    "                         black 0; dark to full blue up to T; over T red, through\n"
    "                         yellow, to white at the max error (so both T and the\n"
    "                         worst pixel show)\n"
    "      --json             print the figures as one JSON object instead\n"
    "  -q, --quiet            print nothing (--json still prints its object)\n"
    "  -h, --help             show this help\n"
    "\n"
    "Exit status: 0 pass (also with a warning), 1 fail, 2 usage error, 3 unreadable\n"
    "image or a size/channel mismatch, 4 cannot write the --diff file. See emerald(1).\n";

enum {
    OPT_FAIL = 256, OPT_FAIL_PERCENT, OPT_HARD_FAIL, OPT_WARN, OPT_WARN_PERCENT, OPT_CHANNELS,
    OPT_DIFF, OPT_JSON,
};

/* The idiff spellings (--failpercent ...) are accepted too. */
static const struct option COMPARE_OPTIONS[] = {
    {"fail", required_argument, 0, OPT_FAIL},
    {"fail-percent", required_argument, 0, OPT_FAIL_PERCENT},
    {"failpercent", required_argument, 0, OPT_FAIL_PERCENT},
    {"hard-fail", required_argument, 0, OPT_HARD_FAIL},
    {"hardfail", required_argument, 0, OPT_HARD_FAIL},
    {"warn", required_argument, 0, OPT_WARN},
    {"warn-percent", required_argument, 0, OPT_WARN_PERCENT},
    {"warnpercent", required_argument, 0, OPT_WARN_PERCENT},
    {"channels", required_argument, 0, OPT_CHANNELS},
    {"diff", required_argument, 0, OPT_DIFF},
    {"json", no_argument, 0, OPT_JSON},
    {"quiet", no_argument, 0, 'q'},
    {"help", no_argument, 0, 'h'},
    {0, 0, 0, 0},
};

typedef struct {
    const char *paths[2];
    double fail, fail_percent;
    bool hard_given, warn_given, warn_threshold_given;
    double hard_fail, warn, warn_percent;
    const char *channels, *diff_path;
    bool json, quiet;
} compare_options;

#define MAX_THRESHOLD 1e30

enum verdict { PASS, WARNING, FAILURE };
static const char *const VERDICT_NAMES[] = {"PASS", "WARNING", "FAILURE"};

typedef struct {
    const em_image *a;
    em_channel_pairs pairs;
    em_image_diff diff;
    long over_fail, over_hard, over_warn;
    enum verdict verdict;
} compare_result;

/* ------------------------------------------------------------------ arguments */

/* A threshold or a percentage, in double precision (args.h's floats would round 1e-6).
 * Returns 0, or EM_EXIT_USAGE after printing the error. */
static int parse_number(const char *option, const char *text, double max, double *out)
{
    char *end;
    errno = 0;
    double value = strtod(text, &end);
    if (errno || end == text || *end || !isfinite(value) || value < 0 || value > max) {
        em_error err = {0};
        em_error_set(&err, EM_EXIT_USAGE, NULL, 0, 0, "%s: expected a number from 0 to %g, found \"%s\"",
                     option, max, text);
        em_error_print(&err);
        return EM_EXIT_USAGE;
    }
    *out = value;
    return 0;
}

/* Empty items (",," or a comma at either end) are errors before any file is read. */
static int check_channel_list(const char *list)
{
    size_t length = strlen(list);
    if (length == 0 || list[0] == ',' || list[length - 1] == ',' || strstr(list, ",,"))
        return em_usage_error("compare", "--channels: an empty item in \"%s\"", list);
    return 0;
}

static int check_diff_path(const char *path)
{
    size_t length = strlen(path);
    if (length < 5 || strcasecmp(path + length - 4, ".png") != 0)
        return em_usage_error("compare", "--diff: the heat map is a PNG file: \"%s\"", path);
    return 0;
}

/* One option; returns 0, or the exit status (2) after printing the error. */
static int take_option(int code, const char *value, compare_options *options)
{
    switch (code) {
    case OPT_FAIL:
        return parse_number("--fail", value, MAX_THRESHOLD, &options->fail);
    case OPT_FAIL_PERCENT:
        return parse_number("--fail-percent", value, 100, &options->fail_percent);
    case OPT_HARD_FAIL:
        options->hard_given = true;
        return parse_number("--hard-fail", value, MAX_THRESHOLD, &options->hard_fail);
    case OPT_WARN:
        options->warn_given = options->warn_threshold_given = true;
        return parse_number("--warn", value, MAX_THRESHOLD, &options->warn);
    case OPT_WARN_PERCENT:
        options->warn_given = true;
        return parse_number("--warn-percent", value, 100, &options->warn_percent);
    case OPT_CHANNELS:
        options->channels = value;
        return check_channel_list(value);
    case OPT_DIFF:
        options->diff_path = value;
        return check_diff_path(value);
    case OPT_JSON:
        options->json = true;
        return 0;
    default: /* 'q' */
        options->quiet = true;
        return 0;
    }
}

/* Returns -1 to go on, or the exit status: 0 after --help, 2 after a usage error. */
static int parse_arguments(int argc, char **argv, compare_options *options)
{
    optind = 1;
    opterr = 0;
    int code;
    while ((code = getopt_long(argc, argv, ":qh", COMPARE_OPTIONS, NULL)) != -1) {
        if (code == 'h') {
            fputs(COMPARE_HELP, stdout);
            return 0;
        }
        if (code == '?')
            return em_usage_error("compare", "unknown option %s", argv[optind - 1]);
        if (code == ':')
            return em_usage_error("compare", "option %s needs a value", argv[optind - 1]);
        int status = take_option(code, optarg, options);
        if (status)
            return status;
    }
    if (argc - optind < 2)
        return em_usage_error("compare", "two image files are needed, %d given", argc - optind);
    if (argc - optind > 2)
        return em_usage_error("compare", "unexpected argument \"%s\"", argv[optind + 2]);
    options->paths[0] = argv[optind];
    options->paths[1] = argv[optind + 1];
    if (!options->warn_threshold_given)
        options->warn = options->fail; /* --warn-percent alone: T is the warning threshold */
    return -1;
}

/* ------------------------------------------------------------------ comparing */

/* FAILURE before WARNING before PASS; "more than P percent" is strict, as in idiff. */
static void decide(const compare_options *options, compare_result *result)
{
    const em_image_diff *diff = &result->diff;
    double pixels = (double)diff->pixels;
    result->over_fail = em_image_count_over(diff, options->fail);
    result->over_hard = options->hard_given ? em_image_count_over(diff, options->hard_fail) : 0;
    result->over_warn = options->warn_given ? em_image_count_over(diff, options->warn) : 0;
    if (100.0 * result->over_fail / pixels > options->fail_percent || result->over_hard > 0)
        result->verdict = FAILURE;
    else if (options->warn_given && 100.0 * result->over_warn / pixels > options->warn_percent)
        result->verdict = WARNING;
    else
        result->verdict = PASS;
}

/* Loads both images; returns 0 or the exit status after printing the error. */
static int load_images(const compare_options *options, em_image images[2])
{
    em_error err = {0};
    if (em_image_load(options->paths[0], &images[0], &err) ||
        em_image_load(options->paths[1], &images[1], &err)) {
        em_error_print(&err);
        em_image_free(&images[0]);
        em_image_free(&images[1]);
        return err.exit_code;
    }
    return 0;
}

static int compare_images(const compare_options *options, const em_image images[2],
                          compare_result *result)
{
    em_error err = {0};
    result->a = &images[0];
    if (em_image_pair_channels(&images[0], &images[1], options->channels, &result->pairs,
                               &err) ||
        em_image_compare(&images[0], &images[1], &result->pairs, &result->diff, &err)) {
        em_error located = {0};
        em_error_set(&located, err.exit_code, NULL, 0, 0, "%s, %s: %s", options->paths[0],
                     options->paths[1], err.message);
        em_error_print(&located);
        return err.exit_code;
    }
    decide(options, result);
    if (options->diff_path &&
        em_image_write_heat_map(options->diff_path, &result->diff, images[0].width,
                                images[0].height, options->fail, &err)) {
        em_error_print(&err);
        return err.exit_code;
    }
    return 0;
}

/* ------------------------------------------------------------------ printing */

static void print_channel_names(const compare_result *result, const char *separator,
                                const char *quote)
{
    for (int p = 0; p < result->pairs.count; p++)
        printf("%s%s%s%s", p ? separator : "", quote,
               result->a->channels[result->pairs.a[p]].name, quote);
}

static void print_over(const char *label, long over, long pixels, double threshold)
{
    printf("%-16s%ld of %ld (%.4g%%), over %g\n", label, over, pixels,
           100.0 * (double)over / (double)pixels, threshold);
}

static void print_verdict(const compare_options *options, const compare_result *result)
{
    long pixels = result->diff.pixels;
    if (result->verdict == PASS) {
        puts("PASS");
    } else if (result->verdict == WARNING) {
        printf("WARNING: %.4g%% of the pixels differ by more than %g (at most %g%% allowed)\n",
               100.0 * (double)result->over_warn / (double)pixels, options->warn,
               options->warn_percent);
    } else if (result->over_hard > 0) {
        printf("FAILURE: %ld pixels differ by more than the hard limit %g\n",
               result->over_hard, options->hard_fail);
    } else {
        printf("FAILURE: %.4g%% of the pixels differ by more than %g (at most %g%% allowed)\n",
               100.0 * (double)result->over_fail / (double)pixels, options->fail,
               options->fail_percent);
    }
}

static void print_text(const compare_options *options, const compare_result *result)
{
    const em_image_diff *diff = &result->diff;
    printf("%-16s", "channels");
    print_channel_names(result, ",", "");
    printf(" of %dx%d\n", result->a->width, result->a->height);
    printf("%-16s%.6g\n", "mean abs error", diff->mean_abs);
    printf("%-16s%.6g", "max abs error", diff->max_abs);
    if (diff->max_abs > 0)
        printf(" at x %d, y %d, channel %s", diff->max_x, diff->max_y,
               result->a->channels[diff->max_channel].name);
    printf("\n%-16s%.6g\n", "RMSE", diff->rmse);
    if (isinf(diff->psnr) && diff->psnr > 0)
        printf("%-16sinf\n", "PSNR");
    else
        printf("%-16s%.2f dB\n", "PSNR", diff->psnr);
    printf("%-16s%.6f\n", "SSIM", diff->ssim);
    print_over("pixels over T", result->over_fail, diff->pixels, options->fail);
    if (options->warn_given)
        print_over("pixels over W", result->over_warn, diff->pixels, options->warn);
    if (options->hard_given)
        print_over("pixels over H", result->over_hard, diff->pixels, options->hard_fail);
    print_verdict(options, result);
}

/* JSON has no infinities or NaN: those become the strings "inf", "-inf", "nan". */
static void json_number(const char *key, double value, bool comma)
{
    if (isfinite(value))
        printf("\"%s\": %.9g%s", key, value, comma ? ", " : "");
    else
        printf("\"%s\": \"%s\"%s", key, isnan(value) ? "nan" : value > 0 ? "inf" : "-inf",
               comma ? ", " : "");
}

static void json_string(const char *key, const char *text)
{
    printf("\"%s\": \"", key);
    for (const unsigned char *c = (const unsigned char *)text; *c; c++) {
        if (*c == '"' || *c == '\\')
            printf("\\%c", *c);
        else if (*c < 0x20)
            printf("\\u%04x", *c);
        else
            putchar(*c);
    }
    printf("\", ");
}

/* A threshold that is not in use is null, and so is its count. */
static void json_threshold(const char *key, const char *count_key, bool given,
                           double threshold, long over)
{
    if (!given) {
        printf("\"%s\": null, \"%s\": null, ", key, count_key);
        return;
    }
    json_number(key, threshold, true);
    printf("\"%s\": %ld, ", count_key, over);
}

static void print_json(const compare_options *options, const compare_result *result)
{
    const em_image_diff *diff = &result->diff;
    printf("{");
    json_string("a", options->paths[0]);
    json_string("b", options->paths[1]);
    printf("\"width\": %d, \"height\": %d, \"pixels\": %ld, \"channels\": [",
           result->a->width, result->a->height, diff->pixels);
    print_channel_names(result, ", ", "\"");
    printf("], ");
    json_number("mean_abs_error", diff->mean_abs, true);
    json_number("max_abs_error", diff->max_abs, true);
    printf("\"max_x\": %d, \"max_y\": %d, ", diff->max_x, diff->max_y);
    json_string("max_channel", result->a->channels[diff->max_channel].name);
    json_number("rmse", diff->rmse, true);
    json_number("psnr", diff->psnr, true);
    json_number("ssim", diff->ssim, true);
    json_threshold("fail", "pixels_over_fail", true, options->fail, result->over_fail);
    json_number("fail_percent", options->fail_percent, true);
    json_number("percent_over_fail", 100.0 * (double)result->over_fail / (double)diff->pixels,
                true);
    json_threshold("hard_fail", "pixels_over_hard_fail", options->hard_given,
                   options->hard_fail, result->over_hard);
    json_threshold("warn", "pixels_over_warn", options->warn_given, options->warn,
                   result->over_warn);
    if (options->warn_given)
        json_number("warn_percent", options->warn_percent, true);
    else
        printf("\"warn_percent\": null, ");
    printf("\"result\": \"%s\"}\n", VERDICT_NAMES[result->verdict]);
}

/* ------------------------------------------------------------------ the command */

int em_command_compare(int argc, char **argv)
{
    compare_options options = {.fail = 1e-6};
    int status = parse_arguments(argc, argv, &options);
    if (status >= 0)
        return status;
    em_image images[2];
    memset(images, 0, sizeof images);
    status = load_images(&options, images);
    if (status)
        return status;
    compare_result result;
    memset(&result, 0, sizeof result);
    status = compare_images(&options, images, &result);
    if (status == 0) {
        if (options.json)
            print_json(&options, &result);
        else if (!options.quiet)
            print_text(&options, &result);
        status = result.verdict == FAILURE ? EM_EXIT_COMPARE_FAILED : EM_EXIT_OK;
    }
    em_image_diff_free(&result.diff);
    em_image_free(&images[0]);
    em_image_free(&images[1]);
    return status;
}
