/* passes: the pass table and each pass of a frame. */
#include "passes.h"

#include <math.h>
#include <string.h>

#include "gl_util.h"
#include "pipeline.h"
#include "ssao_kernel.h"

/* ---------------------------------------------------------------- drawing meshes */

/* Whether a material's metallic-roughness map is read from its normal map's texture
 * (gpu_scene.h). */
static bool packs_metallic_roughness(const em_gpu_scene *gpu, const em_material *m)
{
    return m->normal_image != EM_NO_IMAGE && gpu->metallic_roughness_in_normal[m->normal_image];
}

/* The EM_MAP_* bits of the program that draws a material's meshes. */
static unsigned material_maps(const em_pipeline *p, const em_material *m)
{
    return em_material_maps(m) |
           (packs_metallic_roughness(&p->gpu, m) ? EM_MAP_PACKED_METALLIC_ROUGHNESS : 0u);
}

/* The fields beyond the original's (man/emerald.1, MATERIALS). */
static void set_file_material(const em_pipeline *p, const em_material_uniforms *u,
                              const em_material *m)
{
    const em_gpu_scene *gpu = &p->gpu;
    glUniform1f(u->specular_intensity, m->specular_intensity);
    glUniform3fv(u->emissive_color, 1, m->emissive_color);
    glUniform1f(u->metallic, m->metallic);
    glUniform1f(u->roughness, m->roughness);
    glUniform1f(u->opacity, m->opacity);
    glUniform1f(u->alpha_cutoff, m->alpha_cutoff);
    if (m->emissive_image != EM_NO_IMAGE)
        glBindTextureUnit(EM_UNIT_EMISSIVE_MAP, gpu->srgb_textures[m->emissive_image]);
    if (m->occlusion_image != EM_NO_IMAGE)
        glBindTextureUnit(EM_UNIT_OCCLUSION_MAP, gpu->linear_textures[m->occlusion_image]);
    if (m->metallic_roughness_image != EM_NO_IMAGE && !packs_metallic_roughness(gpu, m))
        glBindTextureUnit(EM_UNIT_METALLIC_ROUGHNESS_MAP,
                          gpu->linear_textures[m->metallic_roughness_image]);
    if (m->opacity_image != EM_NO_IMAGE) {
        glBindTextureUnit(EM_UNIT_OPACITY_MAP, gpu->linear_textures[m->opacity_image]);
        glUniform1i(u->opacity_has_alpha, gpu->opacity_has_alpha[m->opacity_image]);
    }
}

/* A mesh's material, or the defaults for a mesh without one. */
static const em_material *material_of(const em_model *model, int material_index,
                                      const em_material *default_material)
{
    return material_index >= 0 ? &model->materials[material_index] : default_material;
}

static void set_material(const em_pipeline *p, const em_material_uniforms *u,
                         const em_material *m)
{
    glUniform3fv(u->diffuse_color, 1, m->diffuse_color);
    glUniform1f(u->shininess, m->shininess);
    if (m->diffuse_image != EM_NO_IMAGE)
        glBindTextureUnit(EM_UNIT_DIFFUSE_MAP, p->gpu.srgb_textures[m->diffuse_image]);
    if (m->specular_image != EM_NO_IMAGE)
        glBindTextureUnit(EM_UNIT_SPECULAR_MAP, p->gpu.linear_textures[m->specular_image]);
    if (m->normal_image != EM_NO_IMAGE)
        glBindTextureUnit(EM_UNIT_NORMAL_MAP, p->gpu.linear_textures[m->normal_image]);
    set_file_material(p, u, m);
}

static void draw_mesh(const em_pipeline *p, int model_index, int mesh_index)
{
    const em_gpu_model *gpu_model = &p->gpu.models[model_index];
    const em_gpu_mesh *mesh = &gpu_model->meshes[mesh_index];
    glBindVertexArray(gpu_model->vertex_array);
    glDrawElementsBaseVertex(GL_TRIANGLES, mesh->index_count, GL_UNSIGNED_INT,
                             (const void *)(sizeof(unsigned) * (size_t)mesh->first_index),
                             mesh->base_vertex);
}

/* Counts a mesh's triangles into the current chunk and ends the chunk when it is full
 * (pipeline.h, em_draw_chunks). */
static void count_into_chunk(em_draw_chunks *chunks, long triangles)
{
    if (!chunks->enabled || (chunks->triangles += triangles) < EM_CHUNK_TRIANGLES)
        return;
    GLsync fence = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
    glFlush();
    if (chunks->last) {
        glClientWaitSync(chunks->last, 0, GL_TIMEOUT_IGNORED);
        glDeleteSync(chunks->last);
    }
    chunks->last = fence;
    chunks->triangles = 0;
}

/* Which faces of a mesh are drawn: those its material has (a single-sided glTF material
 * loses its back faces), or the back faces only (GTAO's back-face pass, whose caller
 * culls the front faces). */
typedef enum { FACES_OF_MATERIAL, FACES_AS_SET } face_rule;

/* Turns back-face culling on or off for the next mesh; *culling remembers the state
 * (-1 before the first mesh) so that a run of like meshes changes nothing. */
static void cull_back_faces(int *culling, bool cull)
{
    if (*culling == (int)cull)
        return;
    if (cull)
        glEnable(GL_CULL_FACE);
    else
        glDisable(GL_CULL_FACE);
    *culling = cull;
}

static void set_shading(const em_shading_uniforms *u, const em_frame_state *state,
                        const em_frame_params *params)
{
    glUniform1i(u->light_count, state->light_count);
    glUniform3fv(u->camera_position, 1, state->camera.position);
    glUniform3fv(u->attenuation, 1, params->attenuation);
    glUniform1f(u->ambient, params->ambient);
}

/* Binds a mesh program's variant with what stays the same over the pass's meshes. */
static void use_mesh_variant(const em_pipeline *p, const em_mesh_variant *variant,
                             em_mesh_program kind, const em_pass_inputs *in)
{
    const em_material_uniforms *u = &variant->material;
    glUseProgram(variant->program);
    glUniformMatrix4fv(u->view_projection, 1, GL_FALSE,
                       (const float *)in->state->camera.view_projection);
    glUniformMatrix4fv(u->next_view_projection, 1, GL_FALSE,
                       (const float *)in->state->next_view_projection);
    glUniform2f(u->frame_size, (float)p->out_width, (float)p->out_height); /* file pixels */
    if (kind == EM_MESH_FORWARD)
        set_shading(&variant->shading, in->state, in->params);
}

/* Draws every visible lit mesh with `kind`'s program, in the variant of each mesh's
 * material (nearest first, so the variants alternate as the meshes do). */
static void draw_lit_meshes(em_pipeline *p, em_mesh_program kind, const em_pass_inputs *in,
                            face_rule faces)
{
    const em_assets *assets = in->assets;
    const em_frame_state *state = in->state;
    const em_material default_material = em_material_default();
    const em_mesh_variant *bound = NULL;
    int culling = -1;
    for (int d = 0; d < state->lit_draw_count; d++) {
        em_draw_item item = state->lit_draws[d];
        int model_index = assets->instance_model[item.instance];
        const em_model *model = &assets->models[model_index];
        const em_material *material =
            material_of(model, model->meshes[item.mesh].material, &default_material);
        const em_mesh_variant *variant =
            em_programs_mesh(&p->programs, kind, material_maps(p, material));
        if (!variant->program)
            continue; /* its build failed: the frame fails (programs->book) */
        if (variant != bound)
            use_mesh_variant(p, variant, kind, in);
        bound = variant;
        const em_material_uniforms *u = &variant->material;
        mat4 model_matrix, normal4;
        mat3 normal_matrix;
        glm_mat4_copy(state->instance_matrices[item.instance], model_matrix);
        glm_mat4_inv(model_matrix, normal4);
        glm_mat4_transpose(normal4);
        glm_mat4_pick3(normal4, normal_matrix);
        glUniformMatrix4fv(u->model, 1, GL_FALSE, (const float *)model_matrix);
        glUniformMatrix3fv(u->normal_matrix, 1, GL_FALSE, (const float *)normal_matrix);
        glUniformMatrix4fv(u->next_model, 1, GL_FALSE,
                           (const float *)state->next_instance_matrices[item.instance]);
        glUniform3ui(u->ids, (unsigned)item.instance + 1,
                     em_id_mesh(&state->ids, assets, item.instance, item.mesh),
                     em_id_material(&state->ids, assets, item.instance, item.mesh));
        set_material(p, u, material);
        if (faces == FACES_OF_MATERIAL)
            cull_back_faces(&culling, !material->double_sided);
        draw_mesh(p, model_index, item.mesh);
        count_into_chunk(&p->chunks, p->gpu.models[model_index].meshes[item.mesh].index_count / 3);
    }
    if (faces == FACES_OF_MATERIAL)
        cull_back_faces(&culling, false);
}

static void begin_surface_pass(const em_pipeline *p, GLuint fbo, int color_count,
                               const float *clear_color)
{
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glViewport(0, 0, p->width, p->height);
    glDepthMask(GL_TRUE); /* the full-screen passes turn it off, and it masks clears too */
    for (int i = 0; i < color_count; i++)
        glClearBufferfv(GL_COLOR, i, clear_color);
    static const float far_depth = 1.0f;
    glClearBufferfv(GL_DEPTH, 0, &far_depth);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE); /* open meshes (planes, walls) are seen from both sides */
    glCullFace(GL_BACK);
}

/* A full-screen pass over a target of width x height. */
static void fullscreen_pass_into(GLuint fbo, GLuint program, const em_pipeline *p, int width,
                                 int height)
{
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glViewport(0, 0, width, height);
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    glUseProgram(program);
    glBindVertexArray(p->empty_vertex_array);
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

/* A full-screen pass over a render target (render size) or a file-size one (--ssaa). */
static void fullscreen_pass_sized(GLuint fbo, GLuint program, const em_pipeline *p,
                                  bool file_size)
{
    if (file_size)
        fullscreen_pass_into(fbo, program, p, p->out_width, p->out_height);
    else
        fullscreen_pass_into(fbo, program, p, p->width, p->height);
}

/* A full-screen pass over the covered pixels of a render-size target whose framebuffer
 * has the G-buffer's depth attached (gl_util.h, em_gl_draw_covered). */
static void covered_pass(GLuint fbo, GLuint program, const em_pipeline *p,
                         const float outside[4])
{
    glUseProgram(program);
    em_gl_draw_covered(fbo, p->width, p->height, p->empty_vertex_array, outside);
}

static void fullscreen_pass(GLuint fbo, GLuint program, const em_pipeline *p)
{
    fullscreen_pass_sized(fbo, program, p, false);
}

/* The frame's lights into the buffer every lighting program reads through image unit
 * EM_IMAGE_LIGHTS (shaders/shading.glsl, em_light). */
static void upload_lights(em_pipeline *p, const em_frame_state *state)
{
    if (state->light_count > 0 && state->light_count <= p->light_capacity)
        glNamedBufferSubData(p->light_buffer, 0,
                             (GLsizeiptr)sizeof(em_light) * state->light_count, state->lights);
    glBindImageTexture(EM_IMAGE_LIGHTS, p->light_texture, 0, GL_FALSE, 0, GL_READ_ONLY,
                       GL_RGBA32F);
}

/* The AO the lighting pass uses: blurred, or raw when the blur is off. */
static GLuint ao_result(const em_pipeline *p, const em_frame_params *params)
{
    return params->ssao && params->ssao_blur ? p->ao_blurred_texture : p->ao_texture;
}

static void bind_gbuffer(const em_pipeline *p, const em_frame_params *params)
{
    glBindTextureUnit(EM_UNIT_VIEW_DEPTH, p->view_depth_texture);
    glBindTextureUnit(EM_UNIT_NORMAL, p->normal_texture);
    glBindTextureUnit(EM_UNIT_ALBEDO, p->albedo_texture);
    glBindTextureUnit(EM_UNIT_AO, ao_result(p, params));
    glBindTextureUnit(EM_UNIT_AO_RAW, p->ao_texture);
    glBindTextureUnit(EM_UNIT_EMISSION,
                      p->emission_texture ? p->emission_texture : p->no_emission_texture);
    glBindTextureUnit(EM_UNIT_IDS, p->ids_texture);
    glBindTextureUnit(EM_UNIT_MOTION, p->motion_texture);
}

static const float OPEN[4] = {1, 1, 1, 1};
static const float ZERO[4] = {0, 0, 0, 0};

/* ---------------------------------------------------------------- the passes */

/* The emission target is filled where a material emits and for the AOVs and views,
 * which show it; elsewhere the lighting reads no emission (pipeline.h). */
static bool needs_emission(const em_pipeline *p, const em_pass_inputs *in)
{
    return p->gpu.has_emission || in->need_gbuffer || in->params->mode == EM_MODE_VIEW;
}

static bool geometry_pass(em_pipeline *p, const em_pass_inputs *in)
{
    if (needs_emission(p, in))
        em_pipeline_need_emission_target(p);
    begin_surface_pass(p, p->gbuffer_fbo, 3, ZERO);
    glClearBufferfv(GL_COLOR, EM_GBUFFER_EMISSION, ZERO); /* in both G-buffers */
    if (in->need_ids) { /* the same G-buffer with the id and motion targets attached */
        static const GLuint no_id[4] = {0, 0, 0, 0};
        em_pipeline_need_id_targets(p);
        glBindFramebuffer(GL_FRAMEBUFFER, p->gbuffer_ids_fbo);
        glClearBufferuiv(GL_COLOR, 3, no_id);
        glClearBufferfv(GL_COLOR, 4, ZERO);
    }
    draw_lit_meshes(p, in->need_ids ? EM_MESH_GEOMETRY_IDS : EM_MESH_GEOMETRY, in,
                    FACES_OF_MATERIAL);
    return true;
}

/* The benchmark's floor: a full-screen pass into the G-buffer targets. */
static bool floor_pass(em_pipeline *p, const em_pass_inputs *in)
{
    (void)in;
    begin_surface_pass(p, p->gbuffer_fbo, 3, ZERO);
    glDepthFunc(GL_ALWAYS);
    em_programs_use(&p->programs, EM_PROGRAM_FLOOR);
    glBindVertexArray(p->empty_vertex_array);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDepthFunc(GL_LESS);
    return true;
}

/* ... and the output target cleared, so that read-back has its usual work. */
static bool floor_output_pass(em_pipeline *p, const em_pass_inputs *in)
{
    (void)in;
    glClearNamedFramebufferfv(p->output_fbo, GL_COLOR, 0, ZERO);
    return true;
}

/* What the GTAO passes read and write (gpu/ao_pass.h); the full-size AO targets are 0
 * until a pass at full size (or an AO AOV) makes them. */
static em_ao_targets ao_targets(const em_pipeline *p)
{
    return (em_ao_targets){p->width, p->height, p->view_depth_texture, p->normal_texture,
                           p->depth_texture, p->ao_fbo, p->ao_texture, p->blur_fbo, p->empty_vertex_array};
}

static bool ao_half(const em_frame_params *params)
{
    return params->ao_resolution == EM_AO_HALF;
}

static bool ao_gtao(const em_frame_params *params)
{
    return params->ao_method == EM_AO_GTAO;
}

/* GTAO's back faces: the meshes with their front faces culled, nearest first, into the
 * AO pass's back target (shaders/back_depth.frag.glsl). Closed meshes get the span they
 * occupy along each ray; open ones (planes, walls) draw nothing there. A second draw of
 * every mesh, whose cost is llvmpipe's per triangle (the same at half size, and with a
 * position-only vertex shader and an empty fragment shader), about what the geometry
 * pass costs on Sponza: so only GTAO at full size has it. At half size it took ao-check's
 * sphere crease bias from +0.235 to +0.058, and the Sponza turntable's AO pass from 9 to
 * 30 ms a frame; the coverage pass's guess of a ball's back (ao_coverage.frag) gets
 * +0.066 for 2-5 ms on the demo. */
static void back_depth_pass(em_pipeline *p, const em_pass_inputs *in)
{
    begin_surface_pass(p, em_ao_pass_back_target(&p->ao_pass).fbo, 1, ZERO); /* full size */
    glEnable(GL_CULL_FACE);
    glCullFace(GL_FRONT);
    draw_lit_meshes(p, EM_MESH_BACK_DEPTH, in, FACES_AS_SET);
    glDisable(GL_CULL_FACE);
}

static bool ssao_pass(em_pipeline *p, const em_pass_inputs *in)
{
    const em_frame_params *params = in->params;
    if (!params->ssao || !ao_half(params))
        em_pipeline_need_full_ao_targets(p);
    if (!params->ssao) {
        glClearNamedFramebufferfv(p->ao_fbo, GL_COLOR, 0, OPEN);
        glClearNamedFramebufferfv(p->blur_fbo, GL_COLOR, 0, OPEN);
        return true;
    }
    em_ao_targets targets = ao_targets(p);
    if (ao_half(params))
        em_ao_pass_mark_coverage(&p->ao_pass, &targets,
                                 ao_gtao(params) ? params->ssao_radius : 0.0f);
    if (ao_gtao(params)) {
        if (!ao_half(params)) /* at half size, the fast path, a ball's back is guessed */
            back_depth_pass(p, in);
        em_ao_pass_gtao(&p->ao_pass, &targets, &in->state->camera, params->ssao_radius,
                        ao_half(params));
        return true;
    }
    em_ao_target into = em_ao_pass_output(&p->ao_pass, &targets, ao_half(params));
    const em_programs *g = &p->programs;
    em_programs_use(&p->programs, EM_PROGRAM_SSAO);
    glUniform1f(g->ssao_radius, params->ssao_radius);
    glUniform1f(g->ssao_bias, params->ssao_bias);
    glUniform2f(g->ssao_noise_scale, into.width / (float)EM_SSAO_NOISE_SIZE,
                into.height / (float)EM_SSAO_NOISE_SIZE);
    glUniform1i(g->ssao_scale, ao_half(params) ? 2 : 1);
    glBindTextureUnit(EM_UNIT_VIEW_DEPTH, p->view_depth_texture);
    glBindTextureUnit(EM_UNIT_NORMAL, p->normal_texture);
    glBindTextureUnit(EM_UNIT_NOISE, p->noise_texture);
    em_ao_pass_draw_covered(&targets, into);
    return true;
}

/* Whether a frame shows the blurred AO at the background: the ssao AOV and view do
 * (there the box blur mixes in the AO of surfaces beside it); the lighting reads it only
 * where a surface is, so other frames blur only those pixels. */
static bool shows_ao_background(const em_pass_inputs *in)
{
    return in->need_gbuffer || in->params->mode == EM_MODE_VIEW;
}

/* At half size the term stays at half size: the lighting pass upsamples it as it reads
 * it (lighting_ao). */
static bool blur_pass(em_pipeline *p, const em_pass_inputs *in)
{
    if (ao_half(in->params)) {
        if (!in->params->ssao_blur)
            return false; /* the lighting pass upsamples the raw term */
        em_ao_targets targets = ao_targets(p);
        em_ao_pass_denoise(&p->ao_pass, &targets, true, ao_gtao(in->params));
        return true;
    }
    em_pipeline_need_full_ao_targets(p);
    em_ao_targets targets = ao_targets(p);
    if (!in->params->ssao_blur) {
        glClearNamedFramebufferfv(p->blur_fbo, GL_COLOR, 0, OPEN);
        return true;
    }
    if (ao_gtao(in->params)) {
        em_ao_pass_denoise(&p->ao_pass, &targets, false, true);
        return true;
    }
    glBindTextureUnit(EM_UNIT_AO, p->ao_texture);
    em_programs_need(&p->programs, EM_PROGRAM_BLUR);
    if (shows_ao_background(in))
        fullscreen_pass(p->blur_fbo, p->programs.blur, p);
    else
        covered_pass(p->blur_fbo, p->programs.blur, p, OPEN);
    return true;
}

/* What uncovered pixels show: the background colour, or 0 in a transparent frame (so
 * that its colour is premultiplied by its alpha, the coverage). */
static const float *background_of(const em_frame_params *params)
{
    static const float none[3] = {0, 0, 0};
    return params->transparent ? none : params->background;
}

/* The HDR target's background texel as the lighting and forward passes clear it. */
static void hdr_background(const em_frame_params *params, float texel[4])
{
    const float *b = background_of(params);
    texel[0] = b[0];
    texel[1] = b[1];
    texel[2] = b[2];
    texel[3] = 0.0f; /* coverage */
}

/* --lighting auto. The fragment pass shades every light in view at every pixel; the
 * tiled pass only the lights reaching a tile, but pays for its culling pass and its loop
 * over the tile's masks. So the fragment pass takes a frame with at most
 * FRAGMENT_LIGHTING_MAX_LIGHTS lights in view, or with up to
 * FRAGMENT_LIGHTING_MAX_COVERING_LIGHTS when their spheres of influence cover on average
 * at least FRAGMENT_LIGHTING_MIN_COVERAGE of the view each (the tiles would cull little).
 * Measured (bench/README.md, "(g)"), lighting pass fragment / tiled at 1280x720, wall ms
 * with --timings-sync, by lights in view: bench/lights.txt --light-cutoff 0.004 (small
 * spheres): 1: 0.56, 2: 0.67, 4: 0.78, 6: 0.83, 8: 1.05, 12: 1.3, 16: 1.5, 32: 2.1,
 * 64: 3.2 (mean coverage 0.36); 64 lights by their mean coverage (the cut-off 0.004 to
 * 0.0005): 0.36: 3.2, 0.65: 2.4, 0.87: 1.7, 1: 1.3. Lights covering the view at the
 * default cut-off (coverage 1), both passes reading the lights through the buffer
 * texture: demo (18 lights) 0.84, bench/sponza.txt (33) 0.75, bench/lights.txt cut to
 * 64 lights 0.90, 128: 0.98, 256: 1.06, 512: 1.20, 1024: 1.48. */
#define FRAGMENT_LIGHTING_MAX_LIGHTS 8
#define FRAGMENT_LIGHTING_MAX_COVERING_LIGHTS 128
#define FRAGMENT_LIGHTING_MIN_COVERAGE 0.95f

/* The fraction of the view a light's sphere of influence covers, from the ellipse it
 * projects to (1 with the camera inside it or the sphere reaching behind the eye). */
static float light_coverage(const em_light *light, const em_camera *camera)
{
    vec3 centre;
    glm_mat4_mulv3((vec4 *)camera->view, (float *)light->position, 1.0f, centre);
    float radius = light->position[3], distance = glm_vec3_norm(centre);
    if (!isfinite(radius) || distance <= radius || -centre[2] <= radius)
        return 1.0f;
    float tangent = radius / sqrtf(distance * distance - radius * radius);
    float area = (float)M_PI * camera->projection[0][0] * tangent *
                 camera->projection[1][1] * tangent / 4.0f; /* of the 2 x 2 NDC square */
    return area < 1.0f ? area : 1.0f;
}

static em_lighting lighting_path(em_lighting setting, const em_frame_state *state)
{
    int lights_in_view = state->light_count;
    if (setting != EM_LIGHTING_AUTO)
        return setting;
    if (lights_in_view <= FRAGMENT_LIGHTING_MAX_LIGHTS)
        return EM_LIGHTING_FRAGMENT;
    if (lights_in_view > FRAGMENT_LIGHTING_MAX_COVERING_LIGHTS)
        return EM_LIGHTING_TILED;
    float coverage = 0.0f;
    for (int i = 0; i < lights_in_view; i++)
        coverage += light_coverage(&state->lights[i], &state->camera);
    return coverage >= FRAGMENT_LIGHTING_MIN_COVERAGE * (float)lights_in_view
               ? EM_LIGHTING_FRAGMENT
               : EM_LIGHTING_TILED;
}

/* The AO the lighting passes read (shaders/ao_term.glsl): the full-size term bound by
 * bind_gbuffer, or at half size the half-size one, which their EM_AO_HALF variants
 * upsample. */
static bool lighting_upsamples_ao(const em_frame_params *params)
{
    return params->ssao && ao_half(params);
}

static void bind_lighting_ao(const em_pipeline *p, const em_frame_params *params)
{
    if (lighting_upsamples_ao(params))
        glBindTextureUnit(EM_UNIT_AO, em_ao_pass_half_term(&p->ao_pass, params->ssao_blur));
}

/* The frame's variant of a lighting program family (programs.h). */
static int lighting_variant(const em_pipeline *p, const em_frame_params *params)
{
    return (lighting_upsamples_ao(params) ? EM_LIGHTING_HALF_AO_VARIANT : 0) +
           (p->lighting_resolved ? EM_LIGHTING_RESOLVES_VARIANT : 0);
}

/* How the driver rounds a float that a shader writes to a half-float target (the RGBA16F
 * HDR target, the R16F AO terms): the lighting and flat passes round the same way where
 * they resolve, and the lighting pass the half-size AO term it upsamples
 * (shaders/half_store.glsl). */
enum { HDR_ROUNDING_UNKNOWN, HDR_ROUNDS_TO_NEAREST, HDR_TRUNCATES, HDR_ROUNDING_OTHER };

static void set_tonemap(const em_pipeline *p, const em_tonemap_uniforms *u,
                        const em_frame_params *params)
{
    glUniform1f(u->exposure_scale, exp2f(params->exposure));
    glUniform1i(u->tonemap, (int)params->tonemap);
    glUniform1i(u->srgb, params->srgb);
    glUniform1i(u->half_truncates, p->hdr_rounding == HDR_TRUNCATES);
}

static const float *resolved_background(em_pipeline *p, const em_pass_inputs *in);

/* Binds the frame's program of the lighting family at `first` (its uniforms `family`)
 * and returns it, its uniforms in *u: the frame's variant (lighting_variant), or with
 * `unroll` that variant with the frame's lights unrolled where there is one, which has
 * the frame's tone mapping, transfer, half-float rounding and emission as constants
 * (the demo's lighting 39.2 -> 36.2 ms side by side against them as uniforms). */
static GLuint use_lighting_program(em_pipeline *p, const em_pass_inputs *in,
                                   em_program_id first,
                                   const em_lighting_uniforms family[EM_LIGHTING_VARIANTS],
                                   bool unroll, const em_lighting_uniforms **u)
{
    int v = lighting_variant(p, in->params);
    const em_unrolled_lighting *unrolled = NULL;
    if (unroll) {
        em_unrolled_key key = {in->state->light_count, (int)in->params->tonemap,
                               in->params->srgb, p->hdr_rounding == HDR_TRUNCATES,
                               p->emission_texture != 0};
        unrolled = em_programs_unrolled_lighting(&p->programs, v, &key);
    }
    p->lights_unrolled = unrolled != NULL;
    if (!unrolled) {
        *u = &family[v];
        return em_programs_use(&p->programs, (em_program_id)(first + v));
    }
    *u = &unrolled->uniforms;
    glUseProgram(unrolled->program);
    return unrolled->program;
}

/* A full-screen pass by the lighting program family at `first` (use_lighting_program);
 * tile_columns for the tiled ones. It shades the covered pixels into the HDR target, or
 * tone-mapped into the output target, the rest set to the background (the depth is left
 * as it is). */
static void shade_full_screen(em_pipeline *p, const em_pass_inputs *in, em_program_id first,
                              const em_lighting_uniforms family[EM_LIGHTING_VARIANTS],
                              bool unroll, int tile_columns)
{
    bool resolves = p->lighting_resolved;
    float background[4];
    hdr_background(in->params, background);
    /* before the lighting program is bound: it is found with the resolve program */
    const float *outside = resolves ? resolved_background(p, in) : background;
    const em_lighting_uniforms *u;
    GLuint program = use_lighting_program(p, in, first, family, unroll, &u);
    set_shading(&u->shading, in->state, in->params);
    set_tonemap(p, &u->tonemap, in->params);
    glUniform3fv(u->background, 1, background_of(in->params));
    glUniform1i(u->tile_columns, tile_columns);
    bind_gbuffer(p, in->params);
    bind_lighting_ao(p, in->params);
    covered_pass(resolves ? p->output_fbo : p->hdr_fbo, program, p, outside);
}

/* Tiled: a compute pass finds each tile's lights (a bit mask per tile, from the depth
 * alone), then a full-screen pass shades each pixel with its tile's. */
static void tiled_lighting_pass(em_pipeline *p, const em_pass_inputs *in)
{
    const em_programs *g = &p->programs;
    int columns = em_pipeline_tile_columns(p);
    upload_lights(p, in->state);
    em_pipeline_need_tile_light_masks(p);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, EM_TILE_LIGHTS_BINDING, p->tile_light_masks);
    bind_gbuffer(p, in->params);
    em_programs_use(&p->programs, EM_PROGRAM_LIGHT_CULL);
    glUniform1i(g->light_cull_light_count, in->state->light_count);
    glUniform1i(g->light_cull_cull, in->params->cull);
    glUniform1i(g->light_cull_tile_columns, columns);
    glDispatchCompute((GLuint)columns, (GLuint)em_pipeline_tile_rows(p), 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    shade_full_screen(p, in, EM_PROGRAM_LIGHTING, g->lighting_uniforms, false, columns);
}

/* Untiled: every light in view at every pixel. From the second frame of a run with the
 * same lights in view, by the program with them unrolled (lighting.frag.glsl): it takes
 * the demo's lighting 36.4 -> 27.2 ms, bench/sponza.txt's 82.8 -> 61.4, 64 lights' 86.0
 * -> 64.3 (bench/README.md), but building it costs a run without Mesa's shader cache
 * 0.14 s for the demo's 18 lights, 0.18 s for 33, 0.7 s for 64: more than a single frame
 * gains, and a count that keeps changing would build a program for each. */
static void fragment_lighting_pass(em_pipeline *p, const em_pass_inputs *in)
{
    upload_lights(p, in->state);
    bool unroll = in->state->light_count == p->fragment_lit_count;
    p->fragment_lit_count = in->state->light_count;
    shade_full_screen(p, in, EM_PROGRAM_LIGHTING_FRAGMENT,
                      p->programs.lighting_fragment_uniforms, unroll, -1);
}

static void set_resolve(em_pipeline *p, const em_pass_inputs *in, bool raw);

/* Copies 1 + 0.75 * 2^-10 (between two half floats, nearer the upper) from a float
 * texture by the resolve program (raw, as it filters for EXR files) into the 1 x 1
 * RGBA16F target of the resolved background, cleared before each of its uses, and reads
 * it back. */
static int probe_hdr_rounding(em_pipeline *p, const em_pass_inputs *in)
{
    const float probe = 1.0f + 0.75f / 1024.0f, texel[4] = {probe, probe, probe, 1.0f};
    GLuint source = em_gl_texture(GL_RGBA32F, 1, 1);
    glTextureSubImage2D(source, 0, 0, 0, 1, 1, GL_RGBA, GL_FLOAT, texel);
    set_resolve(p, in, true);
    glBindTextureUnit(EM_UNIT_HDR, source);
    fullscreen_pass_into(p->resolved_background.hdr_fbo, p->programs.resolve, p, 1, 1);
    float stored[4] = {0};
    glGetTextureImage(p->resolved_background.hdr_texture, 0, GL_RGBA, GL_FLOAT, sizeof stored,
                      stored);
    glDeleteTextures(1, &source);
    if (stored[0] == 1.0f)
        return HDR_TRUNCATES;
    return stored[0] == 1.0f + 1.0f / 1024.0f ? HDR_ROUNDS_TO_NEAREST : HDR_ROUNDING_OTHER;
}

/* The driver's rounding into half-float targets, probed by the first frame that needs it
 * (one that resolves in the lighting pass, or upsamples the half-size AO term there). */
static int hdr_rounding(em_pipeline *p, const em_pass_inputs *in)
{
    if (p->hdr_rounding == HDR_ROUNDING_UNKNOWN)
        p->hdr_rounding = probe_hdr_rounding(p, in);
    return p->hdr_rounding;
}

/* Where nothing reads the frame's HDR image (PNG frames: no EXR beauty, no API caller)
 * and the output is its size (no --ssaa), the lighting and flat passes tone-map into the
 * output target themselves and the resolve pass is skipped: the demo at 1280x720,
 * lighting, flat and resolve 60.9 -> 57.3 ms (bench/README.md). The same bytes: they
 * round each value as the HDR target would store it (shaders/half_store.glsl), which an
 * unknown rounding (HDR_ROUNDING_OTHER) would not promise, so there the resolve pass
 * stays. */
static bool lighting_resolves(em_pipeline *p, const em_pass_inputs *in)
{
    if (in->need_hdr || p->ssaa != 1)
        return false;
    return hdr_rounding(p, in) != HDR_ROUNDING_OTHER;
}

/* Both passes give the same bytes; one timer slot ("lighting") for either. */
static bool lighting_pass(em_pipeline *p, const em_pass_inputs *in)
{
    p->lighting_resolved = lighting_resolves(p, in);
    if (lighting_upsamples_ao(in->params))
        hdr_rounding(p, in); /* the term is rounded as its R16F target would store it */
    p->lit_by = lighting_path(in->params->lighting, in->state);
    if (p->lit_by == EM_LIGHTING_FRAGMENT)
        fragment_lighting_pass(p, in);
    else
        tiled_lighting_pass(p, in);
    return true;
}

static bool forward_pass(em_pipeline *p, const em_pass_inputs *in)
{
    float background[4];
    hdr_background(in->params, background);
    begin_surface_pass(p, p->hdr_fbo, 1, background);
    upload_lights(p, in->state);
    draw_lit_meshes(p, EM_MESH_FORWARD, in, FACES_OF_MATERIAL);
    return true;
}

/* A [flat] instance shows the colour of its first attached light, or white. */
static const float *flat_color(const em_instance_def *instance)
{
    static const float white[3] = {1, 1, 1};
    return instance->light_count > 0 ? instance->lights[0].color : white;
}

static bool flat_pass(em_pipeline *p, const em_pass_inputs *in)
{
    const em_frame_state *state = in->state;
    if (state->flat_draw_count == 0)
        return false;
    int v = p->lighting_resolved; /* into the output target, as the lighting pass */
    glBindFramebuffer(GL_FRAMEBUFFER, v ? p->output_fbo : p->hdr_fbo);
    glEnable(GL_DEPTH_TEST);
    glDepthMask(GL_TRUE);
    em_programs_use(&p->programs, v ? EM_PROGRAM_FLAT_RESOLVES : EM_PROGRAM_FLAT);
    const em_flat_uniforms *u = &p->programs.flat_uniforms[v];
    set_tonemap(p, &u->tonemap, in->params);
    glUniformMatrix4fv(u->view_projection, 1, GL_FALSE,
                       (const float *)state->camera.view_projection);
    for (int d = 0; d < state->flat_draw_count; d++) {
        em_draw_item item = state->flat_draws[d];
        glUniformMatrix4fv(u->model, 1, GL_FALSE,
                           (const float *)state->instance_matrices[item.instance]);
        glUniform3fv(u->color, 1, flat_color(&in->scene->instances[item.instance]));
        draw_mesh(p, in->assets->instance_model[item.instance], item.mesh);
    }
    return true;
}

static void set_resolve(em_pipeline *p, const em_pass_inputs *in, bool raw)
{
    const em_programs *g = &p->programs;
    em_programs_use(&p->programs, EM_PROGRAM_RESOLVE);
    set_tonemap(p, &g->resolve_tonemap, in->params);
    glUniform1i(g->resolve_ssaa, p->ssaa);
    glUniform1i(g->resolve_raw, raw);
    glUniform1i(g->resolve_keep_alpha, in->params->transparent);
}

/* raw: the box-filtered linear HDR image into the filtered target (--ssaa), for EXR
 * files; else the tone-mapped, encoded image into the output target. */
static void resolve_into(em_pipeline *p, const em_pass_inputs *in, bool raw)
{
    set_resolve(p, in, raw);
    glBindTextureUnit(EM_UNIT_HDR, p->hdr_texture);
    fullscreen_pass_sized(raw ? p->filtered_fbo : p->output_fbo, p->programs.resolve, p, true);
}

/* The output's value at the background for this frame's look (pipeline.h). */
static const float *resolved_background(em_pipeline *p, const em_pass_inputs *in)
{
    em_resolved_background *b = &p->resolved_background;
    const em_frame_params *params = in->params;
    float texel[4];
    hdr_background(params, texel);
    const float look[8] = {texel[0], texel[1], texel[2], texel[3], params->exposure,
                           (float)params->tonemap, params->srgb, params->transparent};
    if (b->known && memcmp(look, b->look, sizeof look) == 0)
        return b->value;
    glClearNamedFramebufferfv(b->hdr_fbo, GL_COLOR, 0, texel);
    set_resolve(p, in, false);
    glBindTextureUnit(EM_UNIT_HDR, b->hdr_texture);
    fullscreen_pass_into(b->fbo, p->programs.resolve, p, 1, 1);
    if (p->bit_depth == 16) {
        GLushort code[4];
        glGetTextureImage(b->texture, 0, GL_RGBA, GL_UNSIGNED_SHORT, sizeof code, code);
        for (int c = 0; c < 4; c++)
            b->value[c] = code[c] / 65535.0f; /* clears back to the same code */
    } else {
        GLubyte code[4];
        glGetTextureImage(b->texture, 0, GL_RGBA, GL_UNSIGNED_BYTE, sizeof code, code);
        for (int c = 0; c < 4; c++)
            b->value[c] = code[c] / 255.0f;
    }
    memcpy(b->look, look, sizeof look);
    b->known = true;
    return b->value;
}

/* With --ssaa the HDR image read back (EXR beauty) is the filtered one. */
static void filter_hdr(em_pipeline *p, const em_pass_inputs *in)
{
    if (p->ssaa > 1)
        resolve_into(p, in, true);
}

/* Without --ssaa the output target has the G-buffer's depth: only covered pixels (lit,
 * forward or flat) are resolved, the rest set to the resolved background. */
static bool resolve_pass(em_pipeline *p, const em_pass_inputs *in)
{
    if (p->lighting_resolved)
        return false; /* nothing to do: its slot is timed 0 */
    filter_hdr(p, in);
    if (p->ssaa > 1) {
        resolve_into(p, in, false);
        return true;
    }
    const float *outside = resolved_background(p, in);
    set_resolve(p, in, false);
    glBindTextureUnit(EM_UNIT_HDR, p->hdr_texture);
    em_gl_draw_covered(p->output_fbo, p->width, p->height, p->empty_vertex_array, outside);
    return true;
}

/* At half size the full-size AO targets are filled only for the AO AOVs: the raw term,
 * and the denoised one (the raw one again when the blur is off). */
static void upsample_ao_for(em_pipeline *p, em_aov aov, const em_frame_params *params)
{
    if ((aov != EM_AOV_SSAO && aov != EM_AOV_SSAO_RAW) || !params->ssao || !ao_half(params))
        return;
    em_pipeline_need_full_ao_targets(p);
    em_ao_targets targets = ao_targets(p);
    if (aov == EM_AOV_SSAO && params->ssao_blur)
        em_ao_pass_upsample_denoised(&p->ao_pass, &targets);
    else
        em_ao_pass_upsample_raw(&p->ao_pass, &targets);
}

void em_pass_draw_aov(em_pipeline *p, em_aov aov, bool visualise, const em_frame_state *state,
                      const em_frame_params *params)
{
    if (em_aov_describe(aov)->needs_ids)
        em_pipeline_need_id_targets(p); /* zeros where no frame filled them */
    if (!visualise)
        em_pipeline_need_aov_target(p);
    upsample_ao_for(p, aov, params);
    const em_buffer_variant *u = em_programs_buffer(&p->programs, (int)aov);
    glUseProgram(u->program); /* 0 where it failed: the pass draws nothing */
    glUniform1i(u->visualise, visualise);
    glUniform1i(u->srgb, params->srgb);
    glUniform4f(u->bounds, state->scene_center[0], state->scene_center[1],
                state->scene_center[2], state->scene_radius);
    float low = params->has_depth_range ? params->depth_range[0] : params->near_plane;
    float high = params->has_depth_range ? params->depth_range[1] : params->far_plane;
    glUniform2f(u->depth_range, low, high);
    glUniform1f(u->far, params->far_plane);
    glUniform1f(u->shininess_range, EM_SHININESS_VIEW_RANGE);
    glUniform1i(u->ssaa, p->ssaa);
    glUniform1f(u->motion_range, EM_MOTION_VIEW_FRACTION * (float)(p->out_width > p->out_height ? p->out_width : p->out_height));
    bind_gbuffer(p, params);
    fullscreen_pass_sized(visualise ? p->output_fbo : p->aov_fbo, u->program, p, true);
}

/* --mode position|normal|...: the buffer's picture is the frame. */
static bool view_pass(em_pipeline *p, const em_pass_inputs *in)
{
    filter_hdr(p, in);
    em_pass_draw_aov(p, in->params->view_aov, true, in->state, in->params);
    return true;
}

/* ---------------------------------------------------------------- when they run */

static bool is_floor(const em_pass_inputs *in)
{
    return in->params->mode == EM_MODE_FLOOR;
}

static bool is_forward(const em_pass_inputs *in)
{
    return in->params->mode == EM_MODE_FORWARD;
}

static bool is_view(const em_pass_inputs *in)
{
    return in->params->mode == EM_MODE_VIEW;
}

static bool fills_gbuffer(const em_pass_inputs *in)
{
    return !is_floor(in) && (!is_forward(in) || in->need_gbuffer);
}

static bool runs_blur(const em_pass_inputs *in)
{
    return fills_gbuffer(in) && in->params->ssao;
}

static bool lights_gbuffer(const em_pass_inputs *in)
{
    return !is_floor(in) && !is_forward(in);
}

static bool not_floor(const em_pass_inputs *in)
{
    return !is_floor(in);
}

static bool resolves(const em_pass_inputs *in)
{
    return !is_floor(in) && !is_view(in);
}

/* ---------------------------------------------------------------- the table */

enum { SLOT_GEOMETRY, SLOT_SSAO, SLOT_BLUR, SLOT_LIGHTING, SLOT_FLAT, SLOT_RESOLVE };

static const em_pass PASSES[] = {
    {"geometry", SLOT_GEOMETRY, fills_gbuffer, geometry_pass},
    {"floor", SLOT_GEOMETRY, is_floor, floor_pass},
    {"ssao", SLOT_SSAO, fills_gbuffer, ssao_pass},
    {"blur", SLOT_BLUR, runs_blur, blur_pass},
    {"lighting", SLOT_LIGHTING, lights_gbuffer, lighting_pass},
    {"forward", SLOT_LIGHTING, is_forward, forward_pass},
    {"flat", SLOT_FLAT, not_floor, flat_pass},
    {"resolve", SLOT_RESOLVE, resolves, resolve_pass},
    {"view", SLOT_RESOLVE, is_view, view_pass},
    {"floor-output", SLOT_RESOLVE, is_floor, floor_output_pass},
};

const em_pass *em_passes(int *count)
{
    *count = (int)(sizeof PASSES / sizeof PASSES[0]);
    return PASSES;
}

int em_pass_slot_count(void)
{
    return PASSES[sizeof PASSES / sizeof PASSES[0] - 1].slot + 1;
}

const char *em_pass_slot_name(int slot)
{
    for (size_t i = 0; i < sizeof PASSES / sizeof PASSES[0]; i++)
        if (PASSES[i].slot == slot)
            return PASSES[i].name;
    return "?";
}
