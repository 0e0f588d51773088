/* gl_util: building shader programs from the embedded sources, and texture and
 * framebuffer helpers shared by the passes. Needs a current context. */
#ifndef EM_GL_UTIL_H
#define EM_GL_UTIL_H

#include <epoxy/gl.h>

#include "error.h"

/* Compiles "#version 430 core" + common.glsl + each named shader file and links them;
 * the fragment shader gets the shared files of fragment_libraries (NULL-terminated, may
 * be NULL) between common.glsl and its own text. An entry that starts with '#' is a line
 * of text, not a file (a #define choosing a variant), and the vertex shader gets it too.
 * A failure is a driver that cannot run emerald: exit EM_EXIT_CONTEXT with the log. */
GLuint em_gl_program(const char *vertex_name, const char *fragment_name,
                     const char *const *fragment_libraries, em_error *err);

/* The same for a compute shader. */
GLuint em_gl_compute_program(const char *name, const char *const *libraries, em_error *err);

/* A 2D texture with storage for one level, linear filtering, clamped to the edge. */
GLuint em_gl_texture(GLenum internal_format, int width, int height);

/* The full-screen triangle (shaders/fullscreen.vert, from vertex_array, which has no
 * attributes) with the bound program, over the pixels of fbo (width x height) whose
 * depth is under 1, where a surface was drawn; the colour target is first set to
 * outside, what the shader writes at the others. llvmpipe runs every instruction of a
 * shader for each pixel of a block, masked or not, but skips a block the depth test
 * rejects, so a pass over a frame that a model covers 5% of costs a twentieth. */
void em_gl_draw_covered(GLuint fbo, int width, int height, GLuint vertex_array,
                        const float outside[4]);

/* Checks that a framebuffer is complete. */
int em_gl_check_framebuffer(GLuint framebuffer, const char *what, em_error *err);

/* Reports any pending GL error as an internal failure naming `what`. */
int em_gl_check_errors(const char *what, em_error *err);

#endif
