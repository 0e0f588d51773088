/* batch: the batch runtime of emerald.h (em_batch): a renderer's frames evaluated,
 * rendered and handed to the frame output (files on the writer thread), with a timer
 * and its logs; and the device and renderer handles it runs on. */
#ifndef EM_BATCH_H
#define EM_BATCH_H

#include "context.h"
#include "emerald.h"
#include "frame_output.h"
#include "pipeline.h"
#include "timer.h"

struct em_device {
    em_context context;
    em_stage_times stages; /* context */
};

struct em_renderer {
    em_pipeline pipeline;
    em_stage_times stages; /* the device's and the pipeline's */
};

struct em_batch {
    em_renderer *renderer;
    em_render_options options;
    em_batch_desc desc;
    em_frame_output output;
    bool need_gbuffer;
    bool need_ids;      /* id, motion or Cryptomatte AOVs */
    char *id_manifest;  /* JSON, while id AOVs are written */
    em_cryptomatte crypto; /* with --aov cryptomatte */
    em_timing_columns columns;
    em_timer timer;
    em_timing_log log;
    em_frame_timing *rows; /* the kept rows, once the log is closed */
    long row_count;
    bool output_ready, log_open, timer_ready;
    long frames_rendered;
    em_stage_times stages;  /* the world's, the renderer's, the first frame's and write */
    double origin;          /* where the trace's clock starts: the first stage's start */
};

#endif
