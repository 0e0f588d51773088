// ao_upsample.frag: --ssao-resolution half (renderer/gpu/ao_pass.h): a half-size AO term
// (texel q made from the G-buffer's texel 2q; raw, or already denoised at half size)
// brought to full size from the 2 x 2 nearest half-size texels with bilinear weights,
// each counted only when the point it was made from lies near this pixel's tangent
// plane (ao_denoise.frag's test): AO never crosses a silhouette, no halo. Where none
// does (a detail thinner than the half-size grid), the one nearest the plane.
//
// The texels carry their view depth beside the AO, and the point is rebuilt on its
// camera ray: on llvmpipe four fetches of the RGBA32F positions cost more than the rest
// of the pass.
in vec2 v_uv;
layout(location = 0) out float out_occlusion;

layout(binding = EM_UNIT_POSITION) uniform sampler2D g_position;
layout(binding = EM_UNIT_NORMAL) uniform sampler2D g_normal_shininess;
layout(binding = EM_UNIT_AO) uniform sampler2D u_occlusion; // half size: AO, view depth

uniform vec3 u_camera_position;
uniform vec3 u_camera_right;
uniform vec3 u_camera_up;
uniform vec3 u_camera_forward;
uniform vec2 u_focal; // projection[0][0], [1][1]
uniform vec2 u_size;  // the G-buffer's

// Tangent-plane distance allowed, as a fraction of the view depth (as ao_denoise.frag).
#define UPSAMPLE_PLANE 0.02
#define FAR_OFF 1e30

void main()
{
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec4 world = texelFetch(g_position, pixel, 0);
    if (world.w == 0.0) {
        out_occlusion = 1.0; // as the AO passes write for the background
        return;
    }
    vec3 normal = texelFetch(g_normal_shininess, pixel, 0).xyz;
    vec3 offset = world.xyz - u_camera_position;
    float tolerance = UPSAMPLE_PLANE * dot(offset, u_camera_forward);
    // a point at view depth d on the ray through window position w is camera + ray(w) d,
    // ray(w) = forward + right ndc.x / focal.x + up ndc.y / focal.y; its distance to the
    // plane is d dot(normal, ray(w)) - dot(normal, offset), linear in ndc
    vec3 normal_view = vec3(dot(normal, u_camera_right) / u_focal.x,
                            dot(normal, u_camera_up) / u_focal.y, dot(normal, u_camera_forward));
    float normal_offset = dot(normal, offset);
    ivec2 first = pixel >> 1, last = textureSize(u_occlusion, 0) - 1;
    vec2 second = vec2(pixel & 1) * 0.5; // bilinear weight of the farther texel per axis
    float sum = 0.0, weights = 0.0, nearest = 1.0, nearest_plane = FAR_OFF;
    for (int k = 0; k < 4; k++) {
        ivec2 corner = ivec2(k & 1, k >> 1);
        ivec2 q = min(first + corner, last);
        vec2 texel = texelFetch(u_occlusion, q, 0).rg; // AO, view depth (0: background)
        vec2 ndc = (vec2(q * 2) + 0.5) / u_size * 2.0 - 1.0;
        float facing = dot(normal_view, vec3(ndc, 1.0));
        float plane = texel.g == 0.0 ? FAR_OFF : abs(texel.g * facing - normal_offset);
        vec2 axis = mix(1.0 - second, second, vec2(corner));
        float w = axis.x * axis.y * clamp(1.0 - plane / tolerance, 0.0, 1.0);
        sum += w * texel.r;
        weights += w;
        if (plane < nearest_plane) {
            nearest_plane = plane;
            nearest = texel.r;
        }
    }
    out_occlusion = weights > 0.0 ? sum / weights : nearest;
}
