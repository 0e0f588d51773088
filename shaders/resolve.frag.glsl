// resolve.frag: the linear HDR image to the 8-bit output: clamp, then sRGB-encode.
in vec2 v_uv;
layout(location = 0) out vec4 out_color;

layout(binding = 0) uniform sampler2D u_hdr;

void main()
{
    vec3 linear = texture(u_hdr, v_uv).rgb;
    out_color = vec4(em_linear_to_srgb(linear), 1.0);
}
