/* target_limits: whether the pipeline's render targets fit, asked before any of them is
 * made: the size against the GL limits (GL_MAX_TEXTURE_SIZE, GL_MAX_RENDERBUFFER_SIZE,
 * GL_MAX_VIEWPORT_DIMS) and, through proxy textures, against what the driver takes for
 * one texture (llvmpipe refuses a texture over 1 GiB, far below its 16384 limit for
 * RGBA32F); and the bytes the targets take, for a memory estimate. */
#ifndef EM_TARGET_LIMITS_H
#define EM_TARGET_LIMITS_H

#include <stdbool.h>
#include <stddef.h>

#include "error.h"

/* Bytes per pixel of every render target of the pipeline (pipeline.c create_targets,
 * ao_pass.c), at PNG bit depth 8 or 16; gtao_full: with GTAO's full-size targets. */
size_t em_target_bytes_per_pixel(int bit_depth, bool gtao_full);

/* Checks width x height; 0, or -1 with an EM_EXIT_USAGE error naming the size asked for
 * and the limit it passes (option names the option for the message, e.g. "--size").
 * Allocates nothing. Needs a current context. */
int em_target_check_size(const char *option, int width, int height, int bit_depth,
                         em_error *err);

#endif
