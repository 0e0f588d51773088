/* frame_output: the files of a frame, from the pipeline's targets. */
#include "frame_output.h"
#include "util.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "output.h"

struct em_file_id {
    dev_t device;
    ino_t inode;
};

int em_frame_output_protect(em_frame_output *output, const char *const *paths, int count,
                            em_error *err)
{
    output->inputs = calloc((size_t)(count ? count : 1), sizeof *output->inputs);
    if (!output->inputs)
        return em_error_set(err, EM_EXIT_OUTPUT, NULL, 0, 0, "out of memory");
    for (int i = 0; i < count; i++) {
        struct stat info;
        if (paths[i] && stat(paths[i], &info) == 0)
            output->inputs[output->input_count++] = (struct em_file_id){info.st_dev, info.st_ino};
    }
    return 0;
}

/* Same file as an input, whatever name leads to it (links, ./, ..). */
static int refuse_input(const em_frame_output *output, const char *path, em_error *err)
{
    struct stat info;
    if (stat(path, &info) != 0)
        return 0;
    for (int i = 0; i < output->input_count; i++)
        if (output->inputs[i].device == info.st_dev && output->inputs[i].inode == info.st_ino)
            return em_error_set(err, EM_EXIT_OUTPUT, path, 0, 0,
                                "is an input of this render (scene, model or texture); "
                                "refusing to overwrite it");
    return 0;
}

static bool wants(unsigned set, em_aov aov)
{
    return (set >> aov) & 1u;
}

/* Cryptomatte layers are made from the instance and material ids. */
static bool reads_aov(unsigned set, em_aov aov)
{
    bool crypto = wants(set, EM_AOV_CRYPTOMATTE);
    return aov != EM_AOV_CRYPTOMATTE &&
           (wants(set, aov) || (crypto && (aov == EM_AOV_INSTANCE || aov == EM_AOV_MATERIAL)));
}

/* The AOV pictures of a contact sheet: the G-buffer's always, the others when asked for. */
static bool in_sheet(unsigned set, em_aov aov)
{
    const em_aov_info *info = em_aov_describe(aov);
    return info->channel_count > 0 && (!info->on_request || wants(set, aov));
}

static int sheet_tiles(unsigned set)
{
    int tiles = 1;
    for (int a = 0; a < EM_AOV_COUNT; a++)
        tiles += in_sheet(set, (em_aov)a);
    return tiles;
}

int em_frame_output_init(em_frame_output *output, const em_output_request *request,
                         const em_render_options *options, em_error *err)
{
    memset(output, 0, sizeof *output);
    output->request = *request;
    output->width = options->renderer.width;
    output->height = options->renderer.height;
    output->bit_depth = options->renderer.bit_depth;
    size_t pixels = (size_t)options->renderer.width * options->renderer.height;
    output->pixels = malloc(pixels * 4 * (options->renderer.bit_depth == 16 ? 2 : 1));
    bool ok = output->pixels != NULL;
    if (request->exr) {
        output->beauty = malloc(pixels * 4 * sizeof(float));
        ok = ok && output->beauty;
        if (wants(request->aovs, EM_AOV_CRYPTOMATTE))
            ok = ok && (output->crypto_values =
                            malloc(pixels * 4 * EM_CRYPTO_LAYERS * sizeof(float)));
        for (int a = 0; a < EM_AOV_COUNT; a++) {
            bool needed = reads_aov(request->aovs, (em_aov)a) ||
                          (options->frame.mode == EM_MODE_VIEW && options->frame.view_aov == a);
            if (needed && !(output->aov_values[a] = malloc(pixels * 4 * sizeof(float))))
                ok = false;
        }
    }
    if (!ok) {
        em_frame_output_free(output);
        return em_error_set(err, EM_EXIT_OUTPUT, NULL, 0, 0,
                            "out of memory for %dx%d frame buffers", options->renderer.width,
                            options->renderer.height);
    }
    if ((request->contact_sheet &&
         em_contact_sheet_init(&output->sheet, options->renderer.width, options->renderer.height,
                               sheet_tiles(request->aovs), err)) ||
        em_writer_start(&output->writer, err)) {
        em_frame_output_free(output);
        return -1;
    }
    return 0;
}

/* Hands the writer's report of an earlier frame to the timer. */
static void report_to_timer(em_frame_output *output, const em_write_report *report)
{
    if (output->timer && report->row >= 0)
        em_timer_written(output->timer, report->row, report->encode_seconds, report->write_seconds);
}

static int commit_pending(em_frame_output *output, em_pipeline *pipeline, em_error *err);

int em_frame_output_finish(em_frame_output *output, em_pipeline *pipeline, em_error *err)
{
    em_write_report reports[2];
    int count;
    int committed = commit_pending(output, pipeline, err);
    em_error writer_err = {0};
    int status = em_writer_finish(&output->writer, reports, &count, &writer_err);
    if (status && committed == 0)
        *err = writer_err;
    status |= committed;
    for (int i = 0; i < count; i++)
        report_to_timer(output, &reports[i]);
    return status;
}

bool em_frame_output_needs_gbuffer(const em_frame_output *output)
{
    return output->request.aovs != 0 || output->request.contact_sheet != NULL;
}

bool em_frame_output_needs_ids(const em_frame_output *output)
{
    for (int a = 0; a < EM_AOV_COUNT; a++)
        if (wants(output->request.aovs, (em_aov)a) && em_aov_describe((em_aov)a)->needs_ids)
            return true;
    return false;
}

bool em_frame_output_writes_ids(const em_frame_output *output)
{
    unsigned ids = 1u << EM_AOV_INSTANCE | 1u << EM_AOV_MESH | 1u << EM_AOV_MATERIAL;
    return (output->request.aovs & ids) != 0;
}

/* A contact sheet named without '#' shows the first frame only. */
static bool sheet_due(const em_frame_output *output)
{
    const char *sheet = output->request.contact_sheet;
    return sheet && (em_pattern_has_number(sheet) || !output->sheet_written);
}

static void add_time(em_frame_output *output, em_cpu_stage pass, double since)
{
    if (output->timer)
        em_timer_add_cpu(output->timer, pass, em_wall_seconds() - since);
}

/* Hands one PNG to the writer thread (which encodes and writes it). */
static int write_png_timed(em_frame_output *output, const char *path, const em_png_image *image,
                           const em_png_text *text, em_error *err)
{
    if (output->request.no_write)
        return 0;
    if (refuse_input(output, path, err))
        return -1;
    return em_write_batch_add_png(output->batch, path, image, false, text, err);
}

static int write_output_png(em_frame_output *output, const char *path, bool srgb, bool alpha,
                            const em_png_text *text, em_error *err)
{
    em_png_image image = {output->pixels, output->width, output->height, output->bit_depth,
                          srgb, output->request.png_level, output->request.png_filter, alpha};
    return write_png_timed(output, path, &image, text, err);
}

static void read_output(em_frame_output *output, em_pipeline *pipeline)
{
    double start = em_wall_seconds();
    em_pipeline_read_output(pipeline, output->pixels);
    add_time(output, EM_CPU_READBACK, start);
}

static void read_float(em_frame_output *output, em_pipeline *pipeline, bool hdr, float *values)
{
    double start = em_wall_seconds();
    em_pipeline_read_float(pipeline, hdr, values);
    add_time(output, EM_CPU_READBACK, start);
}

static const char *beauty_label(const em_render_options *options)
{
    if (options->frame.mode == EM_MODE_VIEW)
        return em_aov_describe((em_aov)options->frame.view_aov)->name;
    return options->frame.mode == EM_MODE_FORWARD ? "beauty (forward)" : "beauty (deferred)";
}

/* PNG AOV files and contact-sheet tiles: each AOV visualised into the output target. */
static int visualised_aovs(em_frame_output *output, em_pipeline *pipeline,
                           const em_frame_state *state, const em_render_options *options,
                           const char *frame_path, const em_png_text *text, bool sheet,
                           em_error *err)
{
    int tile = 1;
    for (int a = 0; a < EM_AOV_COUNT; a++) {
        const em_aov_info *info = em_aov_describe((em_aov)a);
        bool file = !output->request.exr && wants(output->request.aovs, (em_aov)a) &&
                    info->channel_count > 0;
        bool tiled = sheet && in_sheet(output->request.aovs, (em_aov)a);
        if (!file && !tiled)
            continue;
        em_pipeline_draw_aov(pipeline, (em_aov)a, true, state, &options->frame);
        read_output(output, pipeline);
        char path[4200];
        if (file && em_output_aov_path(frame_path, info->name, path, sizeof path))
            return em_error_set(err, EM_EXIT_OUTPUT, frame_path, 0, 0, "the file name is too long");
        if (file && write_output_png(output, path, info->is_colour && options->frame.srgb, false,
                                     text, err))
            return -1;
        if (tiled)
            em_contact_sheet_put(&output->sheet, tile++, output->pixels, output->bit_depth, info->name);
    }
    return 0;
}

static int write_sheet(em_frame_output *output, long frame, const em_png_text *text,
                       em_error *err)
{
    char path[4096];
    if (em_output_path(output->request.contact_sheet, frame, path, sizeof path))
        return em_error_set(err, EM_EXIT_OUTPUT, output->request.contact_sheet, 0, 0,
                            "the file name is too long");
    em_png_image image = {output->sheet.rgba, output->sheet.width, output->sheet.height, 8, 1,
                          output->request.png_level, output->request.png_filter, 0};
    if (em_make_parent_folders(path, err) || write_png_timed(output, path, &image, text, err))
        return -1;
    output->sheet_written = true;
    return 0;
}

/* PNG output with id AOVs: frame_0007.ids.json beside the frame says what each id is. */
static int write_id_manifest(em_frame_output *output, const char *frame_path, em_error *err)
{
    if (!em_frame_output_writes_ids(output) || !output->id_manifest || output->request.no_write)
        return 0;
    char path[4200];
    size_t length;
    if (em_output_aov_path(frame_path, "ids", path, sizeof path - 8) ||
        (length = strlen(path)) < 4 || strcmp(path + length - 4, ".png") != 0)
        return em_error_set(err, EM_EXIT_OUTPUT, frame_path, 0, 0, "the file name is too long");
    strcpy(path + length - 4, ".json");
    if (refuse_input(output, path, err))
        return -1;
    return em_write_file_atomically(path, output->id_manifest, strlen(output->id_manifest), err);
}

/* ---------------------------------------------------------------- EXR */

/* The header of a frame's EXR: who wrote it, from what, when, and the camera. */
static em_exr_metadata frame_metadata(const em_scene *scene, const em_frame_state *state,
                                      long frame)
{
    em_exr_metadata metadata = {.software = "emerald " EM_VERSION, .scene = scene->file_path,
                                .frame = frame, .time = state->time};
    memcpy(metadata.world_to_camera, state->camera.view, sizeof metadata.world_to_camera);
    memcpy(metadata.world_to_ndc, state->camera.view_projection, sizeof metadata.world_to_ndc);
    return metadata;
}

static void add_rgba_planes(em_exr_plane *planes, int *count, const float *rgba)
{
    static const char *const names[4] = {"R", "G", "B", "A"};
    for (int c = 0; c < 4; c++)
        planes[(*count)++] = (em_exr_plane){names[c], rgba + c, 4, EM_EXR_COLOUR};
}

/* Cryptomatte layers from the instance and material ids just read. */
static void add_cryptomatte_planes(em_frame_output *output, em_exr_plane *planes, int *count)
{
    size_t pixels = (size_t)output->width * output->height;
    const em_aov sources[EM_CRYPTO_LAYERS] = {EM_AOV_INSTANCE, EM_AOV_MATERIAL};
    for (int l = 0; l < EM_CRYPTO_LAYERS; l++) {
        float *values = output->crypto_values + pixels * 4 * (size_t)l;
        em_cryptomatte_fill(output->crypto, l, output->aov_values[sources[l]], 4, pixels, values);
        for (int c = 0; c < EM_CRYPTO_CHANNELS; c++)
            planes[(*count)++] = (em_exr_plane){output->crypto->layers[l].channel_names[c],
                                                values + c, 4, EM_EXR_FLOAT32};
    }
}

static void add_aov_planes(em_frame_output *output, em_pipeline *pipeline,
                           const em_frame_state *state, const em_render_options *options,
                           em_exr_plane *planes, int *count)
{
    for (int a = 0; a < EM_AOV_COUNT; a++) {
        if (!reads_aov(output->request.aovs, (em_aov)a))
            continue;
        const em_aov_info *info = em_aov_describe((em_aov)a);
        em_pipeline_draw_aov(pipeline, (em_aov)a, false, state, &options->frame);
        read_float(output, pipeline, false, output->aov_values[a]);
        for (int c = 0; c < info->channel_count && wants(output->request.aovs, (em_aov)a); c++)
            planes[(*count)++] =
                (em_exr_plane){info->channels[c], output->aov_values[a] + c, 4, info->sample};
    }
    if (wants(output->request.aovs, EM_AOV_CRYPTOMATTE) && output->crypto)
        add_cryptomatte_planes(output, planes, count);
}

/* In a --mode view the EXR's R G B are the chosen buffer's raw values. */
static void view_as_beauty(em_frame_output *output, em_pipeline *pipeline,
                           const em_frame_state *state, const em_render_options *options)
{
    em_aov view = (em_aov)options->frame.view_aov;
    em_pipeline_draw_aov(pipeline, view, false, state, &options->frame);
    float *values = output->aov_values[view];
    read_float(output, pipeline, false, values);
    int channels = em_aov_describe(view)->channel_count;
    size_t pixels = (size_t)output->width * output->height;
    for (size_t i = 0; i < pixels; i++) {
        for (int c = 0; c < 3; c++)
            output->beauty[4 * i + c] = values[4 * i + (channels == 1 ? 0 : c)];
        output->beauty[4 * i + 3] = 1.0f;
    }
}

static int write_exr_frame(em_frame_output *output, em_pipeline *pipeline,
                           const em_frame_state *state, const em_scene *scene,
                           const em_render_options *options, long frame, const char *path,
                           em_error *err)
{
    if (options->frame.mode == EM_MODE_VIEW)
        view_as_beauty(output, pipeline, state, options);
    else
        read_float(output, pipeline, true, output->beauty);
    em_exr_plane planes[EM_EXR_MAX_PLANES_WRITTEN];
    int count = 0;
    add_rgba_planes(planes, &count, output->beauty);
    add_aov_planes(output, pipeline, state, options, planes, &count);
    em_exr_metadata metadata = frame_metadata(scene, state, frame);
    if (em_frame_output_writes_ids(output) && output->id_manifest)
        metadata.attributes[metadata.attribute_count++] =
            (em_exr_attribute){"emerald:ids", output->id_manifest};
    if (wants(output->request.aovs, EM_AOV_CRYPTOMATTE) && output->crypto)
        metadata.attribute_count += em_cryptomatte_attributes(
            output->crypto, metadata.attributes + metadata.attribute_count);
    em_exr_format format = {output->width, output->height, output->request.exr_precision,
                            output->request.exr_compression};
    if (output->request.no_write)
        return 0;
    if (refuse_input(output, path, err))
        return -1;
    return em_write_batch_add_exr(output->batch, path, &format, planes, count, false, &metadata, err);
}

/* ---------------------------------------------------------------- a frame */

static int write_frame_files(em_frame_output *output, em_pipeline *pipeline,
                             const em_frame_state *state, const em_scene *scene,
                             const em_render_options *options, long frame, const char *path,
                             const em_png_text *given_text, em_error *err);

/* ---------------------------------------------------------------- asynchronous frames */

/* Frames of the beauty image alone go through pixel buffers: read back while the next
 * frame renders. AOVs, contact sheets and buffer views take the direct path. */
static bool plain_frame(const em_frame_output *output, const em_render_options *options)
{
    return output->request.aovs == 0 && !output->request.contact_sheet &&
           options->frame.mode != EM_MODE_VIEW;
}

static int add_pending_file(em_frame_output *output, const void *pixels, em_error *err)
{
    if (output->request.no_write)
        return 0;
    if (!output->request.exr) {
        em_png_image image = {pixels, output->width, output->height, output->bit_depth,
                              output->pending.srgb, output->request.png_level,
                              output->request.png_filter, output->pending.alpha};
        return em_write_batch_add_png(output->batch, output->pending.path, &image, true,
                                &output->pending.text, err);
    }
    static const char *const names[4] = {"R", "G", "B", "A"};
    em_exr_plane planes[4];
    for (int c = 0; c < 4; c++)
        planes[c] = (em_exr_plane){names[c], (const float *)pixels + c, 4, EM_EXR_COLOUR};
    em_exr_format format = {output->width, output->height, output->request.exr_precision,
                            output->request.exr_compression};
    return em_write_batch_add_exr(output->batch, output->pending.path, &format, planes, 4, true,
                            &output->pending.metadata, err);
}

/* Takes a free batch for the files of timing row `row`; the report of the batch written
 * before goes to the timer. */
static int open_batch(em_frame_output *output, long row, em_error *err)
{
    em_write_report report;
    if (!(output->batch = em_writer_acquire(&output->writer, &report, err)))
        return -1;
    report_to_timer(output, &report);
    output->batch->row = row;
    return 0;
}

/* Hands the batch to the writer thread, even empty: it carries the row. */
static void submit_batch(em_frame_output *output)
{
    em_writer_submit(&output->writer, output->batch);
    output->batch = NULL;
}

/* Maps the pending frame's pixel buffer and hands its file to the writer. */
static int commit_pending(em_frame_output *output, em_pipeline *pipeline, em_error *err)
{
    if (!output->pending.active)
        return 0;
    output->pending.active = false;
    if (open_batch(output, output->pending.row, err))
        return -1;
    double start = em_wall_seconds();
    const void *pixels = em_pipeline_map_capture(pipeline, output->pending.set);
    int status = pixels ? add_pending_file(output, pixels, err)
                        : em_error_set(err, EM_EXIT_OUTPUT, output->pending.path, 0, 0,
                                       "cannot map the read-back buffer");
    if (pixels)
        em_pipeline_unmap_capture(pipeline, output->pending.set);
    em_timer_add_cpu_row(output->timer, output->pending.row, EM_CPU_READBACK,
                         em_wall_seconds() - start);
    submit_batch(output);
    return status;
}

static int capture_plain_frame(em_frame_output *output, em_pipeline *pipeline,
                               const em_frame_state *state, const em_scene *scene,
                               const em_render_options *options, long frame, const char *path,
                               const em_png_text *text, em_error *err)
{
    if (!output->request.no_write && refuse_input(output, path, err))
        return -1;
    int set = output->next_set;
    double start = em_wall_seconds();
    em_pipeline_capture(pipeline, set, output->request.exr);
    if (output->timer)
        em_timer_add_cpu(output->timer, EM_CPU_READBACK, em_wall_seconds() - start);
    if (commit_pending(output, pipeline, err)) /* the frame before, finished meanwhile */
        return -1;
    output->pending.active = true;
    output->pending.set = set;
    output->pending.row = output->timer ? em_timer_next_row(output->timer) : -1;
    snprintf(output->pending.path, sizeof output->pending.path, "%s", path);
    output->pending.text = *text;
    output->pending.srgb = options->frame.srgb;
    output->pending.alpha = options->frame.transparent && options->frame.mode != EM_MODE_VIEW;
    output->pending.metadata = frame_metadata(scene, state, frame);
    output->next_set ^= 1;
    return 0;
}

int em_frame_output_write(em_frame_output *output, em_pipeline *pipeline,
                          const em_frame_state *state, const em_scene *scene,
                          const em_render_options *options, long frame, em_error *err)
{
    char path[4096];
    if (em_output_path(output->request.pattern, frame, path, sizeof path))
        return em_error_set(err, EM_EXIT_OUTPUT, output->request.pattern, 0, 0,
                            "the file name is too long");
    if (!output->request.no_write && em_make_parent_folders(path, err))
        return -1;
    em_png_text text = {"emerald " EM_VERSION, scene->file_path, frame, state->time};
    if (plain_frame(output, options))
        return capture_plain_frame(output, pipeline, state, scene, options, frame, path, &text, err);
    if (commit_pending(output, pipeline, err)) /* keep frames in order */
        return -1;
    if (open_batch(output, output->timer ? em_timer_next_row(output->timer) : -1, err))
        return -1;
    int status = write_frame_files(output, pipeline, state, scene, options, frame, path, &text, err);
    submit_batch(output);
    return status;
}

static int write_frame_files(em_frame_output *output, em_pipeline *pipeline,
                             const em_frame_state *state, const em_scene *scene,
                             const em_render_options *options, long frame, const char *path,
                             const em_png_text *given_text, em_error *err)
{
    em_png_text text = *given_text;
    bool sheet = sheet_due(output);
    /* The output target holds the beauty now: take it before AOVs overwrite it. */
    if (!output->request.exr || sheet)
        read_output(output, pipeline);
    bool beauty_is_colour = options->frame.mode != EM_MODE_VIEW ||
                            em_aov_describe((em_aov)options->frame.view_aov)->is_colour;
    bool alpha = options->frame.transparent && options->frame.mode != EM_MODE_VIEW;
    if (!output->request.exr &&
        write_output_png(output, path, beauty_is_colour && options->frame.srgb, alpha, &text, err))
        return -1;
    if (sheet)
        em_contact_sheet_put(&output->sheet, 0, output->pixels, output->bit_depth, beauty_label(options));
    if (!output->request.exr && write_id_manifest(output, path, err))
        return -1;
    if (output->request.exr && write_exr_frame(output, pipeline, state, scene, options, frame, path, err))
        return -1;
    if (visualised_aovs(output, pipeline, state, options, path, &text, sheet, err))
        return -1;
    return sheet ? write_sheet(output, frame, &text, err) : 0;
}

void em_frame_output_free(em_frame_output *output)
{
    free(output->pixels);
    free(output->beauty);
    free(output->crypto_values);
    for (int a = 0; a < EM_AOV_COUNT; a++)
        free(output->aov_values[a]);
    em_contact_sheet_free(&output->sheet);
    free(output->inputs);
    em_writer_stop(&output->writer);
    memset(output, 0, sizeof *output);
}
