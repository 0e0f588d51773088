// resolve.frag: the linear HDR image to the output image (tonemap.glsl). With --ssaa N
// the HDR image is N times the output's size per axis: each output pixel is the mean of
// its N x N samples, in linear light, before exposure and tone mapping (u_raw: that mean
// alone, for EXR files).
in vec2 v_uv;
layout(location = 0) out vec4 out_color;

layout(binding = EM_UNIT_HDR) uniform sampler2D u_hdr;

uniform bool u_keep_alpha;      // --transparent: alpha is the coverage, else opaque
uniform int u_ssaa; // samples per axis
uniform bool u_raw;

vec4 box_filtered()
{
    if (u_ssaa <= 1)
        return texture(u_hdr, v_uv);
    ivec2 origin = ivec2(gl_FragCoord.xy) * u_ssaa;
    vec4 sum = vec4(0.0);
    for (int y = 0; y < u_ssaa; y++)
        for (int x = 0; x < u_ssaa; x++)
            sum += texelFetch(u_hdr, origin + ivec2(x, y), 0);
    return sum / float(u_ssaa * u_ssaa);
}

void main()
{
    vec4 hdr = box_filtered();
    if (u_raw) {
        out_color = hdr;
        return;
    }
    out_color = vec4(em_tone_mapped(hdr.rgb), u_keep_alpha ? hdr.a : 1.0);
}
