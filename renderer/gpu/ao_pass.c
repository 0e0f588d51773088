/* ao_pass: GTAO, its denoise and the half-size path (ao_pass.h). */
#include "ao_pass.h"

#include <stddef.h>
#include <string.h>

#include "gl_util.h"
#include "programs.h"

static const char *const GBUFFER_LIBRARY[] = {EM_SCREEN_GBUFFER, NULL};
static const char *const AO_TEXEL_LIBRARIES[] = {EM_SCREEN_GBUFFER, "ao_texel.glsl", NULL};
static const char *const UPSAMPLE_LIBRARIES[] = {EM_SCREEN_GBUFFER, "ao_term.glsl", NULL};

static int create_target(em_ao_target *t, GLenum format, int width, int height, GLuint depth,
                         const char *what, em_error *err)
{
    t->width = width;
    t->height = height;
    t->texture = em_gl_texture(format, width, height);
    glCreateFramebuffers(1, &t->fbo);
    glNamedFramebufferTexture(t->fbo, GL_COLOR_ATTACHMENT0, t->texture, 0);
    glNamedFramebufferTexture(t->fbo, GL_DEPTH_ATTACHMENT, depth, 0);
    return em_gl_check_framebuffer(t->fbo, what, err);
}

static void destroy_target(em_ao_target *t)
{
    glDeleteFramebuffers(1, &t->fbo);
    glDeleteTextures(1, &t->texture);
}

static int create_targets(em_ao_pass *pass, int width, int height, em_error *err)
{
    int low_width = (width + 1) / 2, low_height = (height + 1) / 2;
    pass->width = width;
    pass->height = height;
    /* the upsample reads AO and view depth from the low targets (ao_upsample.frag) */
    pass->low_depth = em_gl_texture(GL_DEPTH_COMPONENT16, low_width, low_height);
    if (create_target(&pass->low, GL_RG32F, low_width, low_height, pass->low_depth,
                      "half-size AO", err) ||
        create_target(&pass->low_between, GL_RG32F, low_width, low_height, pass->low_depth,
                      "half-size AO denoise", err) ||
        create_target(&pass->low_denoised, GL_RG32F, low_width, low_height, pass->low_depth,
                      "half-size AO denoised", err))
        return -1;
    pass->low_geometry = em_gl_texture(GL_RG32UI, low_width, low_height);
    glCreateFramebuffers(1, &pass->coverage_fbo);
    glNamedFramebufferTexture(pass->coverage_fbo, GL_DEPTH_ATTACHMENT, pass->low_depth, 0);
    glNamedFramebufferTexture(pass->coverage_fbo, GL_COLOR_ATTACHMENT0, pass->low_geometry, 0);
    return em_gl_check_framebuffer(pass->coverage_fbo, "half-size AO coverage", err);
}

/* ---------------------------------------------------------------- programs */

static void locate_gtao(void *owner, GLuint program)
{
    em_ao_pass *pass = owner;
    int v = em_program_variant(pass->gtao, 2, program);
    pass->gtao_radius[v] = glGetUniformLocation(program, "u_radius");
    pass->gtao_pixel_scale[v] = glGetUniformLocation(program, "u_pixel_scale");
    pass->gtao_scale[v] = glGetUniformLocation(program, "u_scale");
}

static void locate_denoise(void *owner, GLuint program)
{
    em_ao_pass *pass = owner;
    int v = em_program_variant(pass->denoise, 2, program);
    pass->denoise_step[v] = glGetUniformLocation(program, "u_step");
    pass->denoise_scale[v] = glGetUniformLocation(program, "u_scale");
}

/* Each built the first time a frame uses it (programs.h). */
static const char *const GTAO_HALF_LIBRARIES[] = {"#define GTAO_HALF\n", EM_SCREEN_GBUFFER,
                                                   "ao_texel.glsl", NULL};
static const em_program_def GTAO[2] = {
    {offsetof(em_ao_pass, gtao[0]), "fullscreen.vert.glsl", "gtao.frag.glsl",
     GTAO_HALF_LIBRARIES, locate_gtao},
    {offsetof(em_ao_pass, gtao[1]), "fullscreen.vert.glsl", "gtao.frag.glsl", AO_TEXEL_LIBRARIES,
     locate_gtao},
};
static const char *const DENOISE_3_LIBRARIES[] = {"#define AO_DENOISE_3\n", EM_SCREEN_GBUFFER,
                                                    "ao_texel.glsl", NULL};
static const em_program_def DENOISE[2] = {
    {offsetof(em_ao_pass, denoise[0]), "fullscreen.vert.glsl", "ao_denoise.frag.glsl",
     GBUFFER_LIBRARY, locate_denoise},
    {offsetof(em_ao_pass, denoise[1]), "fullscreen.vert.glsl", "ao_denoise.frag.glsl",
     DENOISE_3_LIBRARIES, locate_denoise},
};
static void locate_coverage(void *owner, GLuint program)
{
    em_ao_pass *pass = owner;
    pass->coverage_radius = glGetUniformLocation(program, "u_radius");
}

static const char *const COVERAGE_BACK_LIBRARIES[] = {"#define AO_COVERAGE_BACK\n",
                                                      EM_SCREEN_GBUFFER, "ao_texel.glsl", NULL};
static const em_program_def COVERAGE[2] = {
    {offsetof(em_ao_pass, coverage[0]), "fullscreen.vert.glsl", "ao_coverage.frag.glsl",
     AO_TEXEL_LIBRARIES, NULL},
    {offsetof(em_ao_pass, coverage[1]), "fullscreen.vert.glsl", "ao_coverage.frag.glsl",
     COVERAGE_BACK_LIBRARIES, locate_coverage},
};
static const char *const TEXELS_FULL_LIBRARIES[] = {"#define AO_TEXELS_FULL\n",
                                                    EM_SCREEN_GBUFFER, "ao_texel.glsl", NULL};
static const em_program_def TEXELS_FULL = {offsetof(em_ao_pass, texels_full_program),
                                           "fullscreen.vert.glsl", "ao_coverage.frag.glsl",
                                           TEXELS_FULL_LIBRARIES, NULL};
static const em_program_def UPSAMPLE = {offsetof(em_ao_pass, upsample), "fullscreen.vert.glsl",
                                        "ao_upsample.frag.glsl", UPSAMPLE_LIBRARIES, NULL};

/* The program, built now if this is its first use (0 when it cannot be). */
static GLuint use(em_ao_pass *pass, const em_program_def *def)
{
    GLuint program = em_program_need(pass->book, pass, def);
    glUseProgram(program);
    return program;
}

int em_ao_pass_create(em_ao_pass *pass, int width, int height, em_program_book *book,
                      em_error *err)
{
    memset(pass, 0, sizeof *pass);
    pass->book = book;
    return create_targets(pass, width, height, err);
}

void em_ao_pass_destroy(em_ao_pass *pass)
{
    glDeleteProgram(pass->gtao[0]);
    glDeleteProgram(pass->gtao[1]);
    glDeleteProgram(pass->denoise[0]);
    glDeleteProgram(pass->denoise[1]);
    glDeleteProgram(pass->upsample);
    glDeleteProgram(pass->coverage[0]);
    glDeleteProgram(pass->coverage[1]);
    glDeleteProgram(pass->texels_full_program);
    glDeleteFramebuffers(1, &pass->coverage_fbo);
    glDeleteTextures(1, &pass->low_depth);
    glDeleteTextures(1, &pass->low_geometry);
    destroy_target(&pass->between);
    destroy_target(&pass->low);
    destroy_target(&pass->low_between);
    destroy_target(&pass->low_denoised);
    destroy_target(&pass->back);
    destroy_target(&pass->full_texels);
    destroy_target(&pass->full_term);
    glDeleteFramebuffers(1, &pass->full_output_fbo);
    glDeleteTextures(1, &pass->back_depth_buffer);
    memset(pass, 0, sizeof *pass);
}

static void draw_fullscreen(const em_ao_targets *t, em_ao_target into)
{
    glBindFramebuffer(GL_FRAMEBUFFER, into.fbo);
    glViewport(0, 0, into.width, into.height);
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    glBindVertexArray(t->empty_vertex_array);
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

static const float OUTSIDE[4] = {1, 0, 0, 0}; /* open, view depth 0 */

void em_ao_pass_draw_covered(const em_ao_targets *t, em_ao_target into)
{
    em_gl_draw_covered(into.fbo, into.width, into.height, t->empty_vertex_array, OUTSIDE);
}

void em_ao_pass_mark_coverage(em_ao_pass *pass, const em_ao_targets *t, float guess_radius)
{
    bool guess = guess_radius > 0.0f;
    if (!use(pass, &COVERAGE[guess]))
        return;
    if (guess)
        glUniform1f(pass->coverage_radius, guess_radius);
    glBindTextureUnit(EM_UNIT_VIEW_DEPTH, t->view_depth_texture);
    glBindTextureUnit(EM_UNIT_NORMAL, t->normal_texture);
    glBindFramebuffer(GL_FRAMEBUFFER, pass->coverage_fbo);
    glViewport(0, 0, pass->low.width, pass->low.height);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glDepthMask(GL_TRUE);
    glBindVertexArray(t->empty_vertex_array);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDepthFunc(GL_LESS);
}

static em_ao_target full_size(const em_ao_targets *t, GLuint fbo)
{
    return (em_ao_target){fbo, 0, t->width, t->height};
}

em_ao_target em_ao_pass_output(const em_ao_pass *pass, const em_ao_targets *t, bool half)
{
    return half ? pass->low : (em_ao_target){t->raw_fbo, t->raw_texture, t->width, t->height};
}

/* A target of a format GL 4.5 requires to be renderable (its framebuffer is complete). */
static void make_full_size_target(em_ao_target *t, const em_ao_pass *pass, GLenum format)
{
    t->width = pass->width;
    t->height = pass->height;
    t->texture = em_gl_texture(format, t->width, t->height);
    glCreateFramebuffers(1, &t->fbo);
    glNamedFramebufferTexture(t->fbo, GL_COLOR_ATTACHMENT0, t->texture, 0);
}

em_ao_target em_ao_pass_back_target(em_ao_pass *pass)
{
    em_ao_target *back = &pass->back;
    if (back->fbo)
        return *back;
    make_full_size_target(back, pass, GL_R32F);
    pass->back_depth_buffer = em_gl_texture(GL_DEPTH_COMPONENT32F, back->width, back->height);
    glNamedFramebufferTexture(back->fbo, GL_DEPTH_ATTACHMENT, pass->back_depth_buffer, 0);
    return *back;
}

/* The full-size denoise's middle target, made the first time it runs (at half size the
 * low one serves). */
static em_ao_target full_size_between(em_ao_pass *pass, const em_ao_targets *t)
{
    if (!pass->between.fbo) {
        make_full_size_target(&pass->between, pass, GL_RG32F); /* AO, view depth */
        glNamedFramebufferTexture(pass->between.fbo, GL_DEPTH_ATTACHMENT, t->depth_texture, 0);
    }
    return pass->between;
}

/* GTAO's texels at full size, from the G-buffer and the back target (drawn before). */
static void pack_full_texels(em_ao_pass *pass, const em_ao_targets *t)
{
    if (!pass->full_texels.fbo)
        make_full_size_target(&pass->full_texels, pass, GL_RG32UI);
    if (!use(pass, &TEXELS_FULL))
        return;
    glBindTextureUnit(EM_UNIT_VIEW_DEPTH, t->view_depth_texture);
    glBindTextureUnit(EM_UNIT_NORMAL, t->normal_texture);
    glBindTextureUnit(EM_UNIT_BACK_DEPTH, em_ao_pass_back_target(pass).texture);
    draw_fullscreen(t, pass->full_texels);
}

/* Full-size GTAO's output: the raw target (AO) and GTAO's own term (AO, view depth), with
 * the G-buffer's depth; made the first time. */
static em_ao_target full_output(em_ao_pass *pass, const em_ao_targets *t)
{
    if (!pass->full_output_fbo) {
        make_full_size_target(&pass->full_term, pass, GL_RG32F);
        glCreateFramebuffers(1, &pass->full_output_fbo);
        glNamedFramebufferTexture(pass->full_output_fbo, GL_COLOR_ATTACHMENT0, t->raw_texture, 0);
        glNamedFramebufferTexture(pass->full_output_fbo, GL_COLOR_ATTACHMENT1,
                                  pass->full_term.texture, 0);
        glNamedFramebufferTexture(pass->full_output_fbo, GL_DEPTH_ATTACHMENT, t->depth_texture, 0);
        static const GLenum both[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
        glNamedFramebufferDrawBuffers(pass->full_output_fbo, 2, both);
    }
    return (em_ao_target){pass->full_output_fbo, t->raw_texture, t->width, t->height};
}

void em_ao_pass_gtao(em_ao_pass *pass, const em_ao_targets *t, const em_camera *camera,
                     float radius, bool half)
{
    int v = !half;
    if (!half)
        pack_full_texels(pass, t);
    if (!use(pass, &GTAO[v]))
        return;
    glUniform1f(pass->gtao_radius[v], radius);
    /* pixels per world unit at view depth 1, in G-buffer pixels at either size */
    glUniform1f(pass->gtao_pixel_scale[v], camera->projection[1][1] * 0.5f * (float)t->height);
    glUniform1i(pass->gtao_scale[v], half ? 2 : 1);
    glBindTextureUnit(EM_UNIT_VIEW_DEPTH, t->view_depth_texture);
    glBindTextureUnit(EM_UNIT_NORMAL, t->normal_texture);
    glBindTextureUnit(EM_UNIT_AO_TEXELS, half ? pass->low_geometry : pass->full_texels.texture);
    if (half) {
        em_ao_pass_draw_covered(t, pass->low);
        return;
    }
    em_ao_target into = full_output(pass, t);
    glClearNamedFramebufferfv(into.fbo, GL_COLOR, 1, OUTSIDE); /* draw_covered clears 0 */
    em_ao_pass_draw_covered(t, into);
}

/* The 2x2 upsample of a low target into a full-size one. */
static void upsample(em_ao_pass *pass, const em_ao_targets *t, GLuint from, GLuint into_fbo)
{
    if (!use(pass, &UPSAMPLE))
        return;
    glBindTextureUnit(EM_UNIT_VIEW_DEPTH, t->view_depth_texture);
    glBindTextureUnit(EM_UNIT_NORMAL, t->normal_texture);
    glBindTextureUnit(EM_UNIT_AO, from);
    draw_fullscreen(t, full_size(t, into_fbo));
}

void em_ao_pass_denoise(em_ao_pass *pass, const em_ao_targets *t, bool half, bool gtao)
{
    em_ao_target between = half ? pass->low_between : full_size_between(pass, t);
    em_ao_target into = half ? pass->low_denoised : full_size(t, t->denoised_fbo);
    int v = half && gtao; /* GTAO's 3x3 pattern */
    if (!use(pass, &DENOISE[v]))
        return;
    glUniform1i(pass->denoise_scale[v], half ? 2 : 1);
    glUniform2i(pass->denoise_step[v], 1, 0);
    glBindTextureUnit(EM_UNIT_VIEW_DEPTH, t->view_depth_texture);
    glBindTextureUnit(EM_UNIT_NORMAL, t->normal_texture);
    glBindTextureUnit(EM_UNIT_AO, half ? pass->low.texture : pass->full_term.texture);
    if (v)
        glBindTextureUnit(EM_UNIT_AO_TEXELS, pass->low_geometry);
    em_ao_pass_draw_covered(t, between);
    glUniform2i(pass->denoise_step[v], 0, 1);
    glBindTextureUnit(EM_UNIT_AO, between.texture);
    em_ao_pass_draw_covered(t, into);
}

GLuint em_ao_pass_half_term(const em_ao_pass *pass, bool denoised)
{
    return denoised ? pass->low_denoised.texture : pass->low.texture;
}

void em_ao_pass_upsample_denoised(em_ao_pass *pass, const em_ao_targets *t)
{
    upsample(pass, t, pass->low_denoised.texture, t->denoised_fbo);
}

void em_ao_pass_upsample_raw(em_ao_pass *pass, const em_ao_targets *t)
{
    upsample(pass, t, pass->low.texture, t->raw_fbo);
}
