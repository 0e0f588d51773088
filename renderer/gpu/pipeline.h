/* pipeline: the renderer's GPU side: the G-buffer and the other render targets, the
 * passes of one frame (geometry, SSAO, blur, lighting or forward, flat objects, resolve)
 * and the read-back of the beauty image and of any G-buffer quantity.
 *
 * Targets (all at the frame size):
 *   view_depth RG32F   linear view depth along the camera's forward axis (0 = background:
 *                      coverage), shininess; world position = camera + ray * depth
 *   normal    RG16_SNORM octahedral world normal (within 0.004 degrees, gpu/gbuffer.h)
 *   albedo    RGBA8    albedo's square root (gamma 2 keeps dark tones: gbuffer.glsl),
 *                      specular intensity in A
 *   emission  RGBA16F  emission (added unlit), the material's occlusion in A (made when
 *                      a material emits or has an occlusion map, or for AOVs and views;
 *                      a 1 x 1 texture of no emission stands in for it elsewhere)
 *   depth     DEPTH32F shared by the geometry/forward, lighting and flat passes
 *   ao, ao_blurred R16F  SSAO before and after the 4x4 blur (made for full-size AO,
 *                      --ssao off, and at half size for the AO AOVs)
 *   hdr       RGBA16F  linear lit image, alpha = coverage (unwritten in frames whose
 *                      lighting pass tone-maps into output itself: passes.c)
 *   output    RGBA8 or RGBA16 (--bit-depth): the image a PNG file gets
 *   aov       RGBA32F  raw values of one G-buffer quantity, for EXR files (made when
 *                      first drawn)
 *   ids       RGBA32UI instance, mesh, material ids (0: background), made when a frame
 *                      first asks for them
 *   motion    RG32F    screen-space motion to the next frame in pixels, with ids
 *   filtered  RGBA32F  the HDR image box-filtered to the file size (--ssaa > 1 only)
 * With --ssaa N the targets up to hdr are N times the file size per axis, and output,
 * aov and filtered are the file size: every read-back is the file size.
 * Shaders read view depth, position, normal and shininess through shaders/gbuffer.glsl
 * only; it takes the camera from a uniform block uploaded once per frame. Against the
 * RGBA32F position + RGBA16F normal layout before it (24 bytes a pixel, now 12), the
 * geometry pass takes 0.93-0.98 (demo) and 0.62-0.67 (spider) of its CPU time, the
 * hemisphere SSAO 0.61-0.65 and 0.88-0.97, lighting about the same (bench/README.md (k)). */
#ifndef EM_PIPELINE_H
#define EM_PIPELINE_H

#include <epoxy/gl.h>
#include <stdbool.h>

#include "ao_pass.h"
#include "aov.h"
#include "assets.h"
#include "error.h"
#include "frame.h"
#include "gpu_scene.h"
#include "programs.h"
#include "scene.h"
#include "passes.h"
#include "timer.h"

/* The G-buffer's draw buffers: view depth, normal, albedo, ids, motion, emission. */
#define EM_GBUFFER_TARGETS 6
#define EM_GBUFFER_EMISSION 5

/* Shininess is shown as grey over 0..this in visualisations. */
#define EM_SHININESS_VIEW_RANGE 100.0f
/* Motion is shown at full saturation from this fraction of the frame's longer side. */
#define EM_MOTION_VIEW_FRACTION 0.05f

/* Mesh draws in chunks (passes.c). llvmpipe bins a frame's triangles in main memory,
 * about 330 bytes each in the geometry pass, until a flush, and queues flushed work
 * without bound. So there, after every EM_CHUNK_TRIANGLES drawn, the work is flushed
 * and the chunk flushed before it waited for: at most two chunks are binned at once.
 * On Sponza at 1280x720 the peak is 31 MB lower (455 -> 424 MB) in the same frame time;
 * 80k triangles a chunk stalled the frames (0.13 -> 0.19 s), 5k-20k did not. GPUs have
 * their own memory for this, and waiting would starve them: not there. */
#define EM_CHUNK_TRIANGLES 20000

typedef struct {
    bool enabled;    /* the renderer is llvmpipe */
    long triangles;  /* drawn since the last flush */
    GLsync last;     /* the fence of the last flush: the next one waits for it */
} em_draw_chunks;

/* What the resolve pass writes at the background (passes.c): the resolve program run on
 * a 1 x 1 HDR target cleared as the frame's is, read back once for each look (background,
 * exposure, tone mapping, transfer function); the pass then clears the output target to it
 * and resolves only the covered pixels, with the same bytes. */
typedef struct {
    GLuint hdr_texture, hdr_fbo; /* 1 x 1 RGBA16F */
    GLuint texture, fbo;         /* 1 x 1 in the output target's format */
    float look[8];               /* what the value was made for */
    bool known;
    float value[4];              /* the read-back value, as a clear colour */
} em_resolved_background;

typedef struct em_pipeline {
    int width, height;         /* the render targets': ssaa times the files' */
    int out_width, out_height; /* the files' */
    int ssaa;
    int bit_depth;
    GLuint gbuffer_fbo, view_depth_texture, normal_texture, albedo_texture, depth_texture;
    GLuint emission_texture;
    GLuint no_emission_texture; /* 1 x 1 (0, 0, 0, 1): what the lighting reads without it */
    GLuint gbuffer_ids_fbo, ids_texture, motion_texture; /* the G-buffer with ids and motion */
    GLuint ao_fbo, ao_texture, blur_fbo, ao_blurred_texture;
    GLuint hdr_fbo, hdr_texture;
    GLuint output_fbo, output_texture;
    GLuint aov_fbo, aov_texture;
    GLuint filtered_fbo, filtered_texture;
    GLuint noise_texture;
    GLuint pack_buffers[2];           /* asynchronous read-back, two frames alternating */
    GLsizeiptr pack_sizes[2];
    GLuint camera_buffer; /* gbuffer.h: the camera block, once per frame */
    GLuint light_buffer;              /* the lights in view, read through light_texture */
    long light_capacity;              /* lights: the scene's, at least 1 */
    GLuint light_texture;             /* a buffer texture over it, which shaders/shading.glsl
                                       * reads as an image (passes.c, upload_lights) */
    GLuint tile_light_masks; /* the tiled lighting's: one bit per light per tile */
    em_lighting lit_by; /* the last frame's lighting pass; AUTO where none ran (forward, floor) */
    int fragment_lit_count; /* the lights in view of the last frame the fragment lighting
                             * pass lit, -1 before one (passes.c, fragment_lighting_pass) */
    bool lights_unrolled;   /* the last frame's fragment pass had them unrolled */
    bool lighting_resolved; /* the last frame's lighting pass wrote the output target (passes.c,
                             * lighting_resolves): its HDR target holds nothing of it */
    int hdr_rounding;       /* how the driver stores floats in half-float targets (passes.c);
                             * 0: not probed */
    GLuint empty_vertex_array;        /* full-screen passes take no attributes */
    em_draw_chunks chunks;            /* mesh draws flushed in bounded chunks */
    em_resolved_background resolved_background;
    em_programs programs;
    em_ao_pass ao_pass; /* --ao gtao */
    em_gpu_scene gpu;
    em_stage_times stages; /* upload (em_pipeline_create); the shaders' are programs.book */
} em_pipeline;

/* Creates targets and programs for desc's size, bit depth and SSAO kernel (zero fields:
 * defaults) and uploads the scene's assets, freeing their CPU copies as it goes unless
 * desc->keep_cpu_data. */
int em_pipeline_create(em_pipeline *pipeline, const em_renderer_desc *desc, em_assets *assets,
                       int max_lights, em_error *err);

/* Make the id and motion targets (and their G-buffer), the AOV target, the emission
 * target (attached to the G-buffers) and the full-size AO targets, if they are not made
 * yet. */
void em_pipeline_need_id_targets(em_pipeline *pipeline);
void em_pipeline_need_aov_target(em_pipeline *pipeline);
void em_pipeline_need_emission_target(em_pipeline *pipeline);
void em_pipeline_need_full_ao_targets(em_pipeline *pipeline);
/* The tiled lighting's buffer of light masks (shaders/light_cull.comp.glsl), for as many
 * lights as the light buffer holds, and its tiles across and down. */
void em_pipeline_need_tile_light_masks(em_pipeline *pipeline);
int em_pipeline_tile_columns(const em_pipeline *pipeline);
int em_pipeline_tile_rows(const em_pipeline *pipeline);

/* Renders one frame by the pass table (passes.h): the beauty image in the HDR target
 * and, resolved, in the output target (or, in EM_MODE_VIEW, the chosen buffer's
 * picture). Every timer slot is marked on timer (which may be disabled), skipped ones
 * included, so that rows line up. */
void em_pipeline_render(em_pipeline *pipeline, const em_pass_inputs *inputs, em_timer *timer);

/* Draws one G-buffer quantity of the frame just rendered: visualised into the output
 * target (for PNG files), or raw into the AOV target (for EXR files). */
void em_pipeline_draw_aov(em_pipeline *pipeline, em_aov aov, bool visualise,
                          const em_frame_state *state, const em_frame_params *params);

/* Reads the output target: width*height RGBA samples of 8 or 16 bits (the bit depth),
 * top row first. */
void em_pipeline_read_output(em_pipeline *pipeline, void *pixels);

/* Reads the HDR beauty (hdr = true) or the AOV target as width*height RGBA floats, top
 * row first. */
void em_pipeline_read_float(em_pipeline *pipeline, bool hdr, float *rgba);

/* Asynchronous read-back: starts copying the output target (or, hdr, the HDR beauty as
 * floats) into pixel buffer `set` (0 or 1) and returns at once; map it after the next
 * frame has been submitted, so that the copy overlaps with rendering. The mapped rows
 * are bottom row first, as GL keeps them. */
void em_pipeline_capture(em_pipeline *pipeline, int set, bool hdr);
const void *em_pipeline_map_capture(em_pipeline *pipeline, int set);
void em_pipeline_unmap_capture(em_pipeline *pipeline, int set);

void em_pipeline_destroy(em_pipeline *pipeline);

#endif
