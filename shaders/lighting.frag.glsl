// lighting.frag: the deferred lighting pass for few lights: a full-screen pass that
// shades every pixel with every light in view, read from a uniform block. Without tiles
// there is no depth-range pass, no shared-memory mask and no barriers, which is cheaper
// while the lights are few (passes.c chooses). A light the tiled pass would skip adds
// exactly 0 here (em_shade_light cuts it off at its radius), and the rest are added in
// the same order by the same code, so both passes give the same bytes: keep this main
// and lighting.comp's per-pixel part alike. Alpha is coverage.
layout(location = 0) out vec4 out_color;

layout(binding = EM_UNIT_ALBEDO) uniform sampler2D g_albedo_specular;
// 1 x 1 (0, 0, 0, 1) where no material emits (gpu/pipeline.h): every pixel reads that
layout(binding = EM_UNIT_EMISSION) uniform sampler2D g_emission_occlusion;

uniform vec3 u_background;

void main()
{
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    EmGeometry g = em_gbuffer_geometry(pixel); // gbuffer.glsl
    bool covered = g.covered;
    vec4 albedo_specular = covered ? texelFetch(g_albedo_specular, pixel, 0) : vec4(0.0);
    ivec2 emission_size = textureSize(g_emission_occlusion, 0);
    vec4 emission_occlusion = covered ? texelFetch(g_emission_occlusion, min(pixel, emission_size - 1), 0) : vec4(0.0, 0.0, 0.0, 1.0);
    float occlusion = covered ? em_ao_term(pixel, g) * emission_occlusion.a : 1.0;
    vec3 view_direction = normalize(u_camera_position - g.position);
    vec3 color = covered ? em_ambient(albedo_specular.rgb, occlusion) : u_background;
    for (int i = 0; covered && i < u_light_count; i++)
        color += em_shade_light(i, g.position, g.normal, view_direction, albedo_specular.rgb,
                                albedo_specular.a, g.shininess, occlusion);
    color += emission_occlusion.rgb; // emission is unlit
    out_color = vec4(color, covered ? 1.0 : 0.0);
}
