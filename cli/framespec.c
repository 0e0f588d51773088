/* framespec: parsing of frame lists and ranges. */
#include "framespec.h"

#include <ctype.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Reads a non-negative decimal number at *cursor; advances it. */
static int read_number(const char **cursor, long *value)
{
    const char *c = *cursor;
    if (!isdigit((unsigned char)*c))
        return -1;
    errno = 0;
    char *end;
    long n = strtol(c, &end, 10);
    if (errno || n > EM_MAX_FRAME)
        return -1;
    *value = n;
    *cursor = end;
    return 0;
}

static int parse_range(const char *text, em_frame_range *range, char *message, size_t size)
{
    const char *c = text;
    long first, last, step = 1;
    if (read_number(&c, &first)) {
        snprintf(message, size, "expected a frame number (0 to %ld) at \"%s\"", EM_MAX_FRAME, text);
        return -1;
    }
    last = first;
    if (*c == '-') {
        c++;
        if (read_number(&c, &last)) {
            snprintf(message, size, "expected the last frame after '-' in \"%s\"", text);
            return -1;
        }
    }
    if (*c == ':') {
        c++;
        if (read_number(&c, &step) || step == 0) {
            snprintf(message, size, "expected a step of 1 or more after ':' in \"%s\"", text);
            return -1;
        }
    }
    if (*c != '\0') {
        snprintf(message, size, "unexpected \"%s\" in \"%s\"", c, text);
        return -1;
    }
    if (last < first) {
        snprintf(message, size, "range \"%s\" ends before it starts", text);
        return -1;
    }
    *range = (em_frame_range){first, last, step};
    return 0;
}

int em_frame_spec_parse(const char *spec, em_frame_spec *out, char *message, size_t size)
{
    memset(out, 0, sizeof *out);
    if (!spec || !*spec) {
        snprintf(message, size, "the frame list is empty");
        return -1;
    }
    size_t parts = 1;
    for (const char *c = spec; *c; c++)
        parts += *c == ',';
    out->ranges = calloc(parts, sizeof *out->ranges);
    char *copy = strdup(spec);
    if (!out->ranges || !copy) {
        free(copy);
        em_frame_spec_free(out);
        snprintf(message, size, "out of memory");
        return -1;
    }
    char *rest = copy;
    for (size_t i = 0; i < parts; i++) {
        char *comma = strchr(rest, ',');
        if (comma)
            *comma = '\0';
        em_frame_range *range = &out->ranges[out->range_count];
        if (parse_range(rest, range, message, size)) {
            free(copy);
            em_frame_spec_free(out);
            return -1;
        }
        out->range_count++;
        out->frame_count += (range->last - range->first) / range->step + 1;
        rest = comma ? comma + 1 : rest;
    }
    free(copy);
    return 0;
}

long em_frame_spec_at(const em_frame_spec *spec, long index)
{
    for (int r = 0; r < spec->range_count; r++) {
        const em_frame_range *range = &spec->ranges[r];
        long count = (range->last - range->first) / range->step + 1;
        if (index < count)
            return range->first + index * range->step;
        index -= count;
    }
    return -1;
}

static bool range_holds(const em_frame_range *range, long frame)
{
    return frame >= range->first && frame <= range->last &&
           (frame - range->first) % range->step == 0;
}

static long range_count(const em_frame_range *range)
{
    return (range->last - range->first) / range->step + 1;
}

bool em_frame_spec_repeats(const em_frame_spec *spec, long index)
{
    for (int r = 0; r < spec->range_count; r++) {
        const em_frame_range *range = &spec->ranges[r];
        long count = range_count(range);
        if (index < count) { /* a range itself never repeats a frame: its step is >= 1 */
            long frame = range->first + index * range->step;
            for (int earlier = 0; earlier < r; earlier++)
                if (range_holds(&spec->ranges[earlier], frame))
                    return true;
            return false;
        }
        index -= count;
    }
    return false;
}

long em_frame_spec_first_repeat(const em_frame_spec *spec)
{
    for (int a = 0; a < spec->range_count; a++)
        for (int b = a + 1; b < spec->range_count; b++) {
            const em_frame_range *shorter = &spec->ranges[a], *other = &spec->ranges[b];
            if (range_count(other) < range_count(shorter)) {
                shorter = &spec->ranges[b];
                other = &spec->ranges[a];
            }
            if (shorter->last < other->first || other->last < shorter->first)
                continue;
            for (long frame = shorter->first; frame <= shorter->last; frame += shorter->step)
                if (range_holds(other, frame))
                    return frame;
        }
    return -1;
}

void em_frame_spec_free(em_frame_spec *spec)
{
    free(spec->ranges);
    memset(spec, 0, sizeof *spec);
}
