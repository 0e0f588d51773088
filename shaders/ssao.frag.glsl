// ssao.frag: normal-oriented hemisphere SSAO (the original's algorithm) in view space,
// from the world-space G-buffer. Output 1 = open, 0 = fully occluded.
in vec2 v_uv;
// AO, and the view depth (0: background) that the half-size upsample tests texels by; a
// full-size target keeps only the AO
layout(location = 0) out vec2 out_occlusion;

layout(binding = EM_UNIT_POSITION) uniform sampler2D g_position;
layout(binding = EM_UNIT_NORMAL) uniform sampler2D g_normal_shininess;
layout(binding = EM_UNIT_NOISE) uniform sampler2D u_noise;

uniform mat4 u_view;
uniform vec2 u_focal; // projection[0][0], [1][1]: the symmetric perspective's only terms
uniform vec3 u_kernel[EM_MAX_SSAO_SAMPLES];
uniform int u_sample_count;
uniform float u_radius;
uniform float u_bias;
uniform vec2 u_noise_scale; // this pass's size / 4: the 4x4 noise tiles across its pixels
uniform int u_scale; // 1, or 2 at half size: a fragment stands for G-buffer texel 2 x its own

void main()
{
    // at full size v_uv itself, which keeps the original's bytes
    vec2 uv = u_scale == 1 ? v_uv
                           : (vec2(ivec2(gl_FragCoord.xy) * u_scale) + 0.5) /
                                 vec2(textureSize(g_position, 0));
    vec4 world = texture(g_position, uv);
    if (world.w == 0.0) {
        out_occlusion = vec2(1.0, 0.0);
        return;
    }
    vec3 position = (u_view * vec4(world.xyz, 1.0)).xyz;
    vec3 normal = normalize(mat3(u_view) * texture(g_normal_shininess, uv).xyz);
    vec3 random = texture(u_noise, v_uv * u_noise_scale).xyz;
    vec3 tangent = random - normal * dot(random, normal);
    tangent = dot(tangent, tangent) > 1e-8 ? normalize(tangent)
                                           : normalize(cross(normal, vec3(0.0, 0.0, 1.0)) + vec3(1e-3, 0.0, 0.0));
    vec3 bitangent = cross(normal, tangent);
    mat3 tbn = mat3(tangent, bitangent, normal);

    float occlusion = 0.0;
    for (int i = 0; i < u_sample_count; i++) {
        vec3 sample_position = position + (tbn * u_kernel[i]) * u_radius;
        // clip.xy = focal * xy and clip.w = -z: the rest of the matrix multiplies zeros
        vec2 screen = u_focal * sample_position.xy / -sample_position.z * 0.5 + 0.5;
        vec4 hit = texture(g_position, screen);
        if (hit.w == 0.0)
            continue; // background never occludes
        float hit_depth = (u_view * vec4(hit.xyz, 1.0)).z;
        float range = smoothstep(0.0, 1.0, u_radius / abs(position.z - hit_depth));
        occlusion += (hit_depth >= sample_position.z + u_bias ? 1.0 : 0.0) * range;
    }
    out_occlusion = vec2(1.0 - occlusion / float(u_sample_count), -position.z);
}
