/* programs: every shader program of the pipeline with the uniform locations its passes
 * set, built once from the embedded sources. */
#ifndef EM_PROGRAMS_H
#define EM_PROGRAMS_H

#include <epoxy/gl.h>

#include "error.h"

/* Material uniforms, shared by the geometry and forward programs. */
typedef struct {
    GLint model, normal_matrix, view_projection;
    GLint has_diffuse_map, has_specular_map, has_normal_map, diffuse_color, shininess;
    GLint specular_intensity, tint_diffuse_map, has_emissive_map, emissive_color,
        has_occlusion_map, metallic_roughness, has_metallic_roughness_map, metallic,
        roughness, alpha_source, opacity_has_alpha, opacity, alpha_cutoff;
} em_material_uniforms;

/* Lighting uniforms (shaders/shading.glsl), shared by the lighting and forward programs. */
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
    GLint ssao_view, ssao_projection, ssao_kernel, ssao_sample_count, ssao_radius, ssao_bias,
        ssao_noise_scale;

    GLuint blur;

    GLuint lighting; /* compute: tiled */
    em_shading_uniforms lighting_shading;
    GLint lighting_background, lighting_view, lighting_focal, lighting_size, lighting_cull;

    GLuint flat;
    GLint flat_model, flat_view_projection, flat_color;

    GLuint resolve;
    GLint resolve_exposure_scale, resolve_tonemap, resolve_srgb, resolve_ssaa, resolve_raw;

    GLuint floor; /* --mode floor, the benchmark's reference */

    GLuint buffer;
    GLint buffer_which, buffer_visualise, buffer_srgb, buffer_view, buffer_bounds,
        buffer_depth_range, buffer_far, buffer_shininess_range, buffer_ssaa;
} em_programs;

/* Texture units; shaders/common.glsl names the same numbers. */
enum {
    EM_UNIT_POSITION = 0,
    EM_UNIT_NORMAL = 1,
    EM_UNIT_ALBEDO = 2,
    EM_UNIT_AO = 3,
    EM_UNIT_NOISE = 4,
    EM_UNIT_DIFFUSE_MAP = 5,
    EM_UNIT_SPECULAR_MAP = 6,
    EM_UNIT_NORMAL_MAP = 7,
    EM_UNIT_AO_RAW = 8,
    EM_UNIT_EMISSION = 9, /* G-buffer: emission, material occlusion */
    EM_UNIT_EMISSIVE_MAP = 10,
    EM_UNIT_OCCLUSION_MAP = 11,
    EM_UNIT_METALLIC_ROUGHNESS_MAP = 12,
    EM_UNIT_OPACITY_MAP = 13,
};
enum { EM_LIGHT_BUFFER_BINDING = 0 };

int em_programs_build(em_programs *programs, em_error *err);
void em_programs_destroy(em_programs *programs);

#endif
