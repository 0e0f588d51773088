// back_depth.frag: GTAO's thickness (gtao.frag): the view depth of the nearest back face,
// the meshes drawn with their front faces culled, at the AO pass's size. Where a pixel's
// surface has a back face behind it, the occupied span along its camera ray is measured
// instead of assumed: a sphere's underside, hidden from the camera, still occludes the
// floor beneath it. Alpha cut-outs as in the G-buffer. 0 (the clear value): no back face.
layout(location = 0) out float out_back_depth;

void main()
{
    vec4 diffuse = em_has_diffuse_map ? texture(u_diffuse_map, v_uv) : vec4(u_diffuse_color, 1.0);
    em_alpha_test(diffuse);
    out_back_depth = em_fragment_view_depth();
}
