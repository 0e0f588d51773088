// half_store.glsl: a value rounded as the driver stores it in a half-float target, for
// the passes that use a value in place of a texel such a target would have held: the
// lighting and flat passes where they resolve (tonemap.glsl: the RGBA16F HDR target), and
// the half-size AO term the lighting pass upsamples itself (ao_term.glsl: the R16F
// full-size term, which the ssao AOV reads). Drivers differ (passes.c, hdr_rounding): to
// the nearest (IEEE's default, packHalf2x16's), or toward zero (llvmpipe, in R16F, RG16F
// and RGBA16F alike), below 2^-14 to a multiple of 2^-24 (half floats' subnormals) and
// above 65504 to 65504. Included by both where a program has both.
#ifndef EM_HALF_STORE
#define EM_HALF_STORE
// EM_FIXED_HALF_TRUNCATES: a program built for one driver's rounding (the unrolled
// lighting, programs.c), where llvmpipe would otherwise run both branches
#ifdef EM_FIXED_HALF_TRUNCATES
bool em_half_truncates() { return EM_FIXED_HALF_TRUNCATES; }
#else
uniform bool u_half_truncates;
bool em_half_truncates() { return u_half_truncates; }
#endif

float em_as_stored_half(float c)
{
    if (!em_half_truncates())
        return unpackHalf2x16(packHalf2x16(vec2(c, 0.0))).x;
    float magnitude = min(abs(c), 65504.0);
    float normal = uintBitsToFloat(floatBitsToUint(magnitude) & 0xFFFFE000u); // 10-bit mantissa
    float subnormal = floor(magnitude * 16777216.0) / 16777216.0;
    return sign(c) * (magnitude < 6.103515625e-05 ? subnormal : normal);
}

vec3 em_as_stored_half(vec3 c)
{
    return vec3(em_as_stored_half(c.r), em_as_stored_half(c.g), em_as_stored_half(c.b));
}
#endif
