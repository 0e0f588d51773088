/* exr: OpenEXRCore writing and reading of scanline files as float planes. */
#include "exr.h"

#include "util.h"

#include <openexr.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* OpenEXRCore prints to stderr by default; keep its message for ours instead. */
typedef struct {
    char message[256];
} exr_failure;

static void keep_exr_message(exr_const_context_t context, exr_result_t code, const char *message)
{
    exr_failure *failure = NULL;
    if (exr_get_user_data(context, (void **)&failure) == EXR_ERR_SUCCESS && failure)
        snprintf(failure->message, sizeof failure->message, "%s (%s)", message,
                 exr_get_error_code_as_string(code));
}

static exr_context_initializer_t initializer_for(exr_failure *failure)
{
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    init.error_handler_fn = keep_exr_message;
    init.user_data = failure;
    return init;
}

static const char *failure_text(const exr_failure *failure, exr_result_t code)
{
    return failure->message[0] ? failure->message : exr_get_default_error_message(code);
}

/* ---------------------------------------------------------------- writing */

int em_exr_pixel_type(em_exr_sample sample, em_exr_precision precision)
{
    switch (sample) {
    case EM_EXR_UINT: return EXR_PIXEL_UINT;
    case EM_EXR_FLOAT32: return EXR_PIXEL_FLOAT;
    case EM_EXR_DATA: return precision == EM_EXR_ALL_HALF ? EXR_PIXEL_HALF : EXR_PIXEL_FLOAT;
    default: return precision == EM_EXR_ALL_FLOAT ? EXR_PIXEL_FLOAT : EXR_PIXEL_HALF;
    }
}

static exr_compression_t compression_code(em_exr_compression compression)
{
    switch (compression) {
    case EM_EXR_PIZ: return EXR_COMPRESSION_PIZ;
    case EM_EXR_NONE: return EXR_COMPRESSION_NONE;
    case EM_EXR_DWAA: return EXR_COMPRESSION_DWAA;
    case EM_EXR_DWAB: return EXR_COMPRESSION_DWAB;
    default: return EXR_COMPRESSION_ZIP;
    }
}

static exr_result_t write_metadata(exr_context_t context, const em_exr_metadata *metadata)
{
    exr_attr_m44f_t camera, ndc;
    /* cglm's column-major matrix for column vectors has the memory layout of Imath's
     * row-major M44f for row vectors: the same transform as OpenEXR means it. */
    memcpy(camera.m, metadata->world_to_camera, sizeof camera.m);
    memcpy(ndc.m, metadata->world_to_ndc, sizeof ndc.m);
    exr_result_t rc = exr_attr_set_m44f(context, 0, "worldToCamera", &camera);
    if (rc == EXR_ERR_SUCCESS)
        rc = exr_attr_set_m44f(context, 0, "worldToNDC", &ndc);
    if (rc == EXR_ERR_SUCCESS)
        rc = exr_attr_set_string(context, 0, "software", metadata->software);
    if (rc == EXR_ERR_SUCCESS && metadata->scene)
        rc = exr_attr_set_string(context, 0, "emerald:scene", metadata->scene);
    if (rc == EXR_ERR_SUCCESS)
        rc = exr_attr_set_int(context, 0, "emerald:frame", (int32_t)metadata->frame);
    if (rc == EXR_ERR_SUCCESS)
        rc = exr_attr_set_double(context, 0, "emerald:time", metadata->time);
    for (int i = 0; i < metadata->attribute_count && rc == EXR_ERR_SUCCESS; i++)
        rc = exr_attr_set_string(context, 0, metadata->attributes[i].name,
                                 metadata->attributes[i].value);
    return rc;
}

static exr_result_t define_part(exr_context_t context, const em_exr_format *format,
                                const em_exr_plane *planes, int plane_count,
                                const em_exr_metadata *metadata)
{
    int part = 0;
    exr_result_t rc = exr_add_part(context, "main", EXR_STORAGE_SCANLINE, &part);
    if (rc == EXR_ERR_SUCCESS)
        rc = exr_initialize_required_attr_simple(context, part, format->width, format->height,
                                                 compression_code(format->compression));
    for (int i = 0; i < plane_count && rc == EXR_ERR_SUCCESS; i++)
        rc = exr_add_channel(context, part, planes[i].name,
                             (exr_pixel_type_t)em_exr_pixel_type(planes[i].sample, format->precision),
                             EXR_PERCEPTUALLY_LINEAR, 1, 1);
    if (rc == EXR_ERR_SUCCESS && metadata)
        rc = write_metadata(context, metadata);
    if (rc == EXR_ERR_SUCCESS)
        rc = exr_write_header(context);
    return rc;
}

static const em_exr_plane *plane_named(const em_exr_plane *planes, int count, const char *name)
{
    for (int i = 0; i < count; i++)
        if (strcmp(planes[i].name, name) == 0)
            return &planes[i];
    return NULL;
}

/* Points the encoder's channels (in the file's sorted order) at the rows of this chunk:
 * float planes as they are, UINT ones at their whole numbers (uints[plane index]). */
static void aim_encoder(exr_encode_pipeline_t *encoder, const em_exr_plane *planes, int count,
                        uint32_t *const *uints, int width, int start_y)
{
    for (int c = 0; c < encoder->channel_count; c++) {
        exr_coding_channel_info_t *channel = &encoder->channels[c];
        const em_exr_plane *plane = plane_named(planes, count, channel->channel_name);
        const uint32_t *whole = uints[plane - planes];
        channel->user_bytes_per_element = 4;
        channel->user_data_type = whole ? EXR_PIXEL_UINT : EXR_PIXEL_FLOAT;
        channel->user_pixel_stride = whole ? 4 : plane->stride * 4;
        channel->user_line_stride = whole ? 4 * width : plane->stride * 4 * width;
        channel->encode_from_ptr =
            whole ? (const uint8_t *)(whole + (size_t)start_y * width)
                  : (const uint8_t *)(plane->values + (size_t)start_y * width * plane->stride);
    }
}

/* The UINT planes as packed whole numbers (NULL for the others). Returns -1 when memory
 * runs out. */
static int convert_uint_planes(const em_exr_format *format, const em_exr_plane *planes,
                               int count, uint32_t **uints)
{
    size_t pixels = (size_t)format->width * format->height;
    for (int p = 0; p < count; p++) {
        uints[p] = NULL;
        if (planes[p].sample != EM_EXR_UINT)
            continue;
        if (!(uints[p] = malloc(pixels * sizeof(uint32_t))))
            return -1;
        for (size_t i = 0; i < pixels; i++) {
            float v = planes[p].values[i * (size_t)planes[p].stride];
            uints[p][i] = v > 0.0f ? (uint32_t)(v + 0.5f) : 0u;
        }
    }
    return 0;
}

static exr_result_t write_pixels(exr_context_t context, const em_exr_format *format,
                                 const em_exr_plane *planes, int plane_count,
                                 uint32_t *const *uints)
{
    int32_t rows_per_chunk = 1;
    exr_result_t rc = exr_get_scanlines_per_chunk(context, 0, &rows_per_chunk);
    exr_encode_pipeline_t encoder;
    memset(&encoder, 0, sizeof encoder);
    bool initialised = false;
    for (int y = 0; y < format->height && rc == EXR_ERR_SUCCESS; y += rows_per_chunk) {
        exr_chunk_info_t chunk;
        rc = exr_write_scanline_chunk_info(context, 0, y, &chunk);
        if (rc != EXR_ERR_SUCCESS)
            break;
        rc = initialised ? exr_encoding_update(context, 0, &chunk, &encoder)
                         : exr_encoding_initialize(context, 0, &chunk, &encoder);
        if (rc != EXR_ERR_SUCCESS)
            break;
        aim_encoder(&encoder, planes, plane_count, uints, format->width, y);
        if (!initialised) {
            initialised = true;
            rc = exr_encoding_choose_default_routines(context, 0, &encoder);
        }
        if (rc == EXR_ERR_SUCCESS)
            rc = exr_encoding_run(context, 0, &encoder);
    }
    if (initialised)
        exr_encoding_destroy(context, &encoder);
    return rc;
}

int em_exr_write(const char *path, const em_exr_format *format, const em_exr_plane *planes,
                 int plane_count, const em_exr_metadata *metadata, em_error *err)
{
    char temporary[EM_PATH_MAX + 32];
    em_temp_path(path, temporary, sizeof temporary);
    exr_failure failure = {{0}};
    exr_context_initializer_t init = initializer_for(&failure);
    exr_context_t context = NULL;
    uint32_t *uints[EM_EXR_MAX_PLANES_WRITTEN] = {NULL};
    if (plane_count > EM_EXR_MAX_PLANES_WRITTEN)
        return em_error_set(err, EM_EXIT_OUTPUT, path, 0, 0, "too many EXR channels");
    exr_result_t rc = convert_uint_planes(format, planes, plane_count, uints)
                          ? EXR_ERR_OUT_OF_MEMORY
                          : exr_start_write(&context, temporary, EXR_WRITE_FILE_DIRECTLY, &init);
    if (rc == EXR_ERR_SUCCESS)
        rc = define_part(context, format, planes, plane_count, metadata);
    if (rc == EXR_ERR_SUCCESS)
        rc = write_pixels(context, format, planes, plane_count, uints);
    exr_result_t finished = context ? exr_finish(&context) : EXR_ERR_SUCCESS;
    for (int p = 0; p < plane_count; p++)
        free(uints[p]);
    if (rc == EXR_ERR_SUCCESS)
        rc = finished;
    if (rc != EXR_ERR_SUCCESS) {
        remove(temporary);
        return em_error_set(err, EM_EXIT_OUTPUT, path, 0, 0, "cannot write: %s",
                            failure_text(&failure, rc));
    }
    return em_commit_temp(temporary, path, err);
}

/* ---------------------------------------------------------------- what the library can do */

static int64_t discard_bytes(exr_const_context_t context, void *user_data, const void *buffer,
                             uint64_t size, uint64_t offset, exr_stream_error_func_ptr_t on_error)
{
    (void)context, (void)user_data, (void)buffer, (void)offset, (void)on_error;
    return (int64_t)size;
}

bool em_exr_can_compress(em_exr_compression compression)
{
    /* OpenEXRCore 3.1 declares DWAA/DWAB but cannot encode them: encode one pixel into
     * nothing and see. */
    exr_failure failure = {{0}};
    exr_context_initializer_t init = initializer_for(&failure);
    init.write_fn = discard_bytes;
    exr_context_t context = NULL;
    float value = 0.5f;
    em_exr_plane plane = {"R", &value, 1, EM_EXR_COLOUR};
    em_exr_format format = {1, 1, EM_EXR_MIXED, compression};
    uint32_t *no_uints[1] = {NULL};
    exr_result_t rc = exr_start_write(&context, "probe.exr", EXR_WRITE_FILE_DIRECTLY, &init);
    if (rc == EXR_ERR_SUCCESS)
        rc = define_part(context, &format, &plane, 1, NULL);
    if (rc == EXR_ERR_SUCCESS)
        rc = write_pixels(context, &format, &plane, 1, no_uints);
    if (context)
        exr_finish(&context);
    return rc == EXR_ERR_SUCCESS;
}

/* ---------------------------------------------------------------- reading */

static int allocate_channels(exr_const_context_t context, em_image *image)
{
    const exr_attr_chlist_t *list = NULL;
    if (exr_get_channels(context, 0, &list) != EXR_ERR_SUCCESS || !list)
        return -1;
    image->channels = calloc((size_t)(list->num_channels ? list->num_channels : 1), sizeof *image->channels);
    if (!image->channels)
        return -1;
    for (int c = 0; c < list->num_channels; c++) {
        em_image_channel *channel = &image->channels[c];
        snprintf(channel->name, sizeof channel->name, "%s", list->entries[c].name.str);
        channel->values = calloc((size_t)image->width * image->height, sizeof(float));
        image->channel_count = c + 1;
        if (!channel->values || list->entries[c].x_sampling != 1 || list->entries[c].y_sampling != 1)
            return -1;
    }
    return 0;
}

static void aim_decoder(exr_decode_pipeline_t *decoder, em_image *image, int row)
{
    for (int c = 0; c < decoder->channel_count; c++) {
        exr_coding_channel_info_t *channel = &decoder->channels[c];
        float *values = NULL;
        for (int i = 0; i < image->channel_count; i++)
            if (strcmp(image->channels[i].name, channel->channel_name) == 0)
                values = image->channels[i].values;
        channel->user_bytes_per_element = 4;
        channel->user_data_type = EXR_PIXEL_FLOAT;
        channel->user_pixel_stride = 4;
        channel->user_line_stride = 4 * image->width;
        channel->decode_to_ptr = (uint8_t *)(values + (size_t)row * image->width);
    }
}

static exr_result_t read_pixels(exr_const_context_t context, const exr_attr_box2i_t *window,
                                em_image *image)
{
    int32_t rows_per_chunk = 1;
    exr_result_t rc = exr_get_scanlines_per_chunk(context, 0, &rows_per_chunk);
    exr_decode_pipeline_t decoder;
    memset(&decoder, 0, sizeof decoder);
    bool initialised = false;
    for (int y = window->min.y; y <= window->max.y && rc == EXR_ERR_SUCCESS; y += rows_per_chunk) {
        exr_chunk_info_t chunk;
        rc = exr_read_scanline_chunk_info(context, 0, y, &chunk);
        if (rc != EXR_ERR_SUCCESS)
            break;
        rc = initialised ? exr_decoding_update(context, 0, &chunk, &decoder)
                         : exr_decoding_initialize(context, 0, &chunk, &decoder);
        if (rc != EXR_ERR_SUCCESS)
            break;
        aim_decoder(&decoder, image, chunk.start_y - window->min.y);
        if (!initialised) {
            initialised = true;
            rc = exr_decoding_choose_default_routines(context, 0, &decoder);
        }
        if (rc == EXR_ERR_SUCCESS)
            rc = exr_decoding_run(context, 0, &decoder);
    }
    if (initialised)
        exr_decoding_destroy(context, &decoder);
    return rc;
}

static int read_opened(exr_context_t context, const char *path, em_image *image,
                       exr_failure *failure, em_error *err)
{
    exr_storage_t storage;
    exr_attr_box2i_t window;
    if (exr_get_storage(context, 0, &storage) != EXR_ERR_SUCCESS || storage != EXR_STORAGE_SCANLINE)
        return em_error_set(err, EM_EXIT_INPUT, path, 0, 0,
                            "only scanline EXR files can be read (this one is tiled or deep)");
    if (exr_get_data_window(context, 0, &window) != EXR_ERR_SUCCESS)
        return em_error_set(err, EM_EXIT_INPUT, path, 0, 0, "no data window");
    image->width = window.max.x - window.min.x + 1;
    image->height = window.max.y - window.min.y + 1;
    if (image->width <= 0 || image->height <= 0 || allocate_channels(context, image))
        return em_error_set(err, EM_EXIT_INPUT, path, 0, 0,
                            "unsupported channel layout or out of memory");
    exr_result_t rc = read_pixels(context, &window, image);
    if (rc != EXR_ERR_SUCCESS)
        return em_error_set(err, EM_EXIT_INPUT, path, 0, 0, "cannot decode: %s",
                            failure_text(failure, rc));
    return 0;
}

int em_exr_read(const char *path, em_image *image, em_error *err)
{
    memset(image, 0, sizeof *image);
    exr_failure failure = {{0}};
    exr_context_initializer_t init = initializer_for(&failure);
    exr_context_t context = NULL;
    exr_result_t rc = exr_start_read(&context, path, &init);
    int status;
    if (rc != EXR_ERR_SUCCESS)
        status = em_error_set(err, EM_EXIT_INPUT, path, 0, 0, "cannot read as EXR: %s",
                              failure_text(&failure, rc));
    else
        status = read_opened(context, path, image, &failure, err);
    if (context)
        exr_finish(&context);
    if (status)
        em_image_free(image);
    return status;
}

