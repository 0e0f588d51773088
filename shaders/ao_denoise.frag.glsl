// ao_denoise.frag: the depth-aware 4x4 denoise of GTAO (renderer/ao_pass.h). The window
// (offsets -2..1) covers the 4x4 pattern of slice rotations once; a neighbour counts only
// when it lies on the pixel's own surface (close to its tangent plane, similar normal),
// so AO never bleeds across a silhouette and leaves no halo.
in vec2 v_uv;
layout(location = 0) out float out_occlusion;

layout(binding = EM_UNIT_POSITION) uniform sampler2D g_position;
layout(binding = EM_UNIT_NORMAL) uniform sampler2D g_normal_shininess;
layout(binding = EM_UNIT_AO) uniform sampler2D u_occlusion;

uniform mat4 u_view_projection;

// Tangent-plane distance allowed, as a fraction of the view depth.
#define DENOISE_PLANE 0.02

void main()
{
    vec4 world = textureLod(g_position, v_uv, 0.0);
    float centre = textureLod(u_occlusion, v_uv, 0.0).r;
    if (world.w == 0.0) {
        out_occlusion = centre;
        return;
    }
    vec3 normal = textureLod(g_normal_shininess, v_uv, 0.0).xyz;
    float tolerance = DENOISE_PLANE * (u_view_projection * vec4(world.xyz, 1.0)).w;
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    ivec2 size = textureSize(u_occlusion, 0);
    float sum = 0.0, weights = 0.0;
    for (int y = -2; y < 2; y++)
        for (int x = -2; x < 2; x++) {
            ivec2 q = clamp(pixel + ivec2(x, y), ivec2(0), size - 1);
            vec4 other = texelFetch(g_position, q, 0);
            float plane = abs(dot(normal, other.xyz - world.xyz));
            float w = other.w == 0.0 ? 0.0 : clamp(1.0 - plane / tolerance, 0.0, 1.0);
            sum += w * texelFetch(u_occlusion, q, 0).r;
            weights += w;
        }
    out_occlusion = weights > 0.0 ? sum / weights : centre;
}
