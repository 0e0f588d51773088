/* programs: program building and uniform lookup. */
#include "programs.h"

#include <string.h>

#include "gl_util.h"

static const char *const MATERIAL_LIBRARY[] = {"material.glsl", NULL};
/* shading.glsl with the lights in a storage buffer, or in a uniform block */
static const char *const SHADING_LIBRARY[] = {"shading.glsl", "light_buffer.glsl", NULL};
static const char *const BLOCK_SHADING_LIBRARY[] = {"shading.glsl", "light_block.glsl", NULL};
static const char *const FORWARD_LIBRARIES[] = {"material.glsl", "shading.glsl",
                                                "light_buffer.glsl", NULL};

static GLint uniform(GLuint program, const char *name)
{
    return glGetUniformLocation(program, name);
}

static void material_uniforms(GLuint program, em_material_uniforms *u)
{
    u->model = uniform(program, "u_model");
    u->normal_matrix = uniform(program, "u_normal_matrix");
    u->view_projection = uniform(program, "u_view_projection");
    u->has_diffuse_map = uniform(program, "u_has_diffuse_map");
    u->has_specular_map = uniform(program, "u_has_specular_map");
    u->has_normal_map = uniform(program, "u_has_normal_map");
    u->diffuse_color = uniform(program, "u_diffuse_color");
    u->shininess = uniform(program, "u_shininess");
    u->specular_intensity = uniform(program, "u_specular_intensity");
    u->tint_diffuse_map = uniform(program, "u_tint_diffuse_map");
    u->has_emissive_map = uniform(program, "u_has_emissive_map");
    u->emissive_color = uniform(program, "u_emissive_color");
    u->has_occlusion_map = uniform(program, "u_has_occlusion_map");
    u->metallic_roughness = uniform(program, "u_metallic_roughness");
    u->has_metallic_roughness_map = uniform(program, "u_has_metallic_roughness_map");
    u->metallic = uniform(program, "u_metallic");
    u->roughness = uniform(program, "u_roughness");
    u->alpha_source = uniform(program, "u_alpha_source");
    u->opacity_has_alpha = uniform(program, "u_opacity_has_alpha");
    u->opacity = uniform(program, "u_opacity");
    u->alpha_cutoff = uniform(program, "u_alpha_cutoff");
    glProgramUniform1i(program, uniform(program, "u_emissive_map"), EM_UNIT_EMISSIVE_MAP);
    glProgramUniform1i(program, uniform(program, "u_occlusion_map"), EM_UNIT_OCCLUSION_MAP);
    glProgramUniform1i(program, uniform(program, "u_metallic_roughness_map"),
                       EM_UNIT_METALLIC_ROUGHNESS_MAP);
    glProgramUniform1i(program, uniform(program, "u_opacity_map"), EM_UNIT_OPACITY_MAP);
    u->ids = uniform(program, "u_ids");
    u->frame_size = uniform(program, "u_frame_size");
    u->next_model = uniform(program, "u_next_model");
    u->next_view_projection = uniform(program, "u_next_view_projection");
    glProgramUniform1i(program, uniform(program, "u_diffuse_map"), EM_UNIT_DIFFUSE_MAP);
    glProgramUniform1i(program, uniform(program, "u_specular_map"), EM_UNIT_SPECULAR_MAP);
    glProgramUniform1i(program, uniform(program, "u_normal_map"), EM_UNIT_NORMAL_MAP);
}

static void shading_uniforms(GLuint program, em_shading_uniforms *u)
{
    u->light_count = uniform(program, "u_light_count");
    u->camera_position = uniform(program, "u_camera_position");
    u->attenuation = uniform(program, "u_attenuation");
    u->ambient = uniform(program, "u_ambient");
}

static int build_surface_programs(em_programs *p, em_error *err)
{
    p->geometry = em_gl_program("geometry.vert.glsl", "geometry.frag.glsl", MATERIAL_LIBRARY, err);
    if (!p->geometry)
        return -1;
    material_uniforms(p->geometry, &p->geometry_material);
    p->forward = em_gl_program("geometry.vert.glsl", "forward.frag.glsl", FORWARD_LIBRARIES, err);
    if (!p->forward)
        return -1;
    material_uniforms(p->forward, &p->forward_material);
    shading_uniforms(p->forward, &p->forward_shading);
    p->flat = em_gl_program("flat.vert.glsl", "flat.frag.glsl", NULL, err);
    if (!p->flat)
        return -1;
    p->flat_model = uniform(p->flat, "u_model");
    p->flat_view_projection = uniform(p->flat, "u_view_projection");
    p->flat_color = uniform(p->flat, "u_color");
    return 0;
}

static int build_screen_programs(em_programs *p, em_error *err)
{
    const char *screen = "fullscreen.vert.glsl";
    if (!(p->ssao = em_gl_program(screen, "ssao.frag.glsl", NULL, err)))
        return -1;
    p->ssao_view = uniform(p->ssao, "u_view");
    p->ssao_focal = uniform(p->ssao, "u_focal");
    p->ssao_kernel = uniform(p->ssao, "u_kernel");
    p->ssao_sample_count = uniform(p->ssao, "u_sample_count");
    p->ssao_radius = uniform(p->ssao, "u_radius");
    p->ssao_bias = uniform(p->ssao, "u_bias");
    p->ssao_noise_scale = uniform(p->ssao, "u_noise_scale");
    p->ssao_scale = uniform(p->ssao, "u_scale");
    if (!(p->blur = em_gl_program(screen, "blur.frag.glsl", NULL, err)))
        return -1;
    if (!(p->lighting = em_gl_compute_program("lighting.comp.glsl", SHADING_LIBRARY, err)))
        return -1;
    shading_uniforms(p->lighting, &p->lighting_shading);
    p->lighting_background = uniform(p->lighting, "u_background");
    p->lighting_view = uniform(p->lighting, "u_view");
    p->lighting_focal = uniform(p->lighting, "u_focal");
    p->lighting_size = uniform(p->lighting, "u_size");
    p->lighting_cull = uniform(p->lighting, "u_cull");
    if (!(p->lighting_fragment = em_gl_program(screen, "lighting.frag.glsl",
                                               BLOCK_SHADING_LIBRARY, err)))
        return -1;
    shading_uniforms(p->lighting_fragment, &p->lighting_fragment_shading);
    p->lighting_fragment_background = uniform(p->lighting_fragment, "u_background");
    if (!(p->resolve = em_gl_program(screen, "resolve.frag.glsl", NULL, err)))
        return -1;
    p->resolve_exposure_scale = uniform(p->resolve, "u_exposure_scale");
    p->resolve_tonemap = uniform(p->resolve, "u_tonemap");
    p->resolve_srgb = uniform(p->resolve, "u_srgb");
    p->resolve_ssaa = uniform(p->resolve, "u_ssaa");
    p->resolve_raw = uniform(p->resolve, "u_raw");
    p->resolve_keep_alpha = uniform(p->resolve, "u_keep_alpha");
    if (!(p->floor = em_gl_program(screen, "floor.frag.glsl", NULL, err)))
        return -1;
    if (!(p->buffer = em_gl_program(screen, "buffer.frag.glsl", NULL, err)))
        return -1;
    p->buffer_which = uniform(p->buffer, "u_buffer");
    p->buffer_visualise = uniform(p->buffer, "u_visualise");
    p->buffer_srgb = uniform(p->buffer, "u_srgb");
    p->buffer_view = uniform(p->buffer, "u_view");
    p->buffer_bounds = uniform(p->buffer, "u_bounds");
    p->buffer_depth_range = uniform(p->buffer, "u_depth_range");
    p->buffer_far = uniform(p->buffer, "u_far");
    p->buffer_shininess_range = uniform(p->buffer, "u_shininess_range");
    p->buffer_ssaa = uniform(p->buffer, "u_ssaa");
    p->buffer_motion_range = uniform(p->buffer, "u_motion_range");
    return 0;
}

int em_programs_build(em_programs *programs, em_error *err)
{
    memset(programs, 0, sizeof *programs);
    if (build_surface_programs(programs, err) || build_screen_programs(programs, err))
        return -1;
    return 0;
}

void em_programs_destroy(em_programs *p)
{
    GLuint all[] = {p->geometry, p->forward, p->ssao, p->blur, p->lighting,
                    p->lighting_fragment, p->flat, p->resolve, p->floor, p->buffer};
    for (size_t i = 0; i < sizeof all / sizeof all[0]; i++)
        glDeleteProgram(all[i]);
    memset(p, 0, sizeof *p);
}
