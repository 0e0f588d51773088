/* programs: every shader program of the pipeline with the uniform locations its passes
 * set, built once from the embedded sources. */
#ifndef EM_PROGRAMS_H
#define EM_PROGRAMS_H

#include <epoxy/gl.h>

#include "error.h"
#include "shader_shared.h" /* texture units, the light buffer binding */

/* Material uniforms, shared by the geometry and forward programs. */
typedef struct {
    GLint model, normal_matrix, view_projection;
    GLint has_diffuse_map, has_specular_map, has_normal_map, diffuse_color, shininess;
    GLint specular_intensity, tint_diffuse_map, has_emissive_map, emissive_color,
        has_occlusion_map, metallic_roughness, has_metallic_roughness_map, metallic,
        roughness, alpha_source, opacity_has_alpha, opacity, alpha_cutoff;
    GLint ids, frame_size, next_model, next_view_projection; /* id and motion targets */
} em_material_uniforms;

/* Lighting uniforms (shaders/shading.glsl), shared by both lighting programs and forward. */
typedef struct {
    GLint light_count, camera_position, attenuation, ambient;
} em_shading_uniforms;

typedef struct {
    GLuint geometry;
    em_material_uniforms geometry_material;

    GLuint forward;
    em_material_uniforms forward_material;
    em_shading_uniforms forward_shading;

    GLuint ssao;
    GLint ssao_view, ssao_focal, ssao_kernel, ssao_sample_count, ssao_radius, ssao_bias,
        ssao_noise_scale, ssao_scale;

    GLuint blur;

    GLuint lighting; /* compute: tiled */
    em_shading_uniforms lighting_shading;
    GLint lighting_background, lighting_view, lighting_focal, lighting_size, lighting_cull;

    GLuint lighting_fragment; /* full screen: few lights, in a uniform block */
    em_shading_uniforms lighting_fragment_shading;
    GLint lighting_fragment_background;

    GLuint flat;
    GLint flat_model, flat_view_projection, flat_color;

    GLuint resolve;
    GLint resolve_exposure_scale, resolve_tonemap, resolve_srgb, resolve_keep_alpha, resolve_ssaa,
        resolve_raw;

    GLuint floor; /* --mode floor, the benchmark's reference */

    GLuint buffer;
    GLint buffer_which, buffer_visualise, buffer_srgb, buffer_view, buffer_bounds,
        buffer_depth_range, buffer_far, buffer_shininess_range, buffer_motion_range, buffer_ssaa;
} em_programs;


int em_programs_build(em_programs *programs, em_error *err);
void em_programs_destroy(em_programs *programs);

#endif
