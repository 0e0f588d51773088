// tonemap.glsl: the linear HDR image to the output image's values: exposure, tone
// mapping (none = clamp, Reinhard, or the ACES filmic fit of K. Narkowicz), then the
// transfer function (sRGB or linear) of the file. The resolve pass applies it to the HDR
// target; where a frame keeps no HDR image (passes.c, lighting_resolves) the lighting and
// flat passes apply it as they shade, to the value the HDR target would have stored.
uniform float u_exposure_scale; // 2^exposure
// EM_FIXED_TONEMAP and EM_FIXED_SRGB: a program built for one tone mapping and transfer
// (the unrolled lighting, programs.c), where llvmpipe would otherwise compute every
// curve and both transfers at every pixel
#ifdef EM_FIXED_TONEMAP
int em_tonemap_mode() { return EM_FIXED_TONEMAP; }
bool em_srgb_output() { return EM_FIXED_SRGB; }
#else
uniform int u_tonemap; // EM_TONEMAP_*
uniform bool u_srgb;
int em_tonemap_mode() { return u_tonemap; }
bool em_srgb_output() { return u_srgb; }
#endif

vec3 em_tonemap(vec3 c)
{
    if (em_tonemap_mode() == EM_TONEMAP_REINHARD)
        return c / (1.0 + c);
    if (em_tonemap_mode() == EM_TONEMAP_ACES)
        return clamp((c * (2.51 * c + 0.03)) / (c * (2.43 * c + 0.59) + 0.14), 0.0, 1.0);
    return clamp(c, 0.0, 1.0);
}

vec3 em_tone_mapped(vec3 hdr)
{
    vec3 linear = em_tonemap(max(hdr, 0.0) * u_exposure_scale);
    return em_srgb_output() ? em_linear_to_srgb(linear) : linear;
}

// What the lighting and flat passes write when they resolve: the value rounded as the
// RGBA16F HDR target stores it first (half_store.glsl), so that shading straight to the
// output gives the bytes the resolve pass would.
vec4 em_resolved(vec3 hdr)
{
    return vec4(em_tone_mapped(em_as_stored_half(hdr)), 1.0); // covered: alpha 1
}
