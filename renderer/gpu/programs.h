/* programs: the shader programs of the pipeline with the uniform locations its passes
 * set, each built from the embedded sources the first time a pass needs it (a frame
 * compiles only what its mode, AO method, lighting path and AOVs use), and the book of
 * what building them cost. A new program is one entry of the table in programs.c (its
 * shaders and its uniform look-up), its id in em_program_id and its fields here; the
 * programs built once per value of a key (the mesh programs by their materials' maps,
 * the buffer program by its quantity, the unrolled lighting by its light count) are a
 * family's def there and a variant here. */
#ifndef EM_PROGRAMS_H
#define EM_PROGRAMS_H

#include <epoxy/gl.h>
#include <stdbool.h>
#include <stddef.h>

#include "assets.h" /* em_material */
#include "error.h"
#include "shader_shared.h" /* texture units, the light buffer binding */

/* Material uniforms, shared by the programs that draw meshes (which maps a material
 * has is not among them: a program is built for each set, em_programs_mesh). */
typedef struct {
    GLint model, normal_matrix, view_projection;
    GLint diffuse_color, shininess;
    GLint specular_intensity, emissive_color, metallic, roughness, opacity_has_alpha, opacity,
        alpha_cutoff;
    GLint ids, frame_size, next_model, next_view_projection; /* id and motion targets */
} em_material_uniforms;

/* Lighting uniforms (shaders/shading.glsl), shared by both lighting programs and forward. */
typedef struct {
    GLint light_count, camera_position, attenuation, ambient;
} em_shading_uniforms;

/* Tone mapping uniforms (shaders/tonemap.glsl): the resolve program's, and those of the
 * lighting and flat variants that write the output target themselves; half_truncates
 * also in the lighting variants that upsample the half-size AO term. -1 where a program
 * has none: setting it is then ignored. */
typedef struct {
    GLint exposure_scale, tonemap, srgb;
    GLint half_truncates; /* half_store.glsl: resolving, and the half-size AO term */
} em_tonemap_uniforms;

/* The uniforms of a lighting program (shaders/lighting.frag.glsl); tile_columns is -1 in
 * the untiled ones. */
typedef struct {
    em_shading_uniforms shading;
    em_tonemap_uniforms tonemap;
    GLint background, tile_columns;
} em_lighting_uniforms;

typedef struct {
    GLint model, view_projection, color;
    em_tonemap_uniforms tonemap;
} em_flat_uniforms;

/* The buffer program (shaders/buffer.frag.glsl): one G-buffer quantity as an image, for
 * the AOVs and the --mode views, one program for each quantity (em_programs_buffer). */
typedef struct {
    GLuint program; /* 0 until built, and where the build failed */
    bool tried;
    GLint visualise, srgb, bounds, depth_range, far, shininess_range, motion_range, ssaa;
} em_buffer_variant;

/* Compile time and the first failure of the programs built so far. */
typedef struct {
    double seconds;     /* in all */
    double first_start; /* em_wall_seconds when the first build began */
    int built;
    bool failed;
    em_error err;       /* the first failure's (exit 5) */
} em_program_book;

/* One program: its shaders and what to look up once it is linked. The owner (em_programs,
 * em_ao_pass) holds its id at `field`. */
typedef struct {
    size_t field;                 /* offsetof(owner's type, its GLuint) */
    const char *vertex;           /* NULL: `fragment` is a compute shader */
    const char *fragment;
    const char *const *libraries; /* prepended to the fragment or compute shader */
    void (*locate)(void *owner, GLuint program); /* uniforms and sampler units, or NULL */
} em_program_def;

/* Builds def's program into owner unless it is there (or failed before); the time and
 * a failure go to book. Returns the program, 0 on a failure. */
GLuint em_program_need(em_program_book *book, void *owner, const em_program_def *def);
/* For a look-up shared by a program's variants, held in slots[0 .. count-1]: which one
 * `program` is (em_program_need puts it in its slot before the look-up). */
int em_program_variant(const GLuint *slots, int count, GLuint program);

/* A lighting program's variants (lighting.frag.glsl), in this order after its id: the
 * full-size AO term or the half-size one upsampled (EM_AO_HALF), each writing the HDR
 * target or tone-mapping into the output target (EM_LIGHTING_RESOLVES). */
enum { EM_LIGHTING_HALF_AO_VARIANT = 1, EM_LIGHTING_RESOLVES_VARIANT = 2, EM_LIGHTING_VARIANTS = 4 };

/* What an unrolled lighting program is built for: constants of its source where the
 * other lighting programs read uniforms (llvmpipe runs every side of a branch on a
 * uniform). */
typedef struct {
    int light_count;
    int tonemap;         /* EM_TONEMAP_* */
    bool srgb;           /* the sRGB transfer */
    bool half_truncates; /* half_store.glsl: the driver's rounding into half floats */
    bool emission;       /* a material emits: the emission target is read */
} em_unrolled_key;

/* The untiled lighting program with its lights unrolled (EM_UNROLLED_LIGHTS) for one
 * key, in one of the EM_LIGHTING_VARIANTS (em_programs_unrolled_lighting). */
typedef struct {
    GLuint program; /* 0 until built, and where the build failed */
    bool tried;
    em_unrolled_key key; /* what it was built for */
    em_lighting_uniforms uniforms;
} em_unrolled_lighting;

/* The most light counts a run builds unrolled programs for: a count of lights in view
 * that keeps changing would otherwise build a program for each value it takes. */
#define EM_MOST_UNROLLED_COUNTS 4

/* The programs that draw meshes with their materials: the G-buffer's, the same writing
 * the id and motion targets too (EM_GEOMETRY_IDS), GTAO's back faces
 * (shaders/back_depth.frag.glsl) and the forward pass's. Each is built in one variant
 * per set of maps, alpha test, model and emission (EM_MAP_* bits) that the materials it
 * draws have. */
typedef enum {
    EM_MESH_GEOMETRY, EM_MESH_GEOMETRY_IDS, EM_MESH_BACK_DEPTH, EM_MESH_FORWARD,
    EM_MESH_PROGRAM_KINDS
} em_mesh_program;

/* One such variant. */
typedef struct {
    GLuint program; /* 0 until built, and where the build failed */
    bool tried;
    em_material_uniforms material;
    em_shading_uniforms shading; /* the forward program's */
} em_mesh_variant;

typedef enum {
    EM_PROGRAM_FLAT, EM_PROGRAM_FLAT_RESOLVES, EM_PROGRAM_SSAO, EM_PROGRAM_BLUR,
    EM_PROGRAM_LIGHT_CULL,
    EM_PROGRAM_LIGHTING, /* + EM_LIGHTING_VARIANTS - 1 variants */
    EM_PROGRAM_LIGHTING_FRAGMENT = EM_PROGRAM_LIGHTING + EM_LIGHTING_VARIANTS,
    EM_PROGRAM_RESOLVE = EM_PROGRAM_LIGHTING_FRAGMENT + EM_LIGHTING_VARIANTS, EM_PROGRAM_FLOOR,
    EM_PROGRAM_COUNT
} em_program_id;

/* The G-buffer library of a full-screen pass's fragment shader: the camera as
 * fullscreen.vert's flat outputs instead of the uniform block (shaders/gbuffer.glsl). */
#define EM_SCREEN_GBUFFER "#define EM_CAMERA_VARYINGS\n", "gbuffer.glsl"

/* The SSAO kernel's source: a #define and an array of EM_MAX_SSAO_SAMPLES vec3 at the
 * most, each component printed in at most 16 characters ("-1.234567890e-05"). */
#define EM_SSAO_KERNEL_SAMPLE_BYTES (sizeof "vec3(, , ), " - 1 + 3 * 16)
#define EM_SSAO_KERNEL_LIBRARY_BYTES (256 + EM_MAX_SSAO_SAMPLES * EM_SSAO_KERNEL_SAMPLE_BYTES)

typedef struct {
    em_program_book book;
    bool tried[EM_PROGRAM_COUNT];

    /* by kind and by the EM_MAP_* bits of the materials drawn (em_programs_mesh) */
    em_mesh_variant meshes[EM_MESH_PROGRAM_KINDS][EM_MATERIAL_VARIANTS];

    GLuint ssao;
    GLint ssao_radius, ssao_bias, ssao_noise_scale, ssao_scale;
    /* its kernel as GLSL constants (em_programs_set_ssao_kernel), put in front of it */
    char ssao_kernel_library[EM_SSAO_KERNEL_LIBRARY_BYTES];

    GLuint blur;

    GLuint light_cull; /* compute: the tiles' light masks, before the tiled lighting */
    GLint light_cull_light_count, light_cull_cull, light_cull_tile_columns;

    /* Each lighting program in EM_LIGHTING_VARIANTS variants, by compile-time switches:
     * a uniform branch would cost the full-size frames the half-size upsample too (demo
     * lighting 49 -> 57 ms). */
    GLuint lighting[EM_LIGHTING_VARIANTS]; /* tiled: a pixel its tile's lights */
    em_lighting_uniforms lighting_uniforms[EM_LIGHTING_VARIANTS];
    GLuint lighting_fragment[EM_LIGHTING_VARIANTS]; /* untiled: every light in view */
    em_lighting_uniforms lighting_fragment_uniforms[EM_LIGHTING_VARIANTS];
    /* the same unrolled, by variant and light count (em_programs_unrolled_lighting) */
    em_unrolled_lighting unrolled_lighting[EM_LIGHTING_VARIANTS][EM_MAX_UNROLLED_LIGHTS + 1];
    int unrolled_counts[EM_MOST_UNROLLED_COUNTS]; /* the counts they were built for */
    int unrolled_count_total;

    GLuint flat[2]; /* [1]: tone-mapped into the output target (EM_LIGHTING_RESOLVES) */
    em_flat_uniforms flat_uniforms[2];

    GLuint resolve;
    em_tonemap_uniforms resolve_tonemap;
    GLint resolve_keep_alpha, resolve_ssaa, resolve_raw;

    GLuint floor; /* --mode floor, the benchmark's reference */

    /* by the EM_AOV_* code of the quantity drawn (em_programs_buffer) */
    em_buffer_variant buffers[EM_AOV_COUNT];
} em_programs;


/* Nothing is compiled yet. */
void em_programs_init(em_programs *programs);
/* The kernel the SSAO program is built with, kernel[0 .. count-1] (count at most
 * EM_MAX_SSAO_SAMPLES), written as GLSL constants: EM_SSAO_SAMPLES and the array
 * EM_SSAO_KERNEL (shaders/ssao.frag.glsl). Before the program's first use. */
void em_programs_set_ssao_kernel(em_programs *programs, const float (*kernel)[3], int count);
/* The programs built, for a pass about to use them: each built on its first need.
 * Returns false when one fails (its id stays 0, so the pass draws nothing; the error is
 * in programs->book). */
bool em_programs_need(em_programs *programs, em_program_id id);
/* em_programs_need, then glUseProgram of it (0 when it failed: the pass draws nothing). */
GLuint em_programs_use(em_programs *programs, em_program_id id);
/* The EM_MAP_* bits of a material: the maps it has, what its alpha test reads, whether
 * it is metallic-roughness and whether it emits. */
unsigned em_material_maps(const em_material *material);
/* The variant of `kind` that draws meshes of a material with the EM_MAP_* bits `maps`
 * (em_material_maps, and where the scene's textures pack maps together), built on its
 * first need (its program 0 when that failed, the error in programs->book); the caller
 * uses it. */
const em_mesh_variant *em_programs_mesh(em_programs *programs, em_mesh_program kind,
                                        unsigned maps);
/* The untiled lighting program of lighting variant `variant` built for key (its lights
 * unrolled), built on its first need in the same way; NULL where there is none: a count
 * over EM_MAX_UNROLLED_LIGHTS, a new count once EM_MOST_UNROLLED_COUNTS have programs, or
 * a key that differs in the rest from the one the count's program was built for (the
 * caller then takes the program with the loop). */
const em_unrolled_lighting *em_programs_unrolled_lighting(em_programs *programs, int variant,
                                                          const em_unrolled_key *key);
/* The buffer program drawing quantity `aov` (an EM_AOV_* code), built on its first need
 * in the same way. */
const em_buffer_variant *em_programs_buffer(em_programs *programs, int aov);
void em_programs_destroy(em_programs *programs);

#endif
