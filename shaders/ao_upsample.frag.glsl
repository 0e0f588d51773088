// ao_upsample.frag: --ssao-resolution half (renderer/gpu/ao_pass.h): a half-size AO term
// (texel q made from the G-buffer's texel 2q; raw, or already denoised at half size)
// brought to full size from the 2 x 2 nearest half-size texels with bilinear weights,
// each counted only when the point it was made from lies near this pixel's tangent
// plane (ao_denoise.frag's test): AO never crosses a silhouette, no halo. Where none
// does (a detail thinner than the half-size grid), the one nearest the plane.
//
// The texels carry their view depth beside the AO, and the point is rebuilt on its
// camera ray (the camera block of gbuffer.glsl): on llvmpipe four fetches of the old
// RGBA32F positions cost more than the rest of the pass.
in vec2 v_uv;
layout(location = 0) out float out_occlusion;

layout(binding = EM_UNIT_AO) uniform sampler2D u_occlusion; // half size: AO, view depth

#define FAR_OFF 1e30

void main()
{
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    float view_depth = em_gbuffer_view_depth(pixel);
    if (view_depth == 0.0) {
        out_occlusion = 1.0; // as the AO passes write for the background
        return;
    }
    vec3 normal = em_gbuffer_normal(pixel);
    vec3 offset = em_gbuffer_position(pixel, view_depth) - em_camera.position.xyz;
    float tolerance = EM_GBUFFER_SAME_SURFACE * view_depth;
    // a point at view depth d on the ray through window position w is camera + ray(w) d,
    // ray(w) = forward + right ndc.x / focal.x + up ndc.y / focal.y; its distance to the
    // plane is d dot(normal, ray(w)) - dot(normal, offset), linear in ndc
    vec2 focal = em_camera.focal_size.xy;
    vec3 normal_view = vec3(dot(normal, em_camera.right.xyz) / focal.x,
                            dot(normal, em_camera.up.xyz) / focal.y,
                            dot(normal, em_camera.forward.xyz));
    float normal_offset = dot(normal, offset);
    ivec2 first = pixel >> 1, last = textureSize(u_occlusion, 0) - 1;
    vec2 second = vec2(pixel & 1) * 0.5; // bilinear weight of the farther texel per axis
    float sum = 0.0, weights = 0.0, nearest = 1.0, nearest_plane = FAR_OFF;
    for (int k = 0; k < 4; k++) {
        ivec2 corner = ivec2(k & 1, k >> 1);
        ivec2 q = min(first + corner, last);
        vec2 texel = texelFetch(u_occlusion, q, 0).rg; // AO, view depth (0: background)
        vec2 ndc = (vec2(q * 2) + 0.5) / em_gbuffer_size() * 2.0 - 1.0;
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
