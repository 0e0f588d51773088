/* shader_shared: the numbers C and GLSL must agree on, written once. This file is valid
 * C and valid GLSL: the C side includes it, and the build embeds its text as the prelude
 * of every shader (right after "#version"), so no value is defined in both languages.
 * Keep it to #define lines of plain numbers. */
#ifndef EM_SHADER_SHARED_H
#define EM_SHADER_SHARED_H

/* The largest SSAO kernel (ssao.frag.glsl's EM_SSAO_KERNEL, written by programs.c), and
 * the tiles' size. */
#define EM_MAX_SSAO_SAMPLES 256
#define EM_LIGHT_TILE_SIZE 16

/* Buffer binding of the tiles' light masks (light_cull.comp.glsl writes them, the tiled
 * lighting.frag.glsl reads them). */
#define EM_TILE_LIGHTS_BINDING 1
/* Uniform buffer binding of the per-frame camera block (gbuffer.glsl, gpu/gbuffer.c). */
#define EM_CAMERA_BLOCK_BINDING 1

/* Texture units. */
#define EM_UNIT_VIEW_DEPTH 0 /* G-buffer: view depth, shininess (gbuffer.glsl) */
#define EM_UNIT_NORMAL 1     /* G-buffer: octahedral normal */
#define EM_UNIT_ALBEDO 2
#define EM_UNIT_BACK_DEPTH 2 /* the GTAO pass's: the back faces' view depth */
#define EM_UNIT_AO 3
#define EM_UNIT_AO_TEXELS 2 /* GTAO and its half-size denoise: ao_texel.glsl's texels */
#define EM_UNIT_NOISE 4
#define EM_UNIT_DIFFUSE_MAP 5
#define EM_UNIT_SPECULAR_MAP 6
#define EM_UNIT_NORMAL_MAP 7
#define EM_UNIT_AO_RAW 8
#define EM_UNIT_IDS 9    /* instance, mesh, material ids (unsigned) */
#define EM_UNIT_MOTION 10 /* screen-space motion in pixels */
#define EM_UNIT_EMISSION 11 /* G-buffer: emission, the material's occlusion */
#define EM_UNIT_EMISSIVE_MAP 12
#define EM_UNIT_OCCLUSION_MAP 13
#define EM_UNIT_METALLIC_ROUGHNESS_MAP 14
#define EM_UNIT_OPACITY_MAP 15
/* The lights in view, two RGBA32F texels each, an image unit's (shading.glsl, passes.c
 * upload_lights) */
#define EM_IMAGE_LIGHTS 0
#define EM_LIGHT_TEXELS 2
/* The most lights the fragment lighting pass shades one by one in straight-line code,
 * without a loop (lighting.frag.glsl, EM_UNROLLED_LIGHTS) */
#define EM_MAX_UNROLLED_LIGHTS 64
#define EM_UNIT_HDR 0 /* resolve pass: the lit image */

/* What a material has, as bits of EM_MATERIAL_MAPS: the programs that draw meshes are
 * built once per set of them (gpu/programs.c, shaders/material.glsl). */
#define EM_MAP_DIFFUSE 1
#define EM_MAP_SPECULAR 2
#define EM_MAP_NORMAL 4
#define EM_MAP_EMISSIVE 8
#define EM_MAP_OCCLUSION 16
#define EM_MAP_METALLIC_ROUGHNESS 32 /* read where the material is metallic-roughness */
#define EM_MAP_OPACITY 64            /* alpha test: the opacity map (OBJ map_d) */
#define EM_MAP_BASE_ALPHA 128        /* alpha test: the base colour's alpha */
#define EM_MAP_METALLIC_MODEL 256    /* a metallic-roughness (glTF) material */
#define EM_MAP_EMISSION 512          /* a non-zero emissive colour (EM_MAP_EMISSIVE with it) */
#define EM_MAP_PACKED_METALLIC_ROUGHNESS 1024 /* in the normal map's B, A (gpu_scene.h) */
#define EM_MATERIAL_VARIANTS 2048    /* every set of the bits above */

/* The G-buffer quantities a frame can write as AOVs (files/aov.c names them; the buffer
 * view shader computes them by these codes). */
#define EM_AOV_POSITION 0
#define EM_AOV_NORMAL 1
#define EM_AOV_ALBEDO 2
#define EM_AOV_SPECULAR 3
#define EM_AOV_SHININESS 4
#define EM_AOV_DEPTH 5
#define EM_AOV_SSAO 6     /* blurred */
#define EM_AOV_SSAO_RAW 7 /* before the blur */
#define EM_AOV_INSTANCE 8 /* ids: 0 background, scene order from 1 */
#define EM_AOV_MESH 9
#define EM_AOV_MATERIAL 10
#define EM_AOV_MOTION 11      /* forward screen-space motion in pixels, +X right, +Y down */
#define EM_AOV_CRYPTOMATTE 12 /* EXR layers computed from the ids, no picture */
#define EM_AOV_EMISSION 13 /* the material's emission, added unlit */
#define EM_AOV_COUNT 14

/* Tone maps of the resolve pass. */
#define EM_TONEMAP_NONE 0 /* clamp */
#define EM_TONEMAP_REINHARD 1
#define EM_TONEMAP_ACES 2

#endif
