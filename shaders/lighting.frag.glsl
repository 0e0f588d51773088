// lighting.frag: the deferred lighting pass, a full-screen pass in two variants.
// Untiled (few lights): every pixel is shaded with every light in view. Tiled
// (EM_LIGHT_TILES, many lights): with the lights of its tile only, from the bit masks
// light_cull.comp wrote; that costs the culling pass, so passes.c chooses. Both read the
// lights through the image of shading.glsl. A light the tiles skip would add exactly 0
// (em_shade_light cuts it off at its radius), and the rest are added in ascending order
// by the same code, so both give the same bytes. The untiled one also comes with its
// lights unrolled (EM_UNROLLED_LIGHTS, for a light count fixed when the program is built:
// programs.c), one after another in straight-line code, the same bytes again. Alpha is
// coverage. EM_LIGHTING_RESOLVES (with tonemap.glsl): the pixel tone-mapped into the
// output target instead, where the frame keeps no HDR image (passes.c,
// lighting_resolves).
layout(location = 0) out vec4 out_color;

layout(binding = EM_UNIT_ALBEDO) uniform sampler2D g_albedo_specular;
// 1 x 1 (0, 0, 0, 1) where no material emits (gpu/pipeline.h): every pixel reads that
layout(binding = EM_UNIT_EMISSION) uniform sampler2D g_emission_occlusion;

uniform vec3 u_background;

// adds the pixel's lights to color, summed one at a time (as the forward pass sums them)
// add_lights(color, pixel, g, view_direction, albedo_specular, occlusion)
#ifdef EM_LIGHT_TILES // with tile_lights.glsl
void add_lights(inout vec3 color, ivec2 pixel, EmGeometry g, vec3 view_direction,
                vec4 albedo_specular, float occlusion)
{
    EmLightLoop loop = em_light_loop(g.covered);
    EmLit lit = EmLit(vec3(0.0), vec3(0.0));
    int summaries = em_tile_summaries();
    int first = em_tile_first_word(pixel / EM_LIGHT_TILE_SIZE);
    for (int j = 0; j < summaries; j++) {
        uint used = tile_masks[first + j];
        while (used != 0u) {
            int w = j * 32 + findLSB(used);
            used &= used - 1u;
            uint bits = tile_masks[first + summaries + w];
            while (bits != 0u) {
                int b = findLSB(bits);
                bits &= bits - 1u;
                em_shade_light(w * 32 + b, loop, g.position, g.normal, view_direction,
                               g.shininess, lit);
            }
        }
    }
    color += em_lit_color(lit, albedo_specular.rgb, albedo_specular.a, occlusion);
}
#elif defined(EM_UNROLLED_LIGHTS)
// EM_UNROLLED_LIGHTS is EM_LIGHT(0) EM_LIGHT(1) ... EM_LIGHT(count - 1). llvmpipe keeps a
// loop's lanes apart with masks at every turn and reads a light at the loop's index lane
// by lane; here each light's index is a constant. Same bytes; side by side the demo's
// lighting pass 36.4 -> 27.2 ms (passes.c, fragment_lighting_pass).
void add_lights(inout vec3 color, ivec2 pixel, EmGeometry g, vec3 view_direction,
                vec4 albedo_specular, float occlusion)
{
    EmLightLoop loop = em_light_loop(g.covered);
    EmLit lit = EmLit(vec3(0.0), vec3(0.0));
#define EM_LIGHT(i)                                                                        \
    em_shade_light(i, loop, g.position, g.normal, view_direction, g.shininess, lit);
    EM_UNROLLED_LIGHTS
#undef EM_LIGHT
    color += em_lit_color(lit, albedo_specular.rgb, albedo_specular.a, occlusion);
}
#else
void add_lights(inout vec3 color, ivec2 pixel, EmGeometry g, vec3 view_direction,
                vec4 albedo_specular, float occlusion)
{
    EmLightLoop loop = em_light_loop(g.covered);
    EmLit lit = EmLit(vec3(0.0), vec3(0.0));
    for (int i = 0; i < loop.light_count; i++)
        em_shade_light(i, loop, g.position, g.normal, view_direction, g.shininess, lit);
    color += em_lit_color(lit, albedo_specular.rgb, albedo_specular.a, occlusion);
}
#endif

void main()
{
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    EmGeometry g = em_gbuffer_geometry(pixel); // gbuffer.glsl
    bool covered = g.covered;
    vec4 albedo_specular =
        covered ? em_gbuffer_decode_albedo_specular(texelFetch(g_albedo_specular, pixel, 0))
                : vec4(0.0);
#ifdef EM_NO_EMISSION // built where no material emits (programs.c): the 1 x 1 texture's
    vec4 emission_occlusion = vec4(0.0, 0.0, 0.0, 1.0);
#else
    ivec2 emission_size = textureSize(g_emission_occlusion, 0);
    vec4 emission_occlusion = covered ? texelFetch(g_emission_occlusion, min(pixel, emission_size - 1), 0) : vec4(0.0, 0.0, 0.0, 1.0);
#endif
    float occlusion = covered ? em_ao_term(pixel, g) * emission_occlusion.a : 1.0;
    vec3 view_direction = normalize(u_camera_position - g.position);
    vec3 color = covered ? em_ambient(albedo_specular.rgb, occlusion) : u_background;
    if (covered)
        add_lights(color, pixel, g, view_direction, albedo_specular, occlusion);
    color += emission_occlusion.rgb; // emission is unlit
#ifdef EM_LIGHTING_RESOLVES
    out_color = em_resolved(color); // only covered pixels pass the depth test
#else
    out_color = vec4(color, covered ? 1.0 : 0.0);
#endif
}
