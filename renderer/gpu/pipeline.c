/* pipeline: render targets and the passes of a frame. */
#include "pipeline.h"

#include <stdlib.h>
#include <string.h>

#include "gbuffer.h"
#include "gl_util.h"
#include "ssao_kernel.h"
#include "util.h"

/* ---------------------------------------------------------------- targets */

static GLuint framebuffer_with(const GLuint *colors, int color_count, GLuint depth)
{
    GLuint fbo;
    glCreateFramebuffers(1, &fbo);
    GLenum draw_buffers[5];
    for (int i = 0; i < color_count; i++) {
        glNamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT0 + i, colors[i], 0);
        draw_buffers[i] = GL_COLOR_ATTACHMENT0 + i;
    }
    if (depth)
        glNamedFramebufferTexture(fbo, GL_DEPTH_ATTACHMENT, depth, 0);
    glNamedFramebufferDrawBuffers(fbo, color_count, draw_buffers);
    return fbo;
}

/* The G-buffer: view depth, normal, albedo, then ids and motion (only in the one used
 * when a frame writes them; GL_NONE in the other), then emission, at the locations of
 * geometry.frag. */
static GLuint gbuffer_framebuffer(const em_pipeline *p, bool ids)
{
    GLuint colors[EM_GBUFFER_TARGETS] = {p->view_depth_texture, p->normal_texture,
                                         p->albedo_texture, ids ? p->ids_texture : 0,
                                         ids ? p->motion_texture : 0, p->emission_texture};
    GLenum draw_buffers[EM_GBUFFER_TARGETS];
    GLuint fbo;
    glCreateFramebuffers(1, &fbo);
    for (int i = 0; i < EM_GBUFFER_TARGETS; i++) {
        if (colors[i])
            glNamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT0 + i, colors[i], 0);
        draw_buffers[i] = colors[i] ? GL_COLOR_ATTACHMENT0 + (GLenum)i : GL_NONE;
    }
    glNamedFramebufferTexture(fbo, GL_DEPTH_ATTACHMENT, p->depth_texture, 0);
    glNamedFramebufferDrawBuffers(fbo, EM_GBUFFER_TARGETS, draw_buffers);
    return fbo;
}

static int create_targets(em_pipeline *p, em_error *err)
{
    int w = p->width, h = p->height;
    p->view_depth_texture = em_gl_texture(EM_GBUFFER_VIEW_DEPTH_FORMAT, w, h);
    p->normal_texture = em_gl_texture(EM_GBUFFER_NORMAL_FORMAT, w, h);
    p->albedo_texture = em_gl_texture(GL_RGBA8, w, h);
    p->depth_texture = em_gl_texture(GL_DEPTH_COMPONENT32F, w, h);
    p->hdr_texture = em_gl_texture(GL_RGBA16F, w, h);
    static const float no_emission[4] = {0, 0, 0, 1}; /* and the material's occlusion 1 */
    p->no_emission_texture = em_gl_texture(GL_RGBA16F, 1, 1);
    glTextureSubImage2D(p->no_emission_texture, 0, 0, 0, 1, 1, GL_RGBA, GL_FLOAT, no_emission);
    int ow = p->out_width, oh = p->out_height;
    p->output_texture = em_gl_texture(p->bit_depth == 16 ? GL_RGBA16 : GL_RGBA8, ow, oh);
    if (p->ssaa > 1) {
        p->filtered_texture = em_gl_texture(GL_RGBA32F, ow, oh);
        p->filtered_fbo = framebuffer_with(&p->filtered_texture, 1, 0);
    }

    p->gbuffer_fbo = gbuffer_framebuffer(p, false);
    p->hdr_fbo = framebuffer_with(&p->hdr_texture, 1, p->depth_texture);
    /* with the G-buffer's depth where it is the same size: the resolve skips the
     * background (passes.c) */
    p->output_fbo = framebuffer_with(&p->output_texture, 1, p->ssaa > 1 ? 0 : p->depth_texture);
    em_resolved_background *b = &p->resolved_background;
    b->hdr_texture = em_gl_texture(GL_RGBA16F, 1, 1);
    b->hdr_fbo = framebuffer_with(&b->hdr_texture, 1, 0);
    b->texture = em_gl_texture(p->bit_depth == 16 ? GL_RGBA16 : GL_RGBA8, 1, 1);
    b->fbo = framebuffer_with(&b->texture, 1, 0);
    if (em_gl_check_framebuffer(p->gbuffer_fbo, "G-buffer", err) ||
        em_gl_check_framebuffer(p->hdr_fbo, "HDR", err) ||
        em_gl_check_framebuffer(p->output_fbo, "output", err) ||
        (p->filtered_fbo && em_gl_check_framebuffer(p->filtered_fbo, "filtered HDR", err)))
        return -1;
    return 0;
}

/* The id, motion, AOV, emission and full-size AO targets are made when a frame first
 * needs them: at 1280x720 they are 55 MB that llvmpipe zeroes when it makes them (and
 * this VM faults in, about 0.1 s of a one-image run) and that would stay resident in
 * every other render. Their formats are ones GL 4.5 requires to be renderable, so the
 * framebuffers are complete. */
void em_pipeline_need_id_targets(em_pipeline *p)
{
    if (p->gbuffer_ids_fbo)
        return;
    p->ids_texture = em_gl_texture(GL_RGBA32UI, p->width, p->height);
    p->motion_texture = em_gl_texture(GL_RG32F, p->width, p->height);
    p->gbuffer_ids_fbo = gbuffer_framebuffer(p, true);
}

void em_pipeline_need_emission_target(em_pipeline *p)
{
    if (p->emission_texture)
        return;
    p->emission_texture = em_gl_texture(GL_RGBA16F, p->width, p->height);
    glDeleteFramebuffers(1, &p->gbuffer_fbo);
    p->gbuffer_fbo = gbuffer_framebuffer(p, false);
    if (p->gbuffer_ids_fbo) {
        glDeleteFramebuffers(1, &p->gbuffer_ids_fbo);
        p->gbuffer_ids_fbo = gbuffer_framebuffer(p, true);
    }
}

void em_pipeline_need_full_ao_targets(em_pipeline *p)
{
    if (p->ao_fbo)
        return;
    p->ao_texture = em_gl_texture(GL_R16F, p->width, p->height);
    p->ao_blurred_texture = em_gl_texture(GL_R16F, p->width, p->height);
    /* with the G-buffer's depth: the AO passes skip the background (ao_pass.h) */
    p->ao_fbo = framebuffer_with(&p->ao_texture, 1, p->depth_texture);
    p->blur_fbo = framebuffer_with(&p->ao_blurred_texture, 1, p->depth_texture);
}

void em_pipeline_need_aov_target(em_pipeline *p)
{
    if (p->aov_fbo)
        return;
    p->aov_texture = em_gl_texture(GL_RGBA32F, p->out_width, p->out_height);
    p->aov_fbo = framebuffer_with(&p->aov_texture, 1, 0);
}

int em_pipeline_tile_columns(const em_pipeline *p)
{
    return (p->width + EM_LIGHT_TILE_SIZE - 1) / EM_LIGHT_TILE_SIZE;
}

int em_pipeline_tile_rows(const em_pipeline *p)
{
    return (p->height + EM_LIGHT_TILE_SIZE - 1) / EM_LIGHT_TILE_SIZE;
}

/* The tile light masks' size (the layout: shaders/tile_lights.glsl) for as many lights as
 * the light buffer holds (each frame's lights in view are at most those). */
static GLsizeiptr tile_light_mask_bytes(const em_pipeline *p)
{
    GLsizeiptr tiles = (GLsizeiptr)em_pipeline_tile_columns(p) * em_pipeline_tile_rows(p);
    GLsizeiptr words = (p->light_capacity + 31) / 32, summaries = (words + 31) / 32;
    return tiles * (summaries + words) * (GLsizeiptr)sizeof(GLuint);
}

/* Refuses, before anything is uploaded, a scene whose lights the tiled pass could not
 * keep a mask of at this size. */
static int check_tile_light_masks(const em_pipeline *p, em_error *err)
{
    GLint limit = 0;
    glGetIntegerv(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &limit);
    GLsizeiptr bytes = tile_light_mask_bytes(p);
    if (bytes <= limit)
        return 0;
    return em_error_set(err, EM_EXIT_USAGE, NULL, 0, 0,
                        "--size %dx%d: %ld lights need %ld bytes of tile light masks for "
                        "the tiled lighting pass, over GL_MAX_SHADER_STORAGE_BLOCK_SIZE "
                        "(%d); render smaller or with fewer lights",
                        p->out_width, p->out_height, p->light_capacity, (long)bytes, limit);
}

void em_pipeline_need_tile_light_masks(em_pipeline *p)
{
    if (p->tile_light_masks)
        return;
    glCreateBuffers(1, &p->tile_light_masks);
    glNamedBufferStorage(p->tile_light_masks, tile_light_mask_bytes(p), NULL, 0);
}

static void create_ssao_data(em_pipeline *p, int samples)
{
    float kernel[EM_MAX_SSAO_SAMPLES][3], noise[EM_SSAO_NOISE_SIZE * EM_SSAO_NOISE_SIZE][3];
    em_ssao_generate(samples, kernel, noise);
    em_programs_set_ssao_kernel(&p->programs, kernel, samples);
    glCreateTextures(GL_TEXTURE_2D, 1, &p->noise_texture);
    glTextureStorage2D(p->noise_texture, 1, GL_RGBA32F, EM_SSAO_NOISE_SIZE, EM_SSAO_NOISE_SIZE);
    float rgba[EM_SSAO_NOISE_SIZE * EM_SSAO_NOISE_SIZE][4];
    for (int i = 0; i < EM_SSAO_NOISE_SIZE * EM_SSAO_NOISE_SIZE; i++)
        memcpy(rgba[i], (float[4]){noise[i][0], noise[i][1], noise[i][2], 0.0f}, sizeof rgba[i]);
    glTextureSubImage2D(p->noise_texture, 0, 0, 0, EM_SSAO_NOISE_SIZE, EM_SSAO_NOISE_SIZE, GL_RGBA,
                        GL_FLOAT, rgba);
    glTextureParameteri(p->noise_texture, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(p->noise_texture, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTextureParameteri(p->noise_texture, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTextureParameteri(p->noise_texture, GL_TEXTURE_WRAP_T, GL_REPEAT);
}

_Static_assert(sizeof(em_light) == EM_LIGHT_TEXELS * 4 * sizeof(float),
               "a light is EM_LIGHT_TEXELS RGBA32F texels (shaders/shading.glsl)");

/* Refuses, before anything is uploaded, more lights than the buffer texture the shaders
 * read them through can hold (OpenGL 4.5 guarantees 65536 texels: 32768 lights). */
static int check_light_texels(const em_pipeline *p, em_error *err)
{
    GLint limit = 0;
    glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &limit);
    if (p->light_capacity * EM_LIGHT_TEXELS <= limit)
        return 0;
    return em_error_set(err, EM_EXIT_USAGE, NULL, 0, 0,
                        "%ld lights are more than this OpenGL can shade: "
                        "GL_MAX_TEXTURE_BUFFER_SIZE is %d texels, %d per light",
                        p->light_capacity, limit, EM_LIGHT_TEXELS);
}

/* The light buffer, for as many lights as the scene has (each frame's lights in view are
 * at most those), and the buffer texture the shaders read it through. */
static void create_light_buffer(em_pipeline *p)
{
    glCreateBuffers(1, &p->light_buffer);
    glNamedBufferStorage(p->light_buffer, (GLsizeiptr)sizeof(em_light) * p->light_capacity, NULL,
                         GL_DYNAMIC_STORAGE_BIT);
    glCreateTextures(GL_TEXTURE_BUFFER, 1, &p->light_texture);
    glTextureBuffer(p->light_texture, GL_RGBA32F, p->light_buffer);
}

int em_pipeline_create(em_pipeline *p, const em_renderer_desc *given, em_assets *assets,
                       int max_lights, em_error *err)
{
    memset(p, 0, sizeof *p);
    em_renderer_desc desc = em_renderer_desc_resolve(given);
    p->ssaa = desc.ssaa > 1 ? desc.ssaa : 1;
    p->out_width = desc.width;
    p->out_height = desc.height;
    p->width = desc.width * p->ssaa;
    p->height = desc.height * p->ssaa;
    p->bit_depth = desc.bit_depth;
    em_programs_init(&p->programs); /* each program is built when a frame first uses it */
    p->light_capacity = max_lights > 0 ? max_lights : 1;
    p->fragment_lit_count = -1;
    if (check_tile_light_masks(p, err) || check_light_texels(p, err))
        return -1;
    /* The upload stage: the scene, then the targets. In that order the decoded images,
     * freed as they are uploaded, never coexist with the targets: on Sponza at 1280x720
     * the peak is then that of the finished upload. */
    double start = em_wall_seconds();
    if (em_gpu_scene_upload(&p->gpu, assets, !given->keep_cpu_data, err) ||
        em_ao_pass_create(&p->ao_pass, p->width, p->height, &p->programs.book, err) ||
        create_targets(p, err))
        return -1;
    create_ssao_data(p, desc.ssao_samples);
    glCreateVertexArrays(1, &p->empty_vertex_array);
    const char *renderer = (const char *)glGetString(GL_RENDERER);
    p->chunks.enabled = renderer && strstr(renderer, "llvmpipe");
    glCreateBuffers(1, &p->camera_buffer);
    glNamedBufferStorage(p->camera_buffer, sizeof(em_camera_block), NULL, GL_DYNAMIC_STORAGE_BIT);
    create_light_buffer(p);
    em_stage_add(&p->stages, EM_STAGE_UPLOAD, start, em_wall_seconds());
    return em_gl_check_errors("pipeline set-up", err);
}

/* ---------------------------------------------------------------- a frame */

void em_pipeline_render(em_pipeline *p, const em_pass_inputs *in, em_timer *timer)
{
    int count;
    const em_pass *passes = em_passes(&count);
    p->lit_by = EM_LIGHTING_AUTO; /* set by the lighting pass, where it runs */
    p->lights_unrolled = false;
    p->lighting_resolved = false;
    em_gbuffer_upload_camera(p->camera_buffer, &in->state->camera, p->width, p->height);
    bool drew = false; /* in the current slot */
    for (int i = 0; i < count; i++) {
        if (passes[i].runs(in))
            drew = passes[i].run(p, in) || drew;
        /* a slot ends with the last of its passes; skipped ones keep the rows aligned */
        if (i + 1 == count || passes[i + 1].slot != passes[i].slot) {
            em_timer_mark(timer, passes[i].slot, drew);
            drew = false;
        }
    }
}

void em_pipeline_draw_aov(em_pipeline *p, em_aov aov, bool visualise,
                          const em_frame_state *state, const em_frame_params *params)
{
    em_gbuffer_upload_camera(p->camera_buffer, &state->camera, p->width, p->height);
    em_pass_draw_aov(p, aov, visualise, state, params);
}

/* ---------------------------------------------------------------- read-back */


static void read_target(const em_pipeline *p, GLuint fbo, GLenum type, size_t sample_bytes,
                        void *pixels)
{
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, p->out_width, p->out_height, GL_RGBA, type, pixels);
    em_flip_rows(pixels, (size_t)p->out_width * 4 * sample_bytes, p->out_height);
}

void em_pipeline_read_output(em_pipeline *p, void *pixels)
{
    if (p->bit_depth == 16)
        read_target(p, p->output_fbo, GL_UNSIGNED_SHORT, 2, pixels);
    else
        read_target(p, p->output_fbo, GL_UNSIGNED_BYTE, 1, pixels);
}

/* The HDR image at the file size: filtered when it was rendered larger. */
static GLuint hdr_source(const em_pipeline *p)
{
    return p->ssaa > 1 ? p->filtered_fbo : p->hdr_fbo;
}

void em_pipeline_read_float(em_pipeline *p, bool hdr, float *rgba)
{
    if (!hdr)
        em_pipeline_need_aov_target(p); /* an AOV never drawn reads as zeros */
    read_target(p, hdr ? hdr_source(p) : p->aov_fbo, GL_FLOAT, sizeof(float), rgba);
}

void em_pipeline_capture(em_pipeline *p, int set, bool hdr)
{
    size_t sample_bytes = hdr ? sizeof(float) : (p->bit_depth == 16 ? 2 : 1);
    GLsizeiptr bytes = (GLsizeiptr)((size_t)p->out_width * p->out_height * 4 * sample_bytes);
    if (!p->pack_buffers[set])
        glCreateBuffers(1, &p->pack_buffers[set]);
    if (p->pack_sizes[set] < bytes) { /* once: frames keep their size */
        glNamedBufferData(p->pack_buffers[set], bytes, NULL, GL_STREAM_READ);
        p->pack_sizes[set] = bytes;
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, hdr ? hdr_source(p) : p->output_fbo);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, p->pack_buffers[set]);
    GLenum type = hdr ? GL_FLOAT : (p->bit_depth == 16 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_BYTE);
    glReadPixels(0, 0, p->out_width, p->out_height, GL_RGBA, type, NULL);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
}

const void *em_pipeline_map_capture(em_pipeline *p, int set)
{
    return glMapNamedBufferRange(p->pack_buffers[set], 0, p->pack_sizes[set], GL_MAP_READ_BIT);
}

void em_pipeline_unmap_capture(em_pipeline *p, int set)
{
    glUnmapNamedBuffer(p->pack_buffers[set]);
}

void em_pipeline_destroy(em_pipeline *p)
{
    em_gpu_scene_free(&p->gpu);
    GLuint textures[] = {p->view_depth_texture, p->normal_texture, p->albedo_texture,
                         p->emission_texture, p->no_emission_texture, p->depth_texture,
                         p->ao_texture,
                         p->ao_blurred_texture, p->hdr_texture, p->output_texture,
                         p->aov_texture, p->noise_texture, p->filtered_texture,
                         p->ids_texture, p->motion_texture};
    glDeleteTextures(sizeof textures / sizeof textures[0], textures);
    const em_resolved_background *b = &p->resolved_background;
    GLuint background_textures[] = {b->hdr_texture, b->texture};
    glDeleteTextures(2, background_textures);
    GLuint framebuffers[] = {p->gbuffer_fbo, p->gbuffer_ids_fbo, p->ao_fbo, p->blur_fbo,
                             p->hdr_fbo, p->output_fbo, p->aov_fbo, p->filtered_fbo,
                             b->hdr_fbo, b->fbo};
    glDeleteFramebuffers(sizeof framebuffers / sizeof framebuffers[0], framebuffers);
    glDeleteBuffers(1, &p->light_buffer);
    glDeleteBuffers(1, &p->camera_buffer);
    glDeleteTextures(1, &p->light_texture);
    glDeleteBuffers(1, &p->tile_light_masks);
    glDeleteBuffers(2, p->pack_buffers);
    glDeleteVertexArrays(1, &p->empty_vertex_array);
    glDeleteSync(p->chunks.last);
    em_programs_destroy(&p->programs);
    em_ao_pass_destroy(&p->ao_pass);
    memset(p, 0, sizeof *p);
}
