/* ao_pass: the horizon-based ambient occlusion of `--ao gtao` (issue 13), in the manner
 * of Jimenez et al. 2016 ("Practical Real-Time Strategies for Accurate Indirect
 * Occlusion") and XeGTAO: per pixel a few slices through the view direction, a
 * screen-space horizon search to the radius on both sides, the cosine-weighted
 * visibility integral of each slice in closed form, a thickness heuristic (a slab
 * behind each surface in front), then a depth-aware 4x4 denoise (4 taps along x, then 4
 * along y) that never mixes surfaces.
 *
 * Owns its two programs (shaders/gtao.frag.glsl, shaders/ao_denoise.frag.glsl) and the
 * denoise's intermediate target. It writes
 * the same targets as the hemisphere SSAO (raw and blurred AO), so the lighting pass and
 * the ssao / ssao-raw AOVs take whichever method ran. */
#ifndef EM_AO_PASS_H
#define EM_AO_PASS_H

#include <epoxy/gl.h>
#include <stdbool.h>

#include "camera.h"
#include "error.h"

typedef struct {
    GLuint gtao;
    GLint gtao_radius, gtao_pixel_scale;
    GLuint denoise;
    GLint denoise_step;
    GLuint half_fbo, half_texture; /* the denoise along x, before the one along y */
    int width, height;
} em_ao_pass;

/* What the pass reads and writes; all at width x height. */
typedef struct {
    int width, height;
    GLuint view_depth_texture, normal_texture; /* the G-buffer (pipeline.h, gbuffer.glsl) */
    GLuint raw_fbo, raw_texture;             /* AO before the denoise */
    GLuint denoised_fbo;                     /* AO after it */
    GLuint empty_vertex_array;
} em_ao_targets;

/* Builds the programs and the pass's own target of width x height. */
int em_ao_pass_create(em_ao_pass *pass, int width, int height, em_error *err);
void em_ao_pass_destroy(em_ao_pass *pass);

/* GTAO to `radius` world units into raw_fbo (the SSAO pass's slot). Both passes take the
 * camera's position and axes from the frame's camera block (gpu/gbuffer.h). */
void em_ao_pass_gtao(const em_ao_pass *pass, const em_ao_targets *targets,
                     const em_camera *camera, float radius);

/* The denoise of raw_texture into denoised_fbo (the blur pass's slot). */
void em_ao_pass_denoise(const em_ao_pass *pass, const em_ao_targets *targets);

#endif
