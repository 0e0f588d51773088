/* ao_pass: GTAO and its denoise (ao_pass.h). */
#include "ao_pass.h"

#include <string.h>

#include "gl_util.h"
#include "programs.h"

static const char *const GBUFFER_LIBRARY[] = {"gbuffer.glsl", NULL};

int em_ao_pass_create(em_ao_pass *pass, int width, int height, em_error *err)
{
    memset(pass, 0, sizeof *pass);
    pass->width = width;
    pass->height = height;
    pass->half_texture = em_gl_texture(GL_R16F, width, height);
    glCreateFramebuffers(1, &pass->half_fbo);
    glNamedFramebufferTexture(pass->half_fbo, GL_COLOR_ATTACHMENT0, pass->half_texture, 0);
    if (em_gl_check_framebuffer(pass->half_fbo, "GTAO denoise", err))
        return -1;
    const char *screen = "fullscreen.vert.glsl";
    if (!(pass->gtao = em_gl_program(screen, "gtao.frag.glsl", GBUFFER_LIBRARY, err)))
        return -1;
    pass->gtao_radius = glGetUniformLocation(pass->gtao, "u_radius");
    pass->gtao_pixel_scale = glGetUniformLocation(pass->gtao, "u_pixel_scale");
    if (!(pass->denoise = em_gl_program(screen, "ao_denoise.frag.glsl", GBUFFER_LIBRARY, err)))
        return -1;
    pass->denoise_step = glGetUniformLocation(pass->denoise, "u_step");
    return 0;
}

void em_ao_pass_destroy(em_ao_pass *pass)
{
    glDeleteProgram(pass->gtao);
    glDeleteProgram(pass->denoise);
    glDeleteFramebuffers(1, &pass->half_fbo);
    glDeleteTextures(1, &pass->half_texture);
    memset(pass, 0, sizeof *pass);
}

static void draw_fullscreen(const em_ao_targets *t, GLuint fbo)
{
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glViewport(0, 0, t->width, t->height);
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    glBindVertexArray(t->empty_vertex_array);
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

void em_ao_pass_gtao(const em_ao_pass *pass, const em_ao_targets *t, const em_camera *camera,
                     float radius)
{
    glUseProgram(pass->gtao);
    glUniform1f(pass->gtao_radius, radius);
    /* pixels per world unit at view depth 1 */
    glUniform1f(pass->gtao_pixel_scale, camera->projection[1][1] * 0.5f * (float)t->height);
    glBindTextureUnit(EM_UNIT_VIEW_DEPTH, t->view_depth_texture);
    glBindTextureUnit(EM_UNIT_NORMAL, t->normal_texture);
    draw_fullscreen(t, t->raw_fbo);
}

void em_ao_pass_denoise(const em_ao_pass *pass, const em_ao_targets *t)
{
    glUseProgram(pass->denoise);
    glUniform2i(pass->denoise_step, 1, 0);
    glBindTextureUnit(EM_UNIT_VIEW_DEPTH, t->view_depth_texture);
    glBindTextureUnit(EM_UNIT_NORMAL, t->normal_texture);
    glBindTextureUnit(EM_UNIT_AO, t->raw_texture);
    draw_fullscreen(t, pass->half_fbo);
    glUniform2i(pass->denoise_step, 0, 1);
    glBindTextureUnit(EM_UNIT_AO, pass->half_texture);
    draw_fullscreen(t, t->denoised_fbo);
}
