// blur.frag: the original's 4x4 box blur of the SSAO term (offsets -2..1).
in vec2 v_uv;
layout(location = 0) out float out_occlusion;

layout(binding = EM_UNIT_AO) uniform sampler2D u_occlusion;

void main()
{
    vec2 texel = 1.0 / vec2(textureSize(u_occlusion, 0));
    float sum = 0.0;
    for (int x = -2; x < 2; x++)
        for (int y = -2; y < 2; y++)
            sum += texture(u_occlusion, v_uv + vec2(float(x), float(y)) * texel).r;
    out_occlusion = sum / 16.0;
}
