// ao_denoise.frag: the depth-aware denoise of GTAO (renderer/ao_pass.h), run twice: along
// x (u_step 1,0), then along y (0,1). Four taps (offsets -2..1) each way cover a 4x4
// pattern once (GTAO's slice rotations at full size, the hemisphere's noise); with
// AO_DENOISE_3 three (-1..1) cover GTAO's 3x3 at half size. A neighbour counts only when
// it lies near the pixel's tangent plane, so AO never bleeds across a silhouette and
// leaves no halo. At --ssao-resolution half it runs on the half-size term (u_scale 2:
// texel q was made from the G-buffer's texel 2q), before the upsample.
in vec2 v_uv;
// AO, and the view depth (0: background) for the y pass and the half-size upsample (as
// gtao.frag)
layout(location = 0) out vec2 out_occlusion;

// The term and its texel's view depth (0: background), as the AO passes write it at half
// size (gtao.frag, ssao.frag) and GTAO's own at full size: one fetch for both, where
// the G-buffer's depth was a second fetch, far away in memory (at full size GTAO's
// denoise 21 -> 17 ms on the demo at 1280x720, bench/README.md).
layout(binding = EM_UNIT_AO) uniform sampler2D u_occlusion;

#ifdef AO_DENOISE_3
// GTAO's half-size texels (ao_texel.glsl), whose normals are near in memory where the
// G-buffer's are not (when they were first read here, from 16-byte texels: the demo's
// denoise 5.8 -> 5.1 ms; bench/README.md). At 8 bits an axis a
// neighbour's distance to the pixel's plane is off by about 3e-5 of the view depth (a tap
// 2 pixels away at 1280x720), against a tolerance of EM_GBUFFER_SAME_SURFACE (0.02).
layout(binding = EM_UNIT_AO_TEXELS) uniform usampler2D u_ao_texels;
#endif

uniform ivec2 u_step;
uniform int u_scale; // 1, or 2 at half size

// A texel's term and view depth (at half size that of the G-buffer's texel 2q).
vec2 term_and_depth(ivec2 q)
{
    return texelFetch(u_occlusion, q, 0).rg;
}

void main()
{
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec2 own = term_and_depth(pixel);
    float view_depth = own.y;
    if (view_depth == 0.0) {
        out_occlusion = vec2(own.x, 0.0);
        return;
    }
    vec3 world = em_gbuffer_position(pixel * u_scale, view_depth);
#ifdef AO_DENOISE_3
    vec4 texel = em_ao_texel_unpack(texelFetch(u_ao_texels, pixel, 0).xy);
    vec3 normal = em_gbuffer_decode_normal(texel.zw);
#else
    vec3 normal = em_gbuffer_normal(pixel * u_scale);
#endif
    float tolerance = EM_GBUFFER_SAME_SURFACE * view_depth;
    ivec2 last = textureSize(u_occlusion, 0) - 1;
    float sum = own.x, weights = 1.0; // the pixel itself
#ifdef AO_DENOISE_3
    for (int k = 1; k < 3; k++) {
#else
    for (int k = 0; k < 3; k++) {
#endif
        int i = k - 2 + (k >> 1); // -2, -1, 1
        ivec2 q = clamp(pixel + u_step * i, ivec2(0), last);
        vec2 other = term_and_depth(q);
        float plane = abs(dot(normal, em_gbuffer_position(q * u_scale, other.y) - world));
        float w = other.y == 0.0 ? 0.0 : clamp(1.0 - plane / tolerance, 0.0, 1.0);
        sum += w * other.x;
        weights += w;
    }
    out_occlusion = vec2(sum / weights, view_depth);
}
