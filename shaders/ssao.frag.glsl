// ssao.frag: normal-oriented hemisphere SSAO (the original's algorithm) in view space,
// from the G-buffer (gbuffer.glsl). Output 1 = open, 0 = fully occluded.
//
// The kernel is written into the source in front of this file (programs.c,
// em_programs_set_ssao_kernel): EM_SSAO_SAMPLES and the constant array EM_SSAO_KERNEL.
// Not a uniform array: llvmpipe reads one at a loop index lane by lane (common.glsl,
// em_read_once), and side by side the demo's SSAO pass took 28.3 ms so against 17.2 with
// the constants (bench/README.md).
in vec2 v_uv;
// AO, and the view depth (0: background) that the half-size upsample tests texels by; a
// full-size target keeps only the AO
layout(location = 0) out vec2 out_occlusion;

layout(binding = EM_UNIT_NOISE) uniform sampler2D u_noise;

uniform float u_radius;
uniform float u_bias;
uniform vec2 u_noise_scale; // this pass's size / 4: the 4x4 noise tiles across its pixels
uniform int u_scale; // 1, or 2 at half size: a fragment stands for G-buffer texel 2 x its own

void main()
{
    // the G-buffer texel this fragment stands for: its own at full size, 2 x it at half
    ivec2 pixel = ivec2(gl_FragCoord.xy) * u_scale;
    float view_depth = em_gbuffer_view_depth(pixel);
    if (view_depth == 0.0) {
        out_occlusion = vec2(1.0, 0.0);
        return;
    }
    vec3 position = em_gbuffer_view_position(pixel, view_depth);
    vec3 normal = normalize(mat3(em_camera.view) * em_gbuffer_normal(pixel));
    vec3 random = texture(u_noise, v_uv * u_noise_scale).xyz;
    vec3 tangent = random - normal * dot(random, normal);
    tangent = dot(tangent, tangent) > 1e-8 ? normalize(tangent)
                                           : normalize(cross(normal, vec3(0.0, 0.0, 1.0)) + vec3(1e-3, 0.0, 0.0));
    vec3 bitangent = cross(normal, tangent);
    mat3 tbn = mat3(tangent, bitangent, normal);

    vec2 focal = em_camera.focal_size.xy; // projection[0][0], [1][1]
    bool covered = view_depth != 0.0; // em_read_once's condition
    float radius = em_read_once(u_radius, covered), bias = em_read_once(u_bias, covered);
    float occlusion = 0.0;
    for (int i = 0; i < EM_SSAO_SAMPLES; i++) {
        vec3 sample_position = position + (tbn * EM_SSAO_KERNEL[i]) * radius;
        // clip.xy = focal * xy and clip.w = -z: the rest of the matrix multiplies zeros
        vec2 screen = focal * sample_position.xy / -sample_position.z * 0.5 + 0.5;
        float hit_view_depth = em_gbuffer_view_depth(screen);
        float hit_depth = -hit_view_depth; // view-space z
        float range = smoothstep(0.0, 1.0, radius / abs(position.z - hit_depth));
        float occluded = (hit_depth >= sample_position.z + bias ? 1.0 : 0.0) * range;
        // Background never occludes. A select, not a `continue`: on llvmpipe the loop's
        // exit masks cost more than the sample (the demo's SSAO 40.5 -> 33.2 ms).
        occlusion += hit_view_depth == 0.0 ? 0.0 : occluded;
    }
    out_occlusion = vec2(1.0 - occlusion / float(EM_SSAO_SAMPLES), view_depth);
}
