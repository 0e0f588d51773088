/* frame_selection: the frames this process renders, and their counts (frame_selection.h). */
#include "frame_selection.h"

#include <stdio.h>
#include <unistd.h>

#include "emerald.h"

static bool in_shard(const em_request *r, long i)
{
    return !r->shard_count || i % r->shard_count == r->shard_index - 1;
}

static bool written(const em_request *r, long frame)
{
    char path[4096];
    return r->skip_existing && em_frame_path(r->batch.pattern, frame, path, sizeof path) == 0 &&
           access(path, F_OK) == 0;
}

bool em_frame_selected(const em_request *request, const em_frame_spec *frames, long i,
                       long *frame)
{
    if (!in_shard(request, i) || em_frame_spec_repeats(frames, i))
        return false;
    *frame = em_frame_spec_at(frames, i);
    return !written(request, *frame);
}

void em_frame_count(const em_request *request, const em_frame_spec *frames,
                    em_frame_counts *counts)
{
    *counts = (em_frame_counts){.listed = frames->frame_count};
    for (long i = 0; i < frames->frame_count; i++) {
        if (em_frame_spec_repeats(frames, i)) {
            counts->repeated++;
            continue;
        }
        if (!in_shard(request, i))
            continue;
        counts->in_shard++;
        if (written(request, em_frame_spec_at(frames, i)))
            counts->existing++;
        else
            counts->selected++;
    }
}

void em_frame_warn_repeats(const em_request *request, const em_frame_spec *frames)
{
    long frame = em_frame_spec_first_repeat(frames);
    if (frame >= 0)
        em_warn("--frames %s: frame %ld is listed more than once; each frame is rendered once",
                request->frames ? request->frames : "", frame);
}

void em_frame_counts_print(const em_request *r, const em_frame_counts *c)
{
    if (c->in_shard == 0 && r->shard_count)
        em_warn("--shard %d/%d: the list has %ld distinct frames, none of them at this "
                "shard's positions; nothing to render", r->shard_index, r->shard_count,
                c->listed - c->repeated);
    else if (c->selected == 0 && r->verbose)
        fprintf(stderr, "emerald: 0 frames to render: all %ld frame files %s exist "
                        "(--skip-existing)\n", c->in_shard, r->shard_count ? "of the shard" : "");
    if (!r->verbose || (!r->shard_count && !r->skip_existing && !c->repeated))
        return;
    fprintf(stderr, "emerald: frames: %ld listed", c->listed);
    if (c->repeated)
        fprintf(stderr, ", %ld of them again (rendered once)", c->repeated);
    if (r->shard_count)
        fprintf(stderr, ", %ld in shard %d/%d", c->in_shard, r->shard_index, r->shard_count);
    if (r->skip_existing)
        fprintf(stderr, ", %ld already written (--skip-existing)", c->existing);
    fprintf(stderr, ": %ld to render\n", c->selected);
}
