/* framespec: the -f/--frames argument: `7`, `0-99`, `0-99:2`, `1,5,9-12`. */
#ifndef EM_FRAMESPEC_H
#define EM_FRAMESPEC_H

#include <stdbool.h>
#include <stddef.h>

#define EM_MAX_FRAME 100000000L /* frame numbers beyond this are surely a typo */

typedef struct {
    long first, last, step; /* inclusive range */
} em_frame_range;

typedef struct {
    em_frame_range *ranges;
    int range_count;
    long frame_count; /* frames listed, duplicates included */
} em_frame_spec;

/* Parses spec. On failure returns -1 and writes a message saying what is wrong into
 * message. */
int em_frame_spec_parse(const char *spec, em_frame_spec *out, char *message, size_t size);

/* The index-th frame of the spec (0 <= index < frame_count), in the order written. */
long em_frame_spec_at(const em_frame_spec *spec, long index);

/* Whether the frame at index was listed before, at a smaller index (1,1,1 or 0-9,5):
 * such a position is rendered once, at its first place. */
bool em_frame_spec_repeats(const em_frame_spec *spec, long index);

/* A frame listed more than once, or -1 when every frame is listed once. Looks at the
 * ranges pairwise, each pair through the shorter one. */
long em_frame_spec_first_repeat(const em_frame_spec *spec);

void em_frame_spec_free(em_frame_spec *spec);

#endif
