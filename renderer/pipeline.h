/* pipeline: the deferred renderer's GPU side: the G-buffer and the other render targets,
 * the shader programs, and the passes of one frame (geometry, SSAO, blur, lighting, flat
 * objects, resolve to 8-bit sRGB) and the read-back of the result.
 *
 * Targets (all at the frame size):
 *   position  RGBA32F  world xyz, w = 1 where geometry was drawn (0 = background)
 *   normal    RGBA16F  world normal, shininess
 *   albedo    SRGB8_A8 albedo (sRGB storage keeps dark tones), specular intensity in A
 *   depth     DEPTH32F shared by the geometry, lighting and flat passes
 *   ao, ao_blurred R16F
 *   hdr       RGBA16F  linear lit image
 *   output    RGBA8    sRGB-encoded result that is read back */
#ifndef EM_PIPELINE_H
#define EM_PIPELINE_H

#include <epoxy/gl.h>

#include "assets.h"
#include "error.h"
#include "frame.h"
#include "gpu_scene.h"
#include "options.h"
#include "scene.h"

typedef struct {
    GLuint program;
    GLint model, normal_matrix, view_projection;
    GLint has_diffuse_map, has_specular_map, has_normal_map, diffuse_color, shininess;
} em_geometry_program;

typedef struct {
    GLuint program;
    GLint view, projection, kernel, sample_count, radius, bias, noise_scale;
} em_ssao_program;

typedef struct {
    GLuint program;
    GLint light_count, camera_position, attenuation, ambient, background;
} em_lighting_program;

typedef struct {
    GLuint program;
    GLint model, view_projection, color;
} em_flat_program;

typedef struct {
    int width, height;
    GLuint gbuffer_fbo, position_texture, normal_texture, albedo_texture, depth_texture;
    GLuint ao_fbo, ao_texture, blur_fbo, ao_blurred_texture;
    GLuint hdr_fbo, hdr_texture;
    GLuint output_fbo, output_texture;
    GLuint noise_texture;
    GLuint light_buffer;
    GLsizeiptr light_buffer_capacity; /* bytes */
    GLuint empty_vertex_array;        /* full-screen passes take no attributes */
    em_geometry_program geometry;
    em_ssao_program ssao;
    GLuint blur_program;
    em_lighting_program lighting;
    em_flat_program flat;
    GLuint resolve_program;
    em_gpu_scene gpu;
    float kernel[256][3];
    int kernel_samples; /* how many of kernel were generated */
} em_pipeline;

/* Creates targets and programs for options' size and uploads the scene's assets. */
int em_pipeline_create(em_pipeline *pipeline, const em_render_options *options,
                       const em_assets *assets, int max_lights, em_error *err);

/* Renders one frame into the output target. */
void em_pipeline_render(em_pipeline *pipeline, const em_scene *scene, const em_assets *assets,
                        const em_frame_state *state, const em_render_options *options);

/* Reads the output back as RGBA8 rows, top row first; rgba holds width*height*4 bytes. */
void em_pipeline_read_rgba8(em_pipeline *pipeline, unsigned char *rgba);

void em_pipeline_destroy(em_pipeline *pipeline);

#endif
