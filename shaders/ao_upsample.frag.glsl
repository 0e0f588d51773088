// ao_upsample.frag: --ssao-resolution half (renderer/gpu/ao_pass.h): a half-size AO term
// (raw, or already denoised at half size) brought to a full-size target, for the ssao and
// ssao-raw AOVs; the lighting passes upsample it themselves (ao_term.glsl, which holds
// the method).
in vec2 v_uv;
layout(location = 0) out float out_occlusion;

void main()
{
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    float view_depth = em_gbuffer_view_depth(pixel);
    if (view_depth == 0.0) {
        out_occlusion = 1.0; // as the AO passes write for the background
        return;
    }
    out_occlusion = em_ao_upsample(u_occlusion, pixel, view_depth,
                                   em_gbuffer_position(pixel, view_depth),
                                   em_gbuffer_normal(pixel));
}
