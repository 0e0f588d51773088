/* ao_pass: the horizon-based ambient occlusion of `--ao gtao` (issue 13), and the
 * half-size path of either method (`--ssao-resolution half`, issue 12). GTAO, in the manner
 * of Jimenez et al. 2016 ("Practical Real-Time Strategies for Accurate Indirect
 * Occlusion") and XeGTAO: per pixel a few slices through the view direction, a
 * screen-space horizon search to the radius on both sides, the cosine-weighted
 * visibility integral of each slice in closed form, a thickness heuristic (a slab
 * behind each surface in front, measured from the back faces at full size),
 * then a depth-aware denoise (4x4; 3x3 at half size) that never mixes surfaces.
 *
 * At half size the AO pass (GTAO or the hemisphere's) runs at ceil(w/2) x ceil(h/2)
 * into this module's low targets, each texel q from the G-buffer's texel 2q; the
 * depth-aware denoise runs there too (a quarter of the pixels), and the lighting pass
 * brings the term back to full size as it reads it, with the 2x2 nearest texels that
 * lie on the pixel's surface (shaders/ao_term.glsl); a full-size pass
 * (ao_upsample.frag.glsl) does the same into the full-size targets only for the ssao
 * and ssao-raw AOVs. A 4x4 upsample that also blurred was measured at twice the cost of
 * denoise + 2x2 upsample (bench/README.md), hence the split. The low targets carry each
 * texel's view depth beside its AO, so that the upsample reads no position but its own
 * pixel's.
 *
 * Owns its programs (gtao, ao_denoise, ao_upsample), the denoise's intermediate targets
 * and the low targets. It writes the same targets as the full-size hemisphere SSAO (raw
 * and blurred AO), so the lighting pass and the ssao / ssao-raw AOVs take whichever
 * method and size ran. */
#ifndef EM_AO_PASS_H
#define EM_AO_PASS_H

#include <epoxy/gl.h>
#include <stdbool.h>

#include "camera.h"
#include "error.h"
#include "programs.h"

/* One single-channel target of the pass. */
typedef struct {
    GLuint fbo, texture;
    int width, height;
} em_ao_target;

typedef struct {
    /* [0] half size (GTAO_HALF: the coverage pass's texels, a ball's back guessed, a
     * 3x3 rotation pattern), [1] full size (full_texels, the backs measured): a
     * uniform branch would cost every sample its test */
    GLuint gtao[2];
    GLint gtao_radius[2], gtao_pixel_scale[2], gtao_scale[2];
    /* [0] 4 taps each way, for a 4x4 pattern (GTAO at full size, the hemisphere's noise);
     * [1] 3 taps (AO_DENOISE_3), for GTAO's 3x3 at half size */
    GLuint denoise[2];
    GLint denoise_step[2], denoise_scale[2];
    GLuint upsample;
    int width, height;         /* the G-buffer's: full size */
    em_ao_target between;     /* the full-size denoise along x, before the one along y
                                  (made on first use): RG32F, AO and view depth */
    em_ao_target low;          /* the half-size AO term, RG32F: AO, view depth */
    em_ao_target low_between;  /* its denoise along x, RG32F as low (the y pass reads the
                                  view depth there) */
    em_ao_target low_denoised; /* RG32F as low */
    GLuint low_depth;          /* DEPTH16 at half size: 0 where the G-buffer's texel 2q is
                                  covered, 1 elsewhere (ao_coverage.frag), attached to
                                  the three low targets so their passes skip the rest */
    GLuint low_geometry;       /* RG32UI at half size, written by the coverage pass: the
                                  view depth of the G-buffer's texel 2q and, for GTAO, the
                                  back it guesses there and its octahedral normal at 8
                                  bits an axis (shaders/ao_texel.glsl), which GTAO and its
                                  denoise read instead of the G-buffer */
    GLuint coverage_fbo;       /* low_depth, low_geometry */
    GLuint coverage[2];        /* its programs: [1] guesses the back */
    GLint coverage_radius;     /* [1]'s u_radius */
    em_ao_target back;         /* R32F back-face view depth at full size (made on first
                                  use, with its depth buffer) */
    GLuint back_depth_buffer;
    /* GTAO at full size, each made on first use: */
    em_ao_target full_texels;  /* RG32UI, the texels its samples read, as low_geometry's
                                  with the back measured (ao_coverage.frag,
                                  AO_TEXELS_FULL) */
    GLuint texels_full_program;
    em_ao_target full_term;    /* RG32F, its AO and view depth, which its denoise reads */
    GLuint full_output_fbo;    /* where it draws: the raw target (AO) and full_term */
    em_program_book *book;     /* where building its programs is accounted */
} em_ao_pass;

/* What the pass reads and writes; all at width x height. */
typedef struct {
    int width, height;
    GLuint view_depth_texture, normal_texture; /* the G-buffer (pipeline.h, gbuffer.glsl) */
    GLuint depth_texture;                    /* the G-buffer's depth buffer */
    GLuint raw_fbo, raw_texture;             /* AO before the denoise (with depth_texture) */
    GLuint denoised_fbo;                     /* AO after it (with depth_texture) */
    GLuint empty_vertex_array;
} em_ao_targets;

/* The pass's own targets for a G-buffer of width x height; its programs are built on
 * their first use, their cost and failure kept in book (the pipeline's programs'). */
int em_ao_pass_create(em_ao_pass *pass, int width, int height, em_program_book *book,
                      em_error *err);
void em_ao_pass_destroy(em_ao_pass *pass);

/* Where an AO pass draws: raw_fbo at full size, the low target at half size. */
em_ao_target em_ao_pass_output(const em_ao_pass *pass, const em_ao_targets *targets, bool half);

/* Where GTAO at full size has its back faces drawn (shaders/back_depth.frag.glsl), cleared
 * to 0 (none) by the caller; made the first time. */
em_ao_target em_ao_pass_back_target(em_ao_pass *pass);

/* GTAO to `radius` world units into em_ao_pass_output (the SSAO pass's slot). Its
 * samples read the texels of shaders/ao_texel.glsl: at full size packed from the
 * G-buffer and the back target (drawn first), whose thickness they then hold; at half
 * size (the fast path) those the coverage pass left, with a ball's back guessed
 * (shaders/gtao.frag.glsl). All three passes take the camera's
 * position and axes from the frame's camera block (gpu/gbuffer.h). */
void em_ao_pass_gtao(em_ao_pass *pass, const em_ao_targets *targets,
                     const em_camera *camera, float radius, bool half);

/* Half size: marks which low texels a surface covers, for the AO pass and the denoise
 * that follow in the frame (they skip the others), and writes their view depth into
 * low_geometry, which GTAO samples; with guess_radius, GTAO's radius (0 for the
 * hemisphere, which needs none), also the back it guesses and their normal
 * (ao_coverage.frag, ao_texel.glsl). */
void em_ao_pass_mark_coverage(em_ao_pass *pass, const em_ao_targets *targets,
                              float guess_radius);

/* Draws the bound AO program (gtao, ssao, the denoise) into an AO target, at the pixels
 * a surface covers: the others get the AO of the background, 1 (and view depth 0). */
void em_ao_pass_draw_covered(const em_ao_targets *targets, em_ao_target into);

/* The denoise of raw_texture into denoised_fbo (the blur pass's slot), or at half size of
 * the low target into the half-size denoised one; gtao: the term is GTAO's (at half size
 * its pattern is 3x3), else the hemisphere's. */
void em_ao_pass_denoise(em_ao_pass *pass, const em_ao_targets *targets, bool half, bool gtao);

/* Half size: the term the lighting passes read (RG32F: AO, view depth), denoised or raw. */
GLuint em_ao_pass_half_term(const em_ao_pass *pass, bool denoised);

/* Half size: the denoised term brought to full size into denoised_fbo (the ssao AOV). */
void em_ao_pass_upsample_denoised(em_ao_pass *pass, const em_ao_targets *targets);

/* Half size: the low target, not denoised, brought to full size into raw_fbo (the
 * ssao-raw AOV, and the ssao one without blur). */
void em_ao_pass_upsample_raw(em_ao_pass *pass, const em_ao_targets *targets);

#endif
