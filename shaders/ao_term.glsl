// ao_term.glsl: the AO a pixel is lit with, for both lighting passes. At full size it is
// the full-size term's texel. At --ssao-resolution half the lighting pass brings the
// half-size term (raw, or denoised at half size) to full size itself, with the 2 x 2
// upsample below, instead of a full-screen pass writing a full-size target first: that
// pass fetched this pixel's depth and normal again and cost more than the denoise
// (bench/README.md). ao_upsample.frag runs the same function where a full-size target is
// still wanted (the ssao and ssao-raw AOVs).
//
// The upsample: from the 2 x 2 nearest half-size texels (texel q made from the
// G-buffer's texel 2q) with bilinear weights, each counted only when the point it was
// made from lies near this pixel's tangent plane (ao_denoise.frag's test): AO never
// crosses a silhouette, no halo. Where none does (a detail thinner than the half-size
// grid), the one nearest the plane. The texels carry their view depth beside the AO, and
// the point is rebuilt on its camera ray (the camera block of gbuffer.glsl).

#define EM_AO_FAR_OFF 1e30

// half_term: AO, view depth (0: background); position and normal: the pixel's, covered
float em_ao_upsample(sampler2D half_term, ivec2 pixel, float view_depth, vec3 position,
                     vec3 normal)
{
    vec3 offset = position - em_camera.position.xyz;
    float tolerance = EM_GBUFFER_SAME_SURFACE * view_depth;
    // a texel's point at view depth d lies d dot(normal, ray) - dot(normal, offset) from
    // the pixel's plane (gbuffer.glsl, em_gbuffer_normal_ndc)
    vec3 normal_view = em_gbuffer_normal_ndc(normal);
    float normal_offset = dot(normal, offset);
    ivec2 first = pixel >> 1, last = textureSize(half_term, 0) - 1;
    vec2 second = vec2(pixel & 1) * 0.5; // bilinear weight of the farther texel per axis
    float sum = 0.0, weights = 0.0, nearest = 1.0, nearest_plane = EM_AO_FAR_OFF;
    for (int k = 0; k < 4; k++) {
        ivec2 corner = ivec2(k & 1, k >> 1);
        ivec2 q = min(first + corner, last);
        vec2 texel = texelFetch(half_term, q, 0).rg;
        float facing = dot(normal_view, vec3(em_gbuffer_ndc(q * 2), 1.0));
        float plane = texel.g == 0.0 ? EM_AO_FAR_OFF : abs(texel.g * facing - normal_offset);
        vec2 axis = mix(1.0 - second, second, vec2(corner));
        float w = axis.x * axis.y * clamp(1.0 - plane / tolerance, 0.0, 1.0);
        sum += w * texel.r;
        weights += w;
        if (plane < nearest_plane) {
            nearest_plane = plane;
            nearest = texel.r;
        }
    }
    return weights > 0.0 ? sum / weights : nearest;
}

// full size, or with EM_AO_HALF (the lighting programs' half-size variants) half size
layout(binding = EM_UNIT_AO) uniform sampler2D u_occlusion;

// A covered pixel's AO term (the material's occlusion not included)
float em_ao_term(ivec2 pixel, EmGeometry g)
{
#ifdef EM_AO_HALF
    // rounded as the full-size R16F target of ao_upsample.frag stores it (half_store.glsl),
    // so that the term a pixel is lit with is its ssao AOV's, bit for bit
    return em_as_stored_half(em_ao_upsample(u_occlusion, pixel, g.view_depth, g.position,
                                            g.normal));
#else
    return texelFetch(u_occlusion, pixel, 0).r;
#endif
}
