// ao_coverage.frag: marks in the half-size AO targets' depth buffer the texels a surface
// covers. Texel q is made from the G-buffer's texel 2q (gtao.frag, ssao.frag): its depth
// is 0 where that texel is covered and 1 at the background, which the AO passes at half
// size then skip (gpu/gl_util.h, em_gl_draw_covered). Its colour is the texel half-size
// GTAO samples instead of the G-buffer (ao_texel.glsl): that texel's view depth (0:
// background) and, for GTAO (AO_COVERAGE_BACK), the back it guesses behind the texel,
// where the back faces are not drawn (none guessed: 0), and the texel's normal. One fetch
// of this texel then gives GTAO all it reads of a sample: the demo's AO pass 40.0 -> 33.8
// ms at 1280x720 on llvmpipe against the G-buffer's (bench/README.md).
//
// AO_TEXELS_FULL: GTAO's texels at full size instead, one per G-buffer texel, with the
// back the back faces' pass measured there (back_depth.frag); nothing is marked (the
// G-buffer's depth buffer does that at full size).
layout(location = 0) out uvec2 out_ao_texel;

#ifdef AO_COVERAGE_BACK
uniform float u_radius; // GTAO's

// A surface counts as a ball where its curvature along one screen axis is at least this
// fraction of the other's: a sphere is, a tube (a leg, a belly) is not.
#define BALL_ALIKE 0.7
// No ball wider than this times the radius is guessed: a gentle dome is not known to be
// thick.
#define BALL_MOST 4.0

// The normal curvature 1 / radius (positive: convex) along the step dp to the texel beside
// this one in its 2x2 quad (two G-buffer texels away; dn: the change of normal), where
// both are covered and the other lies near this one's tangent plane (on the same
// surface, not across a silhouette); 0 elsewhere. The quad's differences are the
// derivatives, which fetch nothing: reading the neighbours on both sides of each axis
// cost 3 ms more on the demo at 1280x720 for the same ao-check figures within 0.01.
float step_curvature(vec3 dp, vec3 dn, vec3 n, bool both_covered)
{
    float dp2 = dot(dp, dp);
    if (!both_covered || !(dp2 > 0.0) || abs(dot(n, dp)) > 0.25 * sqrt(dp2))
        return 0.0;
    return dot(dn, dp) / dp2;
}

// Where the surface curves alike both ways (n: the texel's normal, 0 on background;
// covered: 1 or 0) it is taken for a ball of that radius, which the camera ray leaves
// 2 radius cos(theta) behind the texel; 0 elsewhere. Every fragment of the quad must
// come here (the derivatives take the neighbours' values); after them the background
// leaves. The guess costs about 2 ms a frame on the Lantern orbit at 1280x720 on
// llvmpipe (the AO slot 4.0 -> 6.2 ms), half of it the normal's fetch.
float guessed_back_depth(vec3 ray, float view_depth, vec3 n, float covered)
{
    vec3 p = ray * view_depth;
    vec3 p_across = dFdx(p), n_across = dFdx(n), p_up = dFdy(p), n_up = dFdy(n);
    bool both_across = dFdx(covered) == 0.0, both_up = dFdy(covered) == 0.0;
    if (covered == 0.0)
        return 0.0;
    float across = step_curvature(p_across, n_across, n, both_across);
    float up = step_curvature(p_up, n_up, n, both_up);
    float curvature = max(across, up);
    if (!(curvature * BALL_MOST * u_radius > 1.0 && min(across, up) > BALL_ALIKE * curvature))
        return 0.0;
    float ray_length = length(ray);
    float cos_theta = max(-dot(n, ray) / ray_length, 0.0);
    return view_depth + 2.0 * cos_theta / (curvature * ray_length);
}
#endif

#ifdef AO_TEXELS_FULL
layout(binding = EM_UNIT_BACK_DEPTH) uniform sampler2D u_back_depth;

void main()
{
    ivec2 texel = ivec2(gl_FragCoord.xy);
    out_ao_texel = em_ao_texel_pack(em_gbuffer_view_depth(texel),
                                    texelFetch(u_back_depth, texel, 0).r,
                                    texelFetch(g_octahedral_normal, texel, 0).rg);
}
#else
void main()
{
    // clamped: the quad's helpers beyond the edge read the edge (no curvature), not
    // texels outside the G-buffer
    ivec2 texel = min(ivec2(gl_FragCoord.xy) * 2, ivec2(em_gbuffer_size()) - 1);
    float view_depth = em_gbuffer_view_depth(texel);
    gl_FragDepth = view_depth == 0.0 ? 1.0 : 0.0;
    float back = 0.0;
    vec2 octahedral = vec2(0.0);
#ifdef AO_COVERAGE_BACK
    octahedral = texelFetch(g_octahedral_normal, texel, 0).rg;
    // the background's normal is not decoded: the differences with it are not used
    float covered = view_depth != 0.0 ? 1.0 : 0.0;
    vec3 normal = covered != 0.0 ? em_gbuffer_decode_normal(octahedral) : vec3(0.0);
    back = guessed_back_depth(em_gbuffer_ray(texel), view_depth, normal, covered);
#endif
    out_ao_texel = em_ao_texel_pack(view_depth, back, octahedral);
}
#endif
