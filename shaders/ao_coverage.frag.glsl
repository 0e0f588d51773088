// ao_coverage.frag: marks in the half-size AO targets' depth buffer the texels a surface
// covers. Texel q is made from the G-buffer's texel 2q (gtao.frag, ssao.frag): its depth
// is 0 where that texel is covered and 1 at the background, which the AO passes at half
// size then skip (gpu/gl_util.h, em_gl_draw_covered). Its colour is that texel's view
// depth (0: background), which half-size GTAO samples instead of the G-buffer.
layout(location = 0) out float out_view_depth;

void main()
{
    float view_depth = em_gbuffer_view_depth(ivec2(gl_FragCoord.xy) * 2);
    gl_FragDepth = view_depth == 0.0 ? 1.0 : 0.0;
    out_view_depth = view_depth;
}
