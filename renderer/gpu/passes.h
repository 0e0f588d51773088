/* passes: the pass table that drives a frame, and the passes themselves.
 *
 * Each entry: a name (timing column and trace event of its slot), a timer slot (passes
 * that stand for each other, like lighting and forward, share one), when it runs, and
 * the function. em_pipeline_render walks the table in order; a new pass is its shader,
 * its program (programs.c) and one entry here. */
#ifndef EM_PASSES_H
#define EM_PASSES_H

#include <stdbool.h>

#include "assets.h"
#include "emerald.h"
#include "frame.h"
#include "scene.h"

struct em_pipeline;

/* What a pass may read. */
typedef struct {
    const em_scene *scene;
    const em_assets *assets;
    const em_frame_state *state;
    const em_frame_params *params;
    bool need_gbuffer; /* forward mode fills the G-buffer too (AOVs) */
    bool need_ids;     /* the geometry pass fills the id and motion targets too */
    bool need_hdr;     /* the HDR image is read after the frame (EXR files, the API); else
                        * the lighting pass may tone-map into the output itself (passes.c) */
} em_pass_inputs;

typedef struct {
    const char *name;
    int slot;
    bool (*runs)(const em_pass_inputs *in);
    /* false where it found nothing to draw (no markers; the resolve of a frame the
     * lighting pass resolved): a slot none of whose passes drew is timed 0 */
    bool (*run)(struct em_pipeline *p, const em_pass_inputs *in);
} em_pass;

/* The table, in frame order; entries sharing a slot are next to each other. */
const em_pass *em_passes(int *count);

/* The timer slots: count, and each one's column name (its first pass's name). */
int em_pass_slot_count(void);
const char *em_pass_slot_name(int slot);

/* Draws one G-buffer quantity of the frame just rendered: visualised into the output
 * target (for PNG files and --mode views), or raw into the AOV target (for EXR). */
void em_pass_draw_aov(struct em_pipeline *p, em_aov aov, bool visualise,
                      const em_frame_state *state, const em_frame_params *params);

#endif
