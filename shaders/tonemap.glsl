// tonemap.glsl: the linear HDR image to the output image's values: exposure, tone
// mapping (none = clamp, Reinhard, or the ACES filmic fit of K. Narkowicz), then the
// transfer function (sRGB or linear) of the file. The resolve pass applies it to the HDR
// target; where a frame keeps no HDR image (passes.c, lighting_resolves) the lighting and
// flat passes apply it as they shade, to the value the HDR target would have stored.
uniform float u_exposure_scale; // 2^exposure
uniform int u_tonemap;          // EM_TONEMAP_*
uniform bool u_srgb;

vec3 em_tonemap(vec3 c)
{
    if (u_tonemap == EM_TONEMAP_REINHARD)
        return c / (1.0 + c);
    if (u_tonemap == EM_TONEMAP_ACES)
        return clamp((c * (2.51 * c + 0.03)) / (c * (2.43 * c + 0.59) + 0.14), 0.0, 1.0);
    return clamp(c, 0.0, 1.0);
}

vec3 em_tone_mapped(vec3 hdr)
{
    vec3 linear = em_tonemap(max(hdr, 0.0) * u_exposure_scale);
    return u_srgb ? em_linear_to_srgb(linear) : linear;
}

// c rounded as the RGBA16F HDR target stores it, so that shading straight to the output
// gives the bytes the resolve pass would. Drivers differ (passes.c, hdr_rounding): to the
// nearest (IEEE's default, packHalf2x16's), or toward zero (llvmpipe), below 2^-14 to a
// multiple of 2^-24 (half floats' subnormals) and above 65504 to 65504.
uniform bool u_hdr_truncates;

vec3 em_as_stored_hdr(vec3 c)
{
    if (!u_hdr_truncates)
        return vec3(unpackHalf2x16(packHalf2x16(c.rg)), unpackHalf2x16(packHalf2x16(vec2(c.b))).x);
    vec3 magnitude = min(abs(c), 65504.0);
    vec3 normal = uintBitsToFloat(floatBitsToUint(magnitude) & 0xFFFFE000u); // 10-bit mantissa
    vec3 subnormal = floor(magnitude * 16777216.0) / 16777216.0;
    return sign(c) * mix(normal, subnormal, lessThan(magnitude, vec3(6.103515625e-05)));
}

// what the lighting and flat passes write when they resolve
vec4 em_resolved(vec3 hdr)
{
    return vec4(em_tone_mapped(em_as_stored_hdr(hdr)), 1.0); // covered: alpha 1
}
