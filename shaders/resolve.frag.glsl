// resolve.frag: the linear HDR image to the output image: exposure, tone mapping
// (none = clamp, Reinhard, or the ACES filmic fit of K. Narkowicz), then the transfer
// function (sRGB or linear) of the file.
in vec2 v_uv;
layout(location = 0) out vec4 out_color;

layout(binding = EM_UNIT_HDR) uniform sampler2D u_hdr;

uniform float u_exposure_scale; // 2^exposure
uniform int u_tonemap;          // EM_TONEMAP_*
uniform bool u_srgb;
uniform bool u_keep_alpha;      // --transparent: alpha is the coverage, else opaque

vec3 tonemap(vec3 c)
{
    if (u_tonemap == EM_TONEMAP_REINHARD)
        return c / (1.0 + c);
    if (u_tonemap == EM_TONEMAP_ACES)
        return clamp((c * (2.51 * c + 0.03)) / (c * (2.43 * c + 0.59) + 0.14), 0.0, 1.0);
    return clamp(c, 0.0, 1.0);
}

void main()
{
    vec4 hdr = texture(u_hdr, v_uv);
    vec3 linear = tonemap(max(hdr.rgb, 0.0) * u_exposure_scale);
    out_color = vec4(u_srgb ? em_linear_to_srgb(linear) : linear, u_keep_alpha ? hdr.a : 1.0);
}
