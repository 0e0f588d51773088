/* gl_util: shader program construction and small GL helpers. */
#include "gl_util.h"

#include <stdio.h>
#include <stdlib.h>

#include "shader_sources.h"

/* the longest library list of programs.c and ao_pass.c is 11; a longer one is an error */
#define EM_MAX_SHADER_LIBRARIES 12

static GLuint compile_shader(GLenum type, const char *name, const char *const *libraries,
                             em_error *err)
{
    const char *parts[5 + EM_MAX_SHADER_LIBRARIES] = {"#version 430 core\n", "shader_shared.h",
                                                      "common.glsl"};
    int count = 3;
    for (int i = 0; libraries && libraries[i]; i++) {
        if (i == EM_MAX_SHADER_LIBRARIES) {
            em_error_set(err, EM_EXIT_CONTEXT, NULL, 0, 0,
                         "shader %s: more than %d libraries", name, EM_MAX_SHADER_LIBRARIES);
            return 0;
        }
        parts[count++] = libraries[i];
    }
    parts[count++] = "#line 1\n";
    parts[count++] = name;
    for (int i = 1; i < count; i++) {
        if (parts[i][0] == '#')
            continue;
        const char *text = em_shader_source_find(parts[i]);
        if (!text) {
            em_error_set(err, EM_EXIT_CONTEXT, NULL, 0, 0, "shader %s is not built in", parts[i]);
            return 0;
        }
        parts[i] = text;
    }
    GLuint shader = glCreateShader(type);
    glShaderSource(shader, count, parts, NULL);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[768];
        glGetShaderInfoLog(shader, sizeof log, NULL, log);
        em_error_set(err, EM_EXIT_CONTEXT, NULL, 0, 0, "shader %s does not compile: %s", name,
                     log);
        glDeleteShader(shader);
        return 0;
    }
    return shader;
}

/* The linked program, or 0 with the driver's log in err (and the program deleted). */
static GLuint checked_link(GLuint program, const char *what, em_error *err)
{
    GLint ok = GL_FALSE;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (ok)
        return program;
    char log[768];
    glGetProgramInfoLog(program, sizeof log, NULL, log);
    em_error_set(err, EM_EXIT_CONTEXT, NULL, 0, 0, "shaders %s do not link: %s", what, log);
    glDeleteProgram(program);
    return 0;
}

/* The entries of libraries that are lines of text (#define ...), which both stages get. */
static void defines_of(const char *const *libraries, const char **defines)
{
    int count = 0;
    for (int i = 0; libraries && libraries[i] && i < EM_MAX_SHADER_LIBRARIES; i++)
        if (libraries[i][0] == '#')
            defines[count++] = libraries[i];
    defines[count] = NULL;
}

GLuint em_gl_program(const char *vertex_name, const char *fragment_name,
                     const char *const *fragment_libraries, em_error *err)
{
    const char *defines[EM_MAX_SHADER_LIBRARIES + 1];
    defines_of(fragment_libraries, defines);
    GLuint vertex = compile_shader(GL_VERTEX_SHADER, vertex_name, defines, err);
    if (!vertex)
        return 0;
    GLuint fragment = compile_shader(GL_FRAGMENT_SHADER, fragment_name, fragment_libraries, err);
    if (!fragment) {
        glDeleteShader(vertex);
        return 0;
    }
    GLuint program = glCreateProgram();
    glAttachShader(program, vertex);
    glAttachShader(program, fragment);
    glLinkProgram(program);
    glDeleteShader(vertex);
    glDeleteShader(fragment);
    char what[256];
    snprintf(what, sizeof what, "%s + %s", vertex_name, fragment_name);
    return checked_link(program, what, err);
}

GLuint em_gl_texture(GLenum internal_format, int width, int height)
{
    GLuint texture;
    glCreateTextures(GL_TEXTURE_2D, 1, &texture);
    glTextureStorage2D(texture, 1, internal_format, width, height);
    glTextureParameteri(texture, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(texture, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTextureParameteri(texture, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(texture, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return texture;
}

void em_gl_draw_covered(GLuint fbo, int width, int height, GLuint vertex_array,
                        const float outside[4])
{
    glClearNamedFramebufferfv(fbo, GL_COLOR, 0, outside);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glViewport(0, 0, width, height);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GREATER); /* the triangle lies at depth 1: in front of every surface */
    glDepthMask(GL_FALSE);
    glDepthRangef(1.0f, 1.0f);
    glBindVertexArray(vertex_array);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDepthRangef(0.0f, 1.0f);
    glDepthFunc(GL_LESS);
}

int em_gl_check_framebuffer(GLuint framebuffer, const char *what, em_error *err)
{
    GLenum status = glCheckNamedFramebufferStatus(framebuffer, GL_DRAW_FRAMEBUFFER);
    if (status == GL_FRAMEBUFFER_COMPLETE)
        return 0;
    return em_error_set(err, EM_EXIT_CONTEXT, NULL, 0, 0,
                        "the %s framebuffer is incomplete (status 0x%x)", what, status);
}

int em_gl_check_errors(const char *what, em_error *err)
{
    GLenum code = glGetError();
    if (code == GL_NO_ERROR)
        return 0;
    while (glGetError() != GL_NO_ERROR)
        ;
    return em_error_set(err, EM_EXIT_CONTEXT, NULL, 0, 0, "OpenGL error 0x%x during %s", code,
                        what);
}

GLuint em_gl_compute_program(const char *name, const char *const *libraries, em_error *err)
{
    GLuint shader = compile_shader(GL_COMPUTE_SHADER, name, libraries, err);
    if (!shader)
        return 0;
    GLuint program = glCreateProgram();
    glAttachShader(program, shader);
    glLinkProgram(program);
    glDeleteShader(shader);
    return checked_link(program, name, err);
}
