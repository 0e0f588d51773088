/* pipeline: render targets and the passes of a frame. */
#include "pipeline.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gl_util.h"
#include "ssao_kernel.h"

/* ---------------------------------------------------------------- targets */

static GLuint framebuffer_with(const GLuint *colors, int color_count, GLuint depth)
{
    GLuint fbo;
    glCreateFramebuffers(1, &fbo);
    GLenum draw_buffers[4];
    for (int i = 0; i < color_count; i++) {
        glNamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT0 + i, colors[i], 0);
        draw_buffers[i] = GL_COLOR_ATTACHMENT0 + i;
    }
    if (depth)
        glNamedFramebufferTexture(fbo, GL_DEPTH_ATTACHMENT, depth, 0);
    glNamedFramebufferDrawBuffers(fbo, color_count, draw_buffers);
    return fbo;
}

static int create_targets(em_pipeline *p, em_error *err)
{
    int w = p->width, h = p->height;
    p->position_texture = em_gl_texture(GL_RGBA32F, w, h);
    p->normal_texture = em_gl_texture(GL_RGBA16F, w, h);
    p->albedo_texture = em_gl_texture(GL_SRGB8_ALPHA8, w, h);
    p->depth_texture = em_gl_texture(GL_DEPTH_COMPONENT32F, w, h);
    p->ao_texture = em_gl_texture(GL_R16F, w, h);
    p->ao_blurred_texture = em_gl_texture(GL_R16F, w, h);
    p->hdr_texture = em_gl_texture(GL_RGBA16F, w, h);
    p->output_texture = em_gl_texture(p->bit_depth == 16 ? GL_RGBA16 : GL_RGBA8, w, h);
    p->aov_texture = em_gl_texture(GL_RGBA32F, w, h);

    GLuint gbuffer[3] = {p->position_texture, p->normal_texture, p->albedo_texture};
    p->gbuffer_fbo = framebuffer_with(gbuffer, 3, p->depth_texture);
    p->ao_fbo = framebuffer_with(&p->ao_texture, 1, 0);
    p->blur_fbo = framebuffer_with(&p->ao_blurred_texture, 1, 0);
    p->hdr_fbo = framebuffer_with(&p->hdr_texture, 1, p->depth_texture);
    p->output_fbo = framebuffer_with(&p->output_texture, 1, 0);
    p->aov_fbo = framebuffer_with(&p->aov_texture, 1, 0);
    if (em_gl_check_framebuffer(p->gbuffer_fbo, "G-buffer", err) ||
        em_gl_check_framebuffer(p->ao_fbo, "SSAO", err) ||
        em_gl_check_framebuffer(p->blur_fbo, "SSAO blur", err) ||
        em_gl_check_framebuffer(p->hdr_fbo, "HDR", err) ||
        em_gl_check_framebuffer(p->output_fbo, "output", err) ||
        em_gl_check_framebuffer(p->aov_fbo, "AOV", err))
        return -1;
    return 0;
}

static void create_ssao_data(em_pipeline *p, int samples)
{
    float noise[EM_SSAO_NOISE_SIZE * EM_SSAO_NOISE_SIZE][3];
    em_ssao_generate(samples, p->kernel, noise);
    p->kernel_samples = samples;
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

int em_pipeline_create(em_pipeline *p, const em_render_options *options,
                       const em_assets *assets, int max_lights, em_error *err)
{
    memset(p, 0, sizeof *p);
    p->width = options->width;
    p->height = options->height;
    p->bit_depth = options->bit_depth;
    if (em_programs_build(&p->programs, err) || em_ao_pass_create(&p->ao_pass, p->width, p->height, err) ||
        create_targets(p, err))
        return -1;
    create_ssao_data(p, options->ssao_samples);
    glCreateVertexArrays(1, &p->empty_vertex_array);
    p->light_buffer_capacity = (GLsizeiptr)sizeof(em_light) * (max_lights > 0 ? max_lights : 1);
    glCreateBuffers(1, &p->light_buffer);
    glNamedBufferStorage(p->light_buffer, p->light_buffer_capacity, NULL, GL_DYNAMIC_STORAGE_BIT);
    if (em_gpu_scene_upload(&p->gpu, assets, err))
        return -1;
    /* Writes to the sRGB albedo target are encoded, reads decoded; other targets are
     * linear formats and unaffected. */
    glEnable(GL_FRAMEBUFFER_SRGB);
    return em_gl_check_errors("pipeline set-up", err);
}

/* ---------------------------------------------------------------- surface passes */

static void set_material(const em_pipeline *p, const em_material_uniforms *u,
                         const em_model *model, int material_index)
{
    static const em_material default_material = {EM_NO_IMAGE, EM_NO_IMAGE, EM_NO_IMAGE,
                                                 {1, 1, 1}, 86.0f / 3.0f};
    const em_material *m =
        material_index >= 0 ? &model->materials[material_index] : &default_material;
    glUniform1i(u->has_diffuse_map, m->diffuse_image != EM_NO_IMAGE);
    glUniform1i(u->has_specular_map, m->specular_image != EM_NO_IMAGE);
    glUniform1i(u->has_normal_map, m->normal_image != EM_NO_IMAGE);
    glUniform3fv(u->diffuse_color, 1, m->diffuse_color);
    glUniform1f(u->shininess, m->shininess);
    if (m->diffuse_image != EM_NO_IMAGE)
        glBindTextureUnit(EM_UNIT_DIFFUSE_MAP, p->gpu.srgb_textures[m->diffuse_image]);
    if (m->specular_image != EM_NO_IMAGE)
        glBindTextureUnit(EM_UNIT_SPECULAR_MAP, p->gpu.linear_textures[m->specular_image]);
    if (m->normal_image != EM_NO_IMAGE)
        glBindTextureUnit(EM_UNIT_NORMAL_MAP, p->gpu.linear_textures[m->normal_image]);
}

static void draw_mesh(const em_pipeline *p, int model_index, int mesh_index)
{
    const em_gpu_model *gpu_model = &p->gpu.models[model_index];
    const em_gpu_mesh *mesh = &gpu_model->meshes[mesh_index];
    glBindVertexArray(gpu_model->vertex_array);
    glDrawElementsBaseVertex(GL_TRIANGLES, mesh->index_count, GL_UNSIGNED_INT,
                             (const void *)(sizeof(unsigned) * (size_t)mesh->first_index),
                             mesh->base_vertex);
}

/* Draws every visible lit mesh with the bound program (geometry or forward). */
static void draw_lit_meshes(const em_pipeline *p, const em_material_uniforms *u,
                            const em_assets *assets, const em_frame_state *state)
{
    glUniformMatrix4fv(u->view_projection, 1, GL_FALSE, (const float *)state->camera.view_projection);
    for (int d = 0; d < state->lit_draw_count; d++) {
        em_draw_item item = state->lit_draws[d];
        int model_index = assets->instance_model[item.instance];
        const em_model *model = &assets->models[model_index];
        mat4 model_matrix, normal4;
        mat3 normal_matrix;
        glm_mat4_copy(state->instance_matrices[item.instance], model_matrix);
        glm_mat4_inv(model_matrix, normal4);
        glm_mat4_transpose(normal4);
        glm_mat4_pick3(normal4, normal_matrix);
        glUniformMatrix4fv(u->model, 1, GL_FALSE, (const float *)model_matrix);
        glUniformMatrix3fv(u->normal_matrix, 1, GL_FALSE, (const float *)normal_matrix);
        set_material(p, u, model, model->meshes[item.mesh].material);
        draw_mesh(p, model_index, item.mesh);
    }
}

static void begin_surface_pass(const em_pipeline *p, GLuint fbo, int color_count,
                               const float *clear_color)
{
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glViewport(0, 0, p->width, p->height);
    glDepthMask(GL_TRUE); /* the full-screen passes turn it off, and it masks clears too */
    for (int i = 0; i < color_count; i++)
        glClearBufferfv(GL_COLOR, i, clear_color);
    static const float far_depth = 1.0f;
    glClearBufferfv(GL_DEPTH, 0, &far_depth);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE); /* open meshes (planes, walls) are seen from both sides */
}

static void geometry_pass(em_pipeline *p, const em_assets *assets, const em_frame_state *state)
{
    static const float zero[4] = {0, 0, 0, 0};
    begin_surface_pass(p, p->gbuffer_fbo, 3, zero);
    glUseProgram(p->programs.geometry);
    draw_lit_meshes(p, &p->programs.geometry_material, assets, state);
}

static void upload_lights(em_pipeline *p, const em_frame_state *state)
{
    GLsizeiptr bytes = (GLsizeiptr)sizeof(em_light) * state->light_count;
    if (bytes > 0 && bytes <= p->light_buffer_capacity)
        glNamedBufferSubData(p->light_buffer, 0, bytes, state->lights);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, EM_LIGHT_BUFFER_BINDING, p->light_buffer);
}

static void set_shading(const em_shading_uniforms *u, const em_frame_state *state,
                        const em_render_options *options)
{
    glUniform1i(u->light_count, state->light_count);
    glUniform3fv(u->camera_position, 1, state->camera.position);
    glUniform3fv(u->attenuation, 1, options->attenuation);
    glUniform1f(u->ambient, options->ambient);
}

static void forward_pass(em_pipeline *p, const em_assets *assets, const em_frame_state *state,
                         const em_render_options *options)
{
    const float background[4] = {options->background[0], options->background[1],
                                 options->background[2], 0.0f};
    begin_surface_pass(p, p->hdr_fbo, 1, background);
    upload_lights(p, state);
    glUseProgram(p->programs.forward);
    set_shading(&p->programs.forward_shading, state, options);
    draw_lit_meshes(p, &p->programs.forward_material, assets, state);
}

/* A [flat] instance shows the colour of its first attached light, or white. */
static const float *flat_color(const em_instance_def *instance)
{
    static const float white[3] = {1, 1, 1};
    return instance->light_count > 0 ? instance->lights[0].color : white;
}

static void flat_pass(em_pipeline *p, const em_scene *scene, const em_assets *assets,
                      const em_frame_state *state)
{
    if (state->flat_draw_count == 0)
        return;
    glBindFramebuffer(GL_FRAMEBUFFER, p->hdr_fbo);
    glEnable(GL_DEPTH_TEST);
    glDepthMask(GL_TRUE);
    glUseProgram(p->programs.flat);
    glUniformMatrix4fv(p->programs.flat_view_projection, 1, GL_FALSE,
                       (const float *)state->camera.view_projection);
    for (int d = 0; d < state->flat_draw_count; d++) {
        em_draw_item item = state->flat_draws[d];
        glUniformMatrix4fv(p->programs.flat_model, 1, GL_FALSE,
                           (const float *)state->instance_matrices[item.instance]);
        glUniform3fv(p->programs.flat_color, 1, flat_color(&scene->instances[item.instance]));
        draw_mesh(p, assets->instance_model[item.instance], item.mesh);
    }
}

/* ---------------------------------------------------------------- screen passes */

static void fullscreen_pass(GLuint fbo, GLuint program, const em_pipeline *p)
{
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glViewport(0, 0, p->width, p->height);
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    glUseProgram(program);
    glBindVertexArray(p->empty_vertex_array);
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

/* The AO the lighting pass uses: blurred, or raw when the blur is off. */
static GLuint ao_result(const em_pipeline *p, const em_render_options *options)
{
    return options->ssao && options->ssao_blur ? p->ao_blurred_texture : p->ao_texture;
}

static void ssao_pass(em_pipeline *p, const em_frame_state *state,
                      const em_render_options *options, em_timer *timer)
{
    if (!options->ssao) {
        static const float open[4] = {1, 1, 1, 1};
        glClearNamedFramebufferfv(p->ao_fbo, GL_COLOR, 0, open);
        glClearNamedFramebufferfv(p->blur_fbo, GL_COLOR, 0, open);
        em_timer_mark(timer, EM_PASS_SSAO);
        em_timer_mark(timer, EM_PASS_BLUR);
        return;
    }
    if (options->ao_method == EM_AO_GTAO) {
        em_ao_targets targets = {p->width, p->height, p->position_texture, p->normal_texture,
                                 p->ao_fbo, p->ao_texture, p->blur_fbo, p->empty_vertex_array};
        em_ao_pass_gtao(&p->ao_pass, &targets, &state->camera, options->ssao_radius);
        em_timer_mark(timer, EM_PASS_SSAO);
        if (options->ssao_blur) {
            em_ao_pass_denoise(&p->ao_pass, &targets, &state->camera);
        } else {
            static const float open[4] = {1, 1, 1, 1};
            glClearNamedFramebufferfv(p->blur_fbo, GL_COLOR, 0, open);
        }
        em_timer_mark(timer, EM_PASS_BLUR);
        return;
    }
    const em_programs *g = &p->programs;
    glUseProgram(g->ssao);
    glUniformMatrix4fv(g->ssao_view, 1, GL_FALSE, (const float *)state->camera.view);
    glUniformMatrix4fv(g->ssao_projection, 1, GL_FALSE, (const float *)state->camera.projection);
    glUniform3fv(g->ssao_kernel, p->kernel_samples, (const float *)p->kernel);
    glUniform1i(g->ssao_sample_count, p->kernel_samples);
    glUniform1f(g->ssao_radius, options->ssao_radius);
    glUniform1f(g->ssao_bias, options->ssao_bias);
    glUniform2f(g->ssao_noise_scale, p->width / (float)EM_SSAO_NOISE_SIZE,
                p->height / (float)EM_SSAO_NOISE_SIZE);
    glBindTextureUnit(EM_UNIT_POSITION, p->position_texture);
    glBindTextureUnit(EM_UNIT_NORMAL, p->normal_texture);
    glBindTextureUnit(EM_UNIT_NOISE, p->noise_texture);
    fullscreen_pass(p->ao_fbo, g->ssao, p);
    em_timer_mark(timer, EM_PASS_SSAO);
    if (options->ssao_blur) {
        glBindTextureUnit(EM_UNIT_AO, p->ao_texture);
        fullscreen_pass(p->blur_fbo, g->blur, p);
    } else {
        static const float open[4] = {1, 1, 1, 1};
        glClearNamedFramebufferfv(p->blur_fbo, GL_COLOR, 0, open);
    }
    em_timer_mark(timer, EM_PASS_BLUR);
}

static void bind_gbuffer(const em_pipeline *p, const em_render_options *options)
{
    glBindTextureUnit(EM_UNIT_POSITION, p->position_texture);
    glBindTextureUnit(EM_UNIT_NORMAL, p->normal_texture);
    glBindTextureUnit(EM_UNIT_ALBEDO, p->albedo_texture);
    glBindTextureUnit(EM_UNIT_AO, ao_result(p, options));
    glBindTextureUnit(EM_UNIT_AO_RAW, p->ao_texture);
}

/* A compute pass over 16x16 tiles, writing the HDR target as an image. */
static void lighting_pass(em_pipeline *p, const em_frame_state *state,
                          const em_render_options *options)
{
    const em_programs *g = &p->programs;
    upload_lights(p, state);
    glUseProgram(g->lighting);
    set_shading(&g->lighting_shading, state, options);
    glUniform3fv(g->lighting_background, 1, options->background);
    glUniformMatrix4fv(g->lighting_view, 1, GL_FALSE, (const float *)state->camera.view);
    glUniform2f(g->lighting_focal, state->camera.projection[0][0], state->camera.projection[1][1]);
    glUniform2i(g->lighting_size, p->width, p->height);
    glUniform1i(g->lighting_cull, options->cull);
    bind_gbuffer(p, options);
    glBindImageTexture(0, p->hdr_texture, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    glDispatchCompute((GLuint)(p->width + 15) / 16, (GLuint)(p->height + 15) / 16, 1);
    /* the flat pass draws into the same texture, the resolve pass samples it */
    glMemoryBarrier(GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT);
}

static void resolve_pass(em_pipeline *p, const em_render_options *options)
{
    const em_programs *g = &p->programs;
    glUseProgram(g->resolve);
    glUniform1f(g->resolve_exposure_scale, exp2f(options->exposure));
    glUniform1i(g->resolve_tonemap, (int)options->tonemap);
    glUniform1i(g->resolve_srgb, options->srgb);
    glBindTextureUnit(0, p->hdr_texture);
    fullscreen_pass(p->output_fbo, g->resolve, p);
}

/* The benchmark's floor: a full-screen pass into the G-buffer targets, the output
 * target cleared so that read-back has its usual work. */
static void floor_pass(em_pipeline *p, em_timer *timer)
{
    static const float zero[4] = {0, 0, 0, 0};
    begin_surface_pass(p, p->gbuffer_fbo, 3, zero);
    glDepthFunc(GL_ALWAYS);
    glUseProgram(p->programs.floor);
    glBindVertexArray(p->empty_vertex_array);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDepthFunc(GL_LESS);
    static const em_pass passes[] = {EM_PASS_GEOMETRY, EM_PASS_SSAO, EM_PASS_BLUR,
                                     EM_PASS_LIGHTING, EM_PASS_FLAT};
    for (size_t i = 0; i < sizeof passes / sizeof passes[0]; i++)
        em_timer_mark(timer, passes[i]);
    glClearNamedFramebufferfv(p->output_fbo, GL_COLOR, 0, zero);
    em_timer_mark(timer, EM_PASS_RESOLVE);
}

void em_pipeline_render(em_pipeline *p, const em_scene *scene, const em_assets *assets,
                        const em_frame_state *state, const em_render_options *options,
                        bool need_gbuffer, em_timer *timer)
{
    if (options->mode == EM_MODE_FLOOR) {
        floor_pass(p, timer);
        return;
    }
    bool forward = options->mode == EM_MODE_FORWARD;
    bool gbuffer = !forward || need_gbuffer;
    if (gbuffer)
        geometry_pass(p, assets, state);
    em_timer_mark(timer, EM_PASS_GEOMETRY);
    if (gbuffer) {
        ssao_pass(p, state, options, timer);
    } else {
        em_timer_mark(timer, EM_PASS_SSAO);
        em_timer_mark(timer, EM_PASS_BLUR);
    }
    if (forward)
        forward_pass(p, assets, state, options);
    else
        lighting_pass(p, state, options);
    em_timer_mark(timer, EM_PASS_LIGHTING);
    flat_pass(p, scene, assets, state);
    em_timer_mark(timer, EM_PASS_FLAT);
    if (options->mode == EM_MODE_VIEW)
        em_pipeline_draw_aov(p, (em_aov)options->view_aov, true, state, options);
    else
        resolve_pass(p, options);
    em_timer_mark(timer, EM_PASS_RESOLVE);
}

void em_pipeline_draw_aov(em_pipeline *p, em_aov aov, bool visualise,
                          const em_frame_state *state, const em_render_options *options)
{
    const em_programs *g = &p->programs;
    glUseProgram(g->buffer);
    glUniform1i(g->buffer_which, (int)aov);
    glUniform1i(g->buffer_visualise, visualise);
    glUniform1i(g->buffer_srgb, options->srgb);
    glUniformMatrix4fv(g->buffer_view, 1, GL_FALSE, (const float *)state->camera.view);
    glUniform4f(g->buffer_bounds, state->scene_center[0], state->scene_center[1],
                state->scene_center[2], state->scene_radius);
    float low = options->has_depth_range ? options->depth_range[0] : options->near_plane;
    float high = options->has_depth_range ? options->depth_range[1] : options->far_plane;
    glUniform2f(g->buffer_depth_range, low, high);
    glUniform1f(g->buffer_far, options->far_plane);
    glUniform1f(g->buffer_shininess_range, EM_SHININESS_VIEW_RANGE);
    bind_gbuffer(p, options);
    fullscreen_pass(visualise ? p->output_fbo : p->aov_fbo, g->buffer, p);
}

/* ---------------------------------------------------------------- read-back */

/* GL's rows start at the bottom; images start at the top. */
static void flip_rows(unsigned char *pixels, size_t row_bytes, int height)
{
    for (int y = 0; y < height / 2; y++) {
        unsigned char *top = pixels + (size_t)y * row_bytes;
        unsigned char *bottom = pixels + (size_t)(height - 1 - y) * row_bytes;
        for (size_t i = 0; i < row_bytes; i++) {
            unsigned char t = top[i];
            top[i] = bottom[i];
            bottom[i] = t;
        }
    }
}

static void read_target(const em_pipeline *p, GLuint fbo, GLenum type, size_t sample_bytes,
                        void *pixels)
{
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, p->width, p->height, GL_RGBA, type, pixels);
    flip_rows(pixels, (size_t)p->width * 4 * sample_bytes, p->height);
}

void em_pipeline_read_output(em_pipeline *p, void *pixels)
{
    if (p->bit_depth == 16)
        read_target(p, p->output_fbo, GL_UNSIGNED_SHORT, 2, pixels);
    else
        read_target(p, p->output_fbo, GL_UNSIGNED_BYTE, 1, pixels);
}

void em_pipeline_read_float(em_pipeline *p, bool hdr, float *rgba)
{
    read_target(p, hdr ? p->hdr_fbo : p->aov_fbo, GL_FLOAT, sizeof(float), rgba);
}

void em_pipeline_capture(em_pipeline *p, int set, bool hdr)
{
    size_t sample_bytes = hdr ? sizeof(float) : (p->bit_depth == 16 ? 2 : 1);
    GLsizeiptr bytes = (GLsizeiptr)((size_t)p->width * p->height * 4 * sample_bytes);
    if (!p->pack_buffers[set])
        glCreateBuffers(1, &p->pack_buffers[set]);
    if (p->pack_sizes[set] < bytes) { /* once: frames keep their size */
        glNamedBufferData(p->pack_buffers[set], bytes, NULL, GL_STREAM_READ);
        p->pack_sizes[set] = bytes;
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, hdr ? p->hdr_fbo : p->output_fbo);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, p->pack_buffers[set]);
    GLenum type = hdr ? GL_FLOAT : (p->bit_depth == 16 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_BYTE);
    glReadPixels(0, 0, p->width, p->height, GL_RGBA, type, NULL);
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
    GLuint textures[] = {p->position_texture, p->normal_texture, p->albedo_texture,
                         p->depth_texture, p->ao_texture, p->ao_blurred_texture,
                         p->hdr_texture, p->output_texture, p->aov_texture, p->noise_texture};
    glDeleteTextures(sizeof textures / sizeof textures[0], textures);
    GLuint framebuffers[] = {p->gbuffer_fbo, p->ao_fbo, p->blur_fbo, p->hdr_fbo,
                             p->output_fbo, p->aov_fbo};
    glDeleteFramebuffers(sizeof framebuffers / sizeof framebuffers[0], framebuffers);
    glDeleteBuffers(1, &p->light_buffer);
    glDeleteBuffers(2, p->pack_buffers);
    glDeleteVertexArrays(1, &p->empty_vertex_array);
    em_programs_destroy(&p->programs);
    em_ao_pass_destroy(&p->ao_pass);
    memset(p, 0, sizeof *p);
}
