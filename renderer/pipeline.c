/* pipeline: render targets, programs and the passes of a deferred frame. */
#include "pipeline.h"

#include <stdlib.h>
#include <string.h>

#include "gl_util.h"
#include "ssao_kernel.h"

/* Texture units; shaders/common.glsl names the same numbers. */
enum { UNIT_POSITION = 0, UNIT_NORMAL = 1, UNIT_ALBEDO = 2, UNIT_AO = 3, UNIT_NOISE = 4 };
enum { UNIT_DIFFUSE_MAP = 5, UNIT_SPECULAR_MAP = 6, UNIT_NORMAL_MAP = 7 };
enum { LIGHT_BUFFER_BINDING = 0 };

/* ---------------------------------------------------------------- programs */

static int build_programs(em_pipeline *p, em_error *err)
{
    em_geometry_program *g = &p->geometry;
    if (!(g->program = em_gl_program("geometry.vert.glsl", "geometry.frag.glsl", err)))
        return -1;
    g->model = glGetUniformLocation(g->program, "u_model");
    g->normal_matrix = glGetUniformLocation(g->program, "u_normal_matrix");
    g->view_projection = glGetUniformLocation(g->program, "u_view_projection");
    g->has_diffuse_map = glGetUniformLocation(g->program, "u_has_diffuse_map");
    g->has_specular_map = glGetUniformLocation(g->program, "u_has_specular_map");
    g->has_normal_map = glGetUniformLocation(g->program, "u_has_normal_map");
    g->diffuse_color = glGetUniformLocation(g->program, "u_diffuse_color");
    g->shininess = glGetUniformLocation(g->program, "u_shininess");
    glProgramUniform1i(g->program, glGetUniformLocation(g->program, "u_diffuse_map"), UNIT_DIFFUSE_MAP);
    glProgramUniform1i(g->program, glGetUniformLocation(g->program, "u_specular_map"), UNIT_SPECULAR_MAP);
    glProgramUniform1i(g->program, glGetUniformLocation(g->program, "u_normal_map"), UNIT_NORMAL_MAP);

    em_ssao_program *s = &p->ssao;
    if (!(s->program = em_gl_program("fullscreen.vert.glsl", "ssao.frag.glsl", err)))
        return -1;
    s->view = glGetUniformLocation(s->program, "u_view");
    s->projection = glGetUniformLocation(s->program, "u_projection");
    s->kernel = glGetUniformLocation(s->program, "u_kernel");
    s->sample_count = glGetUniformLocation(s->program, "u_sample_count");
    s->radius = glGetUniformLocation(s->program, "u_radius");
    s->bias = glGetUniformLocation(s->program, "u_bias");
    s->noise_scale = glGetUniformLocation(s->program, "u_noise_scale");

    if (!(p->blur_program = em_gl_program("fullscreen.vert.glsl", "blur.frag.glsl", err)))
        return -1;

    em_lighting_program *l = &p->lighting;
    if (!(l->program = em_gl_program("fullscreen.vert.glsl", "lighting.frag.glsl", err)))
        return -1;
    l->light_count = glGetUniformLocation(l->program, "u_light_count");
    l->camera_position = glGetUniformLocation(l->program, "u_camera_position");
    l->attenuation = glGetUniformLocation(l->program, "u_attenuation");
    l->ambient = glGetUniformLocation(l->program, "u_ambient");
    l->background = glGetUniformLocation(l->program, "u_background");

    em_flat_program *f = &p->flat;
    if (!(f->program = em_gl_program("flat.vert.glsl", "flat.frag.glsl", err)))
        return -1;
    f->model = glGetUniformLocation(f->program, "u_model");
    f->view_projection = glGetUniformLocation(f->program, "u_view_projection");
    f->color = glGetUniformLocation(f->program, "u_color");

    if (!(p->resolve_program = em_gl_program("fullscreen.vert.glsl", "resolve.frag.glsl", err)))
        return -1;
    return 0;
}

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

static int check_complete(GLuint fbo, const char *what, em_error *err)
{
    GLenum status = glCheckNamedFramebufferStatus(fbo, GL_DRAW_FRAMEBUFFER);
    if (status == GL_FRAMEBUFFER_COMPLETE)
        return 0;
    return em_error_set(err, EM_EXIT_CONTEXT, NULL, 0, 0,
                        "the %s framebuffer is incomplete (status 0x%x)", what, status);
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
    p->output_texture = em_gl_texture(GL_RGBA8, w, h);

    GLuint gbuffer[3] = {p->position_texture, p->normal_texture, p->albedo_texture};
    p->gbuffer_fbo = framebuffer_with(gbuffer, 3, p->depth_texture);
    p->ao_fbo = framebuffer_with(&p->ao_texture, 1, 0);
    p->blur_fbo = framebuffer_with(&p->ao_blurred_texture, 1, 0);
    p->hdr_fbo = framebuffer_with(&p->hdr_texture, 1, p->depth_texture);
    p->output_fbo = framebuffer_with(&p->output_texture, 1, 0);
    if (check_complete(p->gbuffer_fbo, "G-buffer", err) || check_complete(p->ao_fbo, "SSAO", err) ||
        check_complete(p->blur_fbo, "SSAO blur", err) || check_complete(p->hdr_fbo, "HDR", err) ||
        check_complete(p->output_fbo, "output", err))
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
    if (build_programs(p, err) || create_targets(p, err))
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

/* ---------------------------------------------------------------- passes */

static void bind_map(GLuint unit, GLuint texture)
{
    glBindTextureUnit(unit, texture);
}

static void set_material(const em_pipeline *p, const em_assets *assets, const em_model *model,
                         int material_index)
{
    const em_geometry_program *g = &p->geometry;
    static const em_material default_material = {EM_NO_IMAGE, EM_NO_IMAGE, EM_NO_IMAGE,
                                                 {1, 1, 1}, 86.0f / 3.0f};
    const em_material *m =
        material_index >= 0 ? &model->materials[material_index] : &default_material;
    (void)assets;
    glUniform1i(g->has_diffuse_map, m->diffuse_image != EM_NO_IMAGE);
    glUniform1i(g->has_specular_map, m->specular_image != EM_NO_IMAGE);
    glUniform1i(g->has_normal_map, m->normal_image != EM_NO_IMAGE);
    glUniform3fv(g->diffuse_color, 1, m->diffuse_color);
    glUniform1f(g->shininess, m->shininess);
    if (m->diffuse_image != EM_NO_IMAGE)
        bind_map(UNIT_DIFFUSE_MAP, p->gpu.srgb_textures[m->diffuse_image]);
    if (m->specular_image != EM_NO_IMAGE)
        bind_map(UNIT_SPECULAR_MAP, p->gpu.linear_textures[m->specular_image]);
    if (m->normal_image != EM_NO_IMAGE)
        bind_map(UNIT_NORMAL_MAP, p->gpu.linear_textures[m->normal_image]);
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

static void geometry_pass(em_pipeline *p, const em_assets *assets, const em_frame_state *state)
{
    static const float zero[4] = {0, 0, 0, 0};
    glBindFramebuffer(GL_FRAMEBUFFER, p->gbuffer_fbo);
    glViewport(0, 0, p->width, p->height);
    glDepthMask(GL_TRUE); /* the full-screen passes turn it off, and it masks clears too */
    for (int i = 0; i < 3; i++)
        glClearBufferfv(GL_COLOR, i, zero);
    static const float far_depth = 1.0f;
    glClearBufferfv(GL_DEPTH, 0, &far_depth);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE); /* open meshes (planes, walls) are seen from both sides */
    glUseProgram(p->geometry.program);
    glUniformMatrix4fv(p->geometry.view_projection, 1, GL_FALSE, (const float *)state->camera.view_projection);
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
        glUniformMatrix4fv(p->geometry.model, 1, GL_FALSE, (const float *)model_matrix);
        glUniformMatrix3fv(p->geometry.normal_matrix, 1, GL_FALSE, (const float *)normal_matrix);
        set_material(p, assets, model, model->meshes[item.mesh].material);
        draw_mesh(p, model_index, item.mesh);
    }
}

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

static void ssao_pass(em_pipeline *p, const em_frame_state *state,
                      const em_render_options *options)
{
    if (!options->ssao) {
        static const float open[4] = {1, 1, 1, 1};
        glClearNamedFramebufferfv(p->blur_fbo, GL_COLOR, 0, open);
        return;
    }
    const em_ssao_program *s = &p->ssao;
    glUseProgram(s->program);
    glUniformMatrix4fv(s->view, 1, GL_FALSE, (const float *)state->camera.view);
    glUniformMatrix4fv(s->projection, 1, GL_FALSE, (const float *)state->camera.projection);
    glUniform3fv(s->kernel, p->kernel_samples, (const float *)p->kernel);
    glUniform1i(s->sample_count, p->kernel_samples);
    glUniform1f(s->radius, options->ssao_radius);
    glUniform1f(s->bias, options->ssao_bias);
    glUniform2f(s->noise_scale, p->width / (float)EM_SSAO_NOISE_SIZE,
                p->height / (float)EM_SSAO_NOISE_SIZE);
    glBindTextureUnit(UNIT_POSITION, p->position_texture);
    glBindTextureUnit(UNIT_NORMAL, p->normal_texture);
    glBindTextureUnit(UNIT_NOISE, p->noise_texture);
    fullscreen_pass(options->ssao_blur ? p->ao_fbo : p->blur_fbo, s->program, p);
    if (options->ssao_blur) {
        glBindTextureUnit(UNIT_AO, p->ao_texture);
        fullscreen_pass(p->blur_fbo, p->blur_program, p);
    }
}

static void lighting_pass(em_pipeline *p, const em_frame_state *state,
                          const em_render_options *options)
{
    const em_lighting_program *l = &p->lighting;
    GLsizeiptr bytes = (GLsizeiptr)sizeof(em_light) * state->light_count;
    if (bytes > 0 && bytes <= p->light_buffer_capacity)
        glNamedBufferSubData(p->light_buffer, 0, bytes, state->lights);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LIGHT_BUFFER_BINDING, p->light_buffer);
    glUseProgram(l->program);
    glUniform1i(l->light_count, state->light_count);
    glUniform3fv(l->camera_position, 1, state->camera.position);
    glUniform3fv(l->attenuation, 1, options->attenuation);
    glUniform1f(l->ambient, options->ambient);
    glUniform3fv(l->background, 1, options->background);
    glBindTextureUnit(UNIT_POSITION, p->position_texture);
    glBindTextureUnit(UNIT_NORMAL, p->normal_texture);
    glBindTextureUnit(UNIT_ALBEDO, p->albedo_texture);
    glBindTextureUnit(UNIT_AO, p->ao_blurred_texture);
    fullscreen_pass(p->hdr_fbo, l->program, p);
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
    glUseProgram(p->flat.program);
    glUniformMatrix4fv(p->flat.view_projection, 1, GL_FALSE, (const float *)state->camera.view_projection);
    for (int d = 0; d < state->flat_draw_count; d++) {
        em_draw_item item = state->flat_draws[d];
        glUniformMatrix4fv(p->flat.model, 1, GL_FALSE, (const float *)state->instance_matrices[item.instance]);
        glUniform3fv(p->flat.color, 1, flat_color(&scene->instances[item.instance]));
        draw_mesh(p, assets->instance_model[item.instance], item.mesh);
    }
}

void em_pipeline_render(em_pipeline *p, const em_scene *scene, const em_assets *assets,
                        const em_frame_state *state, const em_render_options *options)
{
    geometry_pass(p, assets, state);
    ssao_pass(p, state, options);
    lighting_pass(p, state, options);
    flat_pass(p, scene, assets, state);
    glBindTextureUnit(0, p->hdr_texture);
    fullscreen_pass(p->output_fbo, p->resolve_program, p);
}

void em_pipeline_read_rgba8(em_pipeline *p, unsigned char *rgba)
{
    glBindFramebuffer(GL_READ_FRAMEBUFFER, p->output_fbo);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, p->width, p->height, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    /* GL's rows start at the bottom; images start at the top. */
    size_t row = (size_t)p->width * 4;
    for (int y = 0; y < p->height / 2; y++) {
        unsigned char *top = rgba + (size_t)y * row, *bottom = rgba + (size_t)(p->height - 1 - y) * row;
        for (size_t i = 0; i < row; i++) {
            unsigned char t = top[i];
            top[i] = bottom[i];
            bottom[i] = t;
        }
    }
}

void em_pipeline_destroy(em_pipeline *p)
{
    em_gpu_scene_free(&p->gpu);
    GLuint textures[] = {p->position_texture, p->normal_texture, p->albedo_texture,
                         p->depth_texture, p->ao_texture, p->ao_blurred_texture,
                         p->hdr_texture, p->output_texture, p->noise_texture};
    glDeleteTextures(sizeof textures / sizeof textures[0], textures);
    GLuint framebuffers[] = {p->gbuffer_fbo, p->ao_fbo, p->blur_fbo, p->hdr_fbo, p->output_fbo};
    glDeleteFramebuffers(sizeof framebuffers / sizeof framebuffers[0], framebuffers);
    glDeleteBuffers(1, &p->light_buffer);
    glDeleteVertexArrays(1, &p->empty_vertex_array);
    GLuint programs[] = {p->geometry.program, p->ssao.program, p->blur_program,
                         p->lighting.program, p->flat.program, p->resolve_program};
    for (size_t i = 0; i < sizeof programs / sizeof programs[0]; i++)
        glDeleteProgram(programs[i]);
    memset(p, 0, sizeof *p);
}
