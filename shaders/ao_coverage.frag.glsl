// ao_coverage.frag: marks in the half-size AO targets' depth buffer the texels a surface
// covers. Texel q is made from the G-buffer's texel 2q (gtao.frag, ssao.frag): its depth
// is 0 where that texel is covered and 1 at the background, which the AO passes at half
// size then skip (gpu/gl_util.h, em_gl_draw_covered). No colour is written.
void main()
{
    ivec2 pixel = ivec2(gl_FragCoord.xy) * 2;
    gl_FragDepth = em_gbuffer_view_depth(pixel) == 0.0 ? 1.0 : 0.0;
}
