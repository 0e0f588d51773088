/* programs: program building and uniform lookup. */
#include "programs.h"

#include <stdio.h>
#include <string.h>

#include "gl_util.h"
#include "timing.h"

static const char *const GBUFFER_LIBRARY[] = {EM_SCREEN_GBUFFER, NULL};
/* The programs that draw meshes (programs.h, em_mesh_program). Without the ids the
 * vertex shader's two clip positions are not interpolated, which on Sponza at 1280x720
 * keeps llvmpipe's binned triangles 21-25 MB smaller. */
static const char *const GEOMETRY_LIBRARIES[] = {"material.glsl", "gbuffer.glsl", NULL};
static const char *const GEOMETRY_IDS_LIBRARIES[] = {"#define EM_GEOMETRY_IDS\n", "material.glsl",
                                                     "gbuffer.glsl", NULL};
static const char *const FORWARD_LIBRARIES[] = {"material.glsl", "shading.glsl", NULL};
/* The culling pass of the tiled lighting reads the lights (shading.glsl) and the
 * G-buffer's depth, and writes the masks (MASKS: their layout). The lighting programs
 * (lighting.frag.glsl) are shading.glsl untiled or (TILES) reading the masks, (HALF_AO)
 * upsampling the half-size AO term, and (RESOLVES) tone-mapping into the output target
 * (programs.h). */
#define TILES "#define EM_LIGHT_TILES\n"
#define HALF_AO "#define EM_AO_HALF\n", "half_store.glsl"
#define RESOLVES "#define EM_LIGHTING_RESOLVES\n", "half_store.glsl", "tonemap.glsl"
#define LIT "shading.glsl", EM_SCREEN_GBUFFER, "ao_term.glsl"
#define MASKS "tile_lights.glsl", NULL
static const char *const LIGHT_CULL_LIBRARIES[] = {"shading.glsl", "gbuffer.glsl", MASKS};
/* A family's library lists, one per variant in the variants' order (programs.h), each
 * NULL-padded to VARIANT_LIST entries; `...` is the family's own, NULL-terminated. */
enum { VARIANT_LIST = 12 };
#define VARIANT_LISTS(...)                                                                 \
    {{__VA_ARGS__}, {HALF_AO, __VA_ARGS__}, {RESOLVES, __VA_ARGS__},                          \
     {RESOLVES, HALF_AO, __VA_ARGS__}}
_Static_assert(EM_LIGHTING_HALF_AO_VARIANT == 1 && EM_LIGHTING_RESOLVES_VARIANT == 2 &&
                   EM_LIGHTING_VARIANTS == 4,
               "VARIANT_LISTS and LIGHTING below are in the variants' order");
static const char *const TILED_LIBRARIES[][VARIANT_LIST] = VARIANT_LISTS(TILES, LIT, MASKS);
static const char *const UNTILED_LIBRARIES[][VARIANT_LIST] = VARIANT_LISTS(LIT, NULL);
static const char *const FLAT_RESOLVES_LIBRARIES[] = {RESOLVES, NULL};
static const char *const RESOLVE_LIBRARIES[] = {"half_store.glsl", "tonemap.glsl", NULL};

static GLint uniform(GLuint program, const char *name)
{
    return glGetUniformLocation(program, name);
}

static void material_uniforms(GLuint program, em_material_uniforms *u)
{
    u->model = uniform(program, "u_model");
    u->normal_matrix = uniform(program, "u_normal_matrix");
    u->view_projection = uniform(program, "u_view_projection");
    u->diffuse_color = uniform(program, "u_diffuse_color");
    u->shininess = uniform(program, "u_shininess");
    u->specular_intensity = uniform(program, "u_specular_intensity");
    u->emissive_color = uniform(program, "u_emissive_color");
    u->metallic = uniform(program, "u_metallic");
    u->roughness = uniform(program, "u_roughness");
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

/* ---------------------------------------------------------------- look-ups */

int em_program_variant(const GLuint *slots, int count, GLuint program)
{
    for (int v = 1; v < count; v++)
        if (slots[v] == program)
            return v;
    return 0;
}

static void tonemap_uniforms(GLuint program, em_tonemap_uniforms *u)
{
    u->exposure_scale = uniform(program, "u_exposure_scale");
    u->tonemap = uniform(program, "u_tonemap");
    u->srgb = uniform(program, "u_srgb");
    u->half_truncates = uniform(program, "u_half_truncates");
}

static void locate_mesh(void *owner, GLuint program)
{
    em_mesh_variant *variant = owner;
    material_uniforms(program, &variant->material);
    shading_uniforms(program, &variant->shading); /* -1 but in the forward program */
}

static void locate_flat(void *owner, GLuint program)
{
    em_programs *p = owner;
    em_flat_uniforms *u = &p->flat_uniforms[em_program_variant(p->flat, 2, program)];
    u->model = uniform(program, "u_model");
    u->view_projection = uniform(program, "u_view_projection");
    u->color = uniform(program, "u_color");
    tonemap_uniforms(program, &u->tonemap);
}

static void locate_ssao(void *owner, GLuint program)
{
    em_programs *p = owner;
    p->ssao_radius = uniform(program, "u_radius");
    p->ssao_bias = uniform(program, "u_bias");
    p->ssao_noise_scale = uniform(program, "u_noise_scale");
    p->ssao_scale = uniform(program, "u_scale");
}

static void locate_light_cull(void *owner, GLuint program)
{
    em_programs *p = owner;
    p->light_cull_light_count = uniform(program, "u_light_count");
    p->light_cull_cull = uniform(program, "u_cull");
    p->light_cull_tile_columns = uniform(program, "u_tile_columns");
}

static void lighting_uniforms_of(GLuint program, em_lighting_uniforms *u)
{
    shading_uniforms(program, &u->shading);
    tonemap_uniforms(program, &u->tonemap);
    u->background = uniform(program, "u_background");
    u->tile_columns = uniform(program, "u_tile_columns");
}

/* slots' variant of program, its uniforms into u[variant] */
static void lighting_uniforms(const GLuint slots[EM_LIGHTING_VARIANTS], GLuint program,
                              em_lighting_uniforms u[EM_LIGHTING_VARIANTS])
{
    lighting_uniforms_of(program, &u[em_program_variant(slots, EM_LIGHTING_VARIANTS, program)]);
}

static void locate_unrolled_lighting(void *owner, GLuint program)
{
    em_unrolled_lighting *unrolled = owner;
    lighting_uniforms_of(program, &unrolled->uniforms);
}

static void locate_lighting(void *owner, GLuint program)
{
    em_programs *p = owner;
    lighting_uniforms(p->lighting, program, p->lighting_uniforms);
}

static void locate_lighting_fragment(void *owner, GLuint program)
{
    em_programs *p = owner;
    lighting_uniforms(p->lighting_fragment, program, p->lighting_fragment_uniforms);
}

static void locate_resolve(void *owner, GLuint program)
{
    em_programs *p = owner;
    tonemap_uniforms(program, &p->resolve_tonemap);
    p->resolve_ssaa = uniform(program, "u_ssaa");
    p->resolve_raw = uniform(program, "u_raw");
    p->resolve_keep_alpha = uniform(program, "u_keep_alpha");
}

static void locate_buffer(void *owner, GLuint program)
{
    em_buffer_variant *u = owner;
    u->visualise = uniform(program, "u_visualise");
    u->srgb = uniform(program, "u_srgb");
    u->bounds = uniform(program, "u_bounds");
    u->depth_range = uniform(program, "u_depth_range");
    u->far = uniform(program, "u_far");
    u->shininess_range = uniform(program, "u_shininess_range");
    u->ssaa = uniform(program, "u_ssaa");
    u->motion_range = uniform(program, "u_motion_range");
}

/* ---------------------------------------------------------------- the table */

#define SCREEN "fullscreen.vert.glsl"
#define AT(field) offsetof(em_programs, field)

static const em_program_def PROGRAMS[EM_PROGRAM_COUNT] = {
    [EM_PROGRAM_FLAT] = {AT(flat[0]), "flat.vert.glsl", "flat.frag.glsl", NULL, locate_flat},
    [EM_PROGRAM_FLAT_RESOLVES] = {AT(flat[1]), "flat.vert.glsl", "flat.frag.glsl",
                                  FLAT_RESOLVES_LIBRARIES, locate_flat},
    [EM_PROGRAM_SSAO] = {AT(ssao), SCREEN, "ssao.frag.glsl", GBUFFER_LIBRARY, locate_ssao},
    [EM_PROGRAM_BLUR] = {AT(blur), SCREEN, "blur.frag.glsl", NULL, NULL},
    [EM_PROGRAM_LIGHT_CULL] = {AT(light_cull), NULL, "light_cull.comp.glsl",
                               LIGHT_CULL_LIBRARIES, locate_light_cull},
#define LIGHTING(id, slots, libraries, locate)                                             \
    [id] = {AT(slots[0]), SCREEN, "lighting.frag.glsl", libraries[0], locate},                \
    [id + 1] = {AT(slots[1]), SCREEN, "lighting.frag.glsl", libraries[1], locate},            \
    [id + 2] = {AT(slots[2]), SCREEN, "lighting.frag.glsl", libraries[2], locate},            \
    [id + 3] = {AT(slots[3]), SCREEN, "lighting.frag.glsl", libraries[3], locate}
    LIGHTING(EM_PROGRAM_LIGHTING, lighting, TILED_LIBRARIES, locate_lighting),
    LIGHTING(EM_PROGRAM_LIGHTING_FRAGMENT, lighting_fragment, UNTILED_LIBRARIES,
             locate_lighting_fragment),
    [EM_PROGRAM_RESOLVE] = {AT(resolve), SCREEN, "resolve.frag.glsl", RESOLVE_LIBRARIES,
                            locate_resolve},
    [EM_PROGRAM_FLOOR] = {AT(floor), SCREEN, "floor.frag.glsl", GBUFFER_LIBRARY, NULL},
};

/* ---------------------------------------------------------------- keyed families */

/* Programs built once per value of a key that the shader reads as a constant: the mesh
 * programs by their materials' maps (EM_MATERIAL_MAPS), the buffer program by its
 * quantity (EM_BUFFER_AOV). llvmpipe runs both sides of a branch on a uniform, fetches
 * included, so a uniform would cost each variant the work of all. Each def's field is
 * the variant's program, its owner the variant. */
#define KEYED(type, vertex, fragment, libraries, locate)                                   \
    {offsetof(type, program), vertex, fragment, libraries, locate}
static const em_program_def MESH_PROGRAMS[EM_MESH_PROGRAM_KINDS] = {
    [EM_MESH_GEOMETRY] = KEYED(em_mesh_variant, "geometry.vert.glsl", "geometry.frag.glsl",
                               GEOMETRY_LIBRARIES, locate_mesh),
    [EM_MESH_GEOMETRY_IDS] = KEYED(em_mesh_variant, "geometry.vert.glsl", "geometry.frag.glsl",
                                   GEOMETRY_IDS_LIBRARIES, locate_mesh),
    [EM_MESH_BACK_DEPTH] = KEYED(em_mesh_variant, "geometry.vert.glsl", "back_depth.frag.glsl",
                                 GEOMETRY_LIBRARIES, locate_mesh),
    [EM_MESH_FORWARD] = KEYED(em_mesh_variant, "geometry.vert.glsl", "forward.frag.glsl",
                              FORWARD_LIBRARIES, locate_mesh),
};
static const em_program_def BUFFER_PROGRAM =
    KEYED(em_buffer_variant, SCREEN, "buffer.frag.glsl", GBUFFER_LIBRARY, locate_buffer);
/* the untiled lighting program's variants, each built for light counts */
#define UNROLLED(variant)                                                                  \
    KEYED(em_unrolled_lighting, SCREEN, "lighting.frag.glsl", UNTILED_LIBRARIES[variant],   \
          locate_unrolled_lighting)
static const em_program_def UNROLLED_LIGHTING[EM_LIGHTING_VARIANTS] = {
    UNROLLED(0), UNROLLED(1), UNROLLED(2), UNROLLED(3)};

/* the most libraries a def lists (a lighting variant's list, NULL-terminated) */
enum { EM_MOST_LIBRARIES = VARIANT_LIST - 1 };

/* Builds def's program into owner with the source `first` (written at run time) in front
 * of its libraries. */
static void need_with_first(em_program_book *book, void *owner, const em_program_def *def,
                            const char *first)
{
    const char *libraries[EM_MOST_LIBRARIES + 2] = {first};
    for (int i = 0; def->libraries && i < EM_MOST_LIBRARIES && def->libraries[i]; i++)
        libraries[i + 1] = def->libraries[i];
    em_program_def with_first = *def;
    with_first.libraries = libraries;
    em_program_need(book, owner, &with_first);
}

/* Builds family's program into variant (its `tried` says whether that was done), the
 * fragment shader given "#define NAME key" before the family's libraries. */
static void need_keyed(em_program_book *book, void *variant, bool *tried,
                       const em_program_def *family, const char *name, unsigned key)
{
    if (*tried) /* a failed build is not tried again every draw */
        return;
    *tried = true;
    char define[64];
    snprintf(define, sizeof define, "#define %s %u\n", name, key);
    need_with_first(book, variant, family, define);
}

unsigned em_material_maps(const em_material *m)
{
    unsigned maps = 0;
    if (m->diffuse_image != EM_NO_IMAGE)
        maps |= EM_MAP_DIFFUSE;
    if (m->specular_image != EM_NO_IMAGE)
        maps |= EM_MAP_SPECULAR;
    if (m->normal_image != EM_NO_IMAGE)
        maps |= EM_MAP_NORMAL;
    bool emits = m->emissive_color[0] != 0.0f || m->emissive_color[1] != 0.0f ||
                 m->emissive_color[2] != 0.0f;
    if (emits) /* zero times its map is zero: the map is not read */
        maps |= m->emissive_image != EM_NO_IMAGE ? EM_MAP_EMISSION | EM_MAP_EMISSIVE
                                                 : EM_MAP_EMISSION;
    if (m->occlusion_image != EM_NO_IMAGE)
        maps |= EM_MAP_OCCLUSION;
    if (m->metallic_roughness)
        maps |= m->metallic_roughness_image != EM_NO_IMAGE
                    ? EM_MAP_METALLIC_MODEL | EM_MAP_METALLIC_ROUGHNESS
                    : EM_MAP_METALLIC_MODEL;
    if (m->alpha_source == EM_ALPHA_OPACITY_MAP)
        maps |= EM_MAP_OPACITY;
    else if (m->alpha_source == EM_ALPHA_BASE_COLOR)
        maps |= EM_MAP_BASE_ALPHA;
    return maps;
}

/* GTAO's back faces read only what the alpha test does: materials that differ in the
 * rest share a variant. */
static unsigned alpha_test_maps(unsigned maps)
{
    unsigned alpha = maps & (EM_MAP_OPACITY | EM_MAP_BASE_ALPHA);
    return (alpha & EM_MAP_BASE_ALPHA) ? alpha | (maps & EM_MAP_DIFFUSE) : alpha;
}

const em_mesh_variant *em_programs_mesh(em_programs *programs, em_mesh_program kind,
                                        unsigned maps)
{
    if (kind == EM_MESH_BACK_DEPTH)
        maps = alpha_test_maps(maps);
    em_mesh_variant *variant = &programs->meshes[kind][maps];
    need_keyed(&programs->book, variant, &variant->tried, &MESH_PROGRAMS[kind],
               "EM_MATERIAL_MAPS", maps);
    return variant;
}

/* Whether light_count has unrolled programs or may get them now, and if it may, counts it
 * in: the run's first EM_MOST_UNROLLED_COUNTS counts do. */
static bool claim_unrolled_count(em_programs *programs, int light_count)
{
    for (int i = 0; i < programs->unrolled_count_total; i++)
        if (programs->unrolled_counts[i] == light_count)
            return true;
    if (programs->unrolled_count_total == EM_MOST_UNROLLED_COUNTS)
        return false;
    programs->unrolled_counts[programs->unrolled_count_total++] = light_count;
    return true;
}

static bool same_unrolled_key(const em_unrolled_key *a, const em_unrolled_key *b)
{
    return a->light_count == b->light_count && a->tonemap == b->tonemap &&
           a->srgb == b->srgb && a->half_truncates == b->half_truncates &&
           a->emission == b->emission;
}

/* The source a key puts in front of the program (lighting.frag.glsl, tonemap.glsl,
 * half_store.glsl): the constants, then " EM_LIGHT(i)" for each light. */
_Static_assert(EM_MAX_UNROLLED_LIGHTS <= 100, "two digits a light index");
enum { UNROLLED_LIGHT_BYTES = sizeof " EM_LIGHT(99)" - 1 };
enum { UNROLLED_SOURCE_BYTES = 256 + EM_MAX_UNROLLED_LIGHTS * UNROLLED_LIGHT_BYTES };

static void unrolled_source(const em_unrolled_key *key, char source[UNROLLED_SOURCE_BYTES])
{
    size_t size = UNROLLED_SOURCE_BYTES;
    int length = snprintf(source, size,
                          "#define EM_FIXED_TONEMAP %d\n#define EM_FIXED_SRGB %s\n"
                          "#define EM_FIXED_HALF_TRUNCATES %s\n%s#define EM_UNROLLED_LIGHTS",
                          key->tonemap, key->srgb ? "true" : "false",
                          key->half_truncates ? "true" : "false",
                          key->emission ? "" : "#define EM_NO_EMISSION\n");
    for (int i = 0; i < key->light_count; i++)
        length += snprintf(source + length, size - (size_t)length, " EM_LIGHT(%d)", i);
    snprintf(source + length, size - (size_t)length, "\n");
}

const em_unrolled_lighting *em_programs_unrolled_lighting(em_programs *programs, int variant,
                                                          const em_unrolled_key *key)
{
    int count = key->light_count;
    if (count < 0 || count > EM_MAX_UNROLLED_LIGHTS || !claim_unrolled_count(programs, count))
        return NULL;
    em_unrolled_lighting *unrolled = &programs->unrolled_lighting[variant][count];
    if (unrolled->tried) /* a failed build is not tried again every frame */
        return same_unrolled_key(&unrolled->key, key) ? unrolled : NULL;
    unrolled->tried = true;
    unrolled->key = *key;
    char source[UNROLLED_SOURCE_BYTES];
    unrolled_source(key, source);
    need_with_first(&programs->book, unrolled, &UNROLLED_LIGHTING[variant], source);
    return unrolled;
}

const em_buffer_variant *em_programs_buffer(em_programs *programs, int aov)
{
    em_buffer_variant *variant = &programs->buffers[aov];
    need_keyed(&programs->book, variant, &variant->tried, &BUFFER_PROGRAM, "EM_BUFFER_AOV",
               (unsigned)aov);
    return variant;
}

/* ---------------------------------------------------------------- building */

GLuint em_program_need(em_program_book *book, void *owner, const em_program_def *def)
{
    GLuint *program = (GLuint *)((char *)owner + def->field);
    if (*program)
        return *program;
    double start = em_wall_seconds();
    em_error err = {0};
    *program = def->vertex ? em_gl_program(def->vertex, def->fragment, def->libraries, &err)
                           : em_gl_compute_program(def->fragment, def->libraries, &err);
    if (*program && def->locate) /* after the slot is set: em_program_variant reads it */
        def->locate(owner, *program);
    if (book->built++ == 0)
        book->first_start = start;
    book->seconds += em_wall_seconds() - start;
    if (!*program && !book->failed) {
        book->failed = true;
        book->err = err;
    }
    return *program;
}

void em_programs_init(em_programs *programs)
{
    memset(programs, 0, sizeof *programs);
}

/* "%.9e" prints ten significant digits, more than the nine that read a float back
 * exactly, and always a GLSL float literal (a point and an exponent). */
void em_programs_set_ssao_kernel(em_programs *programs, const float (*kernel)[3], int count)
{
    char *out = programs->ssao_kernel_library;
    char *end = out + sizeof programs->ssao_kernel_library;
    out += snprintf(out, (size_t)(end - out),
                    "#define EM_SSAO_SAMPLES %d\nconst vec3 EM_SSAO_KERNEL[%d] = vec3[%d](",
                    count, count, count);
    for (int i = 0; i < count && out < end; i++)
        out += snprintf(out, (size_t)(end - out), "%svec3(%.9e, %.9e, %.9e)", i ? ", " : "",
                        (double)kernel[i][0], (double)kernel[i][1], (double)kernel[i][2]);
    if (out < end)
        snprintf(out, (size_t)(end - out), ");\n");
}

bool em_programs_need(em_programs *programs, em_program_id id)
{
    if (!programs->tried[id]) { /* a failed build is not tried again every frame */
        programs->tried[id] = true;
        if (id == EM_PROGRAM_SSAO) /* its kernel's source first */
            need_with_first(&programs->book, programs, &PROGRAMS[id],
                            programs->ssao_kernel_library);
        else
            em_program_need(&programs->book, programs, &PROGRAMS[id]);
    }
    return *(const GLuint *)((const char *)programs + PROGRAMS[id].field) != 0;
}

GLuint em_programs_use(em_programs *programs, em_program_id id)
{
    em_programs_need(programs, id);
    GLuint program = *(const GLuint *)((const char *)programs + PROGRAMS[id].field);
    glUseProgram(program);
    return program;
}

void em_programs_destroy(em_programs *p)
{
    for (int i = 0; i < EM_PROGRAM_COUNT; i++)
        glDeleteProgram(*(GLuint *)((char *)p + PROGRAMS[i].field)); /* 0 is ignored */
    for (int kind = 0; kind < EM_MESH_PROGRAM_KINDS; kind++)
        for (int maps = 0; maps < EM_MATERIAL_VARIANTS; maps++)
            glDeleteProgram(p->meshes[kind][maps].program);
    for (int aov = 0; aov < EM_AOV_COUNT; aov++)
        glDeleteProgram(p->buffers[aov].program);
    for (int v = 0; v < EM_LIGHTING_VARIANTS; v++)
        for (int count = 0; count <= EM_MAX_UNROLLED_LIGHTS; count++)
            glDeleteProgram(p->unrolled_lighting[v][count].program);
    memset(p, 0, sizeof *p);
}
