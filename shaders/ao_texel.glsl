// ao_texel.glsl: the texel GTAO reads one of per sample (gtao.frag), in 8 bytes (RG32UI),
// written by ao_coverage.frag: at half size one per G-buffer texel 2q by the coverage
// pass, at full size one per texel (AO_TEXELS_FULL) after the back faces are drawn.
//
//   x  the view depth, its float's bits (0: background)
//   y  low 16 bits: how far behind it the back lies (at half size guessed, at full size
//      the nearest back face's), in 65535ths of twice the view depth (0: none; one
//      farther is kept there, which leaves ao-check's figures at full size the same);
//      high 16 bits: its octahedral normal at 8 bits an axis (snorm)
//
// The samples' fetches are scattered, and their memory was about a tenth of the pass:
// against the RGBA32F texel this replaces (the view depth, the back's view depth and the
// normal as the G-buffer stores it, 16 bytes), the demo's AO slot (coverage and GTAO) at
// 1280x720 on llvmpipe 33.7 -> 29.5 ms, side by side (bench/README.md); at full size,
// against the G-buffer's view depth with the normal and the back target each a fetch of
// its own, the demo's GTAO pass 157 -> 106 ms (the pack pass included). A sample only
// tests which way the normal faces, where 8 bits an axis is within a degree, and the
// denoise's plane tests are off by far less than their tolerance; the pixel's own
// normal, which GTAO integrates against, is read from the G-buffer. The unpacking is
// shifts and products: with unpackHalf2x16 and unpackSnorm4x8 the slot gained about half
// as much in one run.

#define EM_AO_TEXEL_BEHIND_MOST 2.0    // times the view depth
#define EM_AO_TEXEL_BEHIND_CODES 65535.0 // the 16 bits' largest

uvec2 em_ao_texel_pack(float view_depth, float back_depth, vec2 octahedral)
{
    float behind = back_depth > view_depth ? (back_depth - view_depth) / view_depth : 0.0;
    uint behind_code =
        uint(round(min(behind / EM_AO_TEXEL_BEHIND_MOST, 1.0) * EM_AO_TEXEL_BEHIND_CODES));
    uint normal_bits = packSnorm4x8(vec4(octahedral, 0.0, 0.0)) & 0xffffu;
    return uvec2(floatBitsToUint(view_depth), behind_code | (normal_bits << 16));
}

// (view depth, back's view depth (0: none), octahedral normal)
vec4 em_ao_texel_unpack(uvec2 texel)
{
    float view_depth = uintBitsToFloat(texel.x);
    uint behind_code = texel.y & 0xffffu;
    float per_code = EM_AO_TEXEL_BEHIND_MOST / EM_AO_TEXEL_BEHIND_CODES;
    float back = behind_code == 0u ? 0.0 : view_depth * (1.0 + float(behind_code) * per_code);
    // the two signed bytes, sign-extended by the arithmetic shifts
    vec2 octahedral = vec2(float(int(texel.y << 8) >> 24), float(int(texel.y) >> 24)) / 127.0;
    return vec4(view_depth, back, octahedral);
}
