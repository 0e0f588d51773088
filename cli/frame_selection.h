/* frame_selection: which of the listed frames this process renders: each frame once (a
 * frame listed twice is rendered at its first place, with a warning), only its share
 * under --shard K/N (list positions K-1, K-1+N, ...), and under --skip-existing only
 * those whose file is not written yet; and the counts -v reports. */
#ifndef EM_FRAME_SELECTION_H
#define EM_FRAME_SELECTION_H

#include <stdbool.h>

#include "framespec.h"
#include "request.h"

typedef struct {
    long listed;   /* positions of the list */
    long repeated; /* positions whose frame was listed before */
    long in_shard; /* distinct frames of this shard (all of them without --shard) */
    long existing; /* of those, frame files already written (--skip-existing) */
    long selected; /* what is left to render */
} em_frame_counts;

/* Whether list position i is to be rendered; *frame is its frame number. A frame file
 * exists only complete, since files are renamed into place. */
bool em_frame_selected(const em_request *request, const em_frame_spec *frames, long i,
                       long *frame);

void em_frame_count(const em_request *request, const em_frame_spec *frames,
                    em_frame_counts *counts);

/* Warns once when a frame is listed more than once. */
void em_frame_warn_repeats(const em_request *request, const em_frame_spec *frames);

/* Says why nothing is rendered (a warning for an empty shard, -v for frames all
 * written), and with -v how the listed frames came down to the ones rendered. */
void em_frame_counts_print(const em_request *request, const em_frame_counts *counts);

#endif
