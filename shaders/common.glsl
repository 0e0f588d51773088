// common.glsl: helpers shared by every shader. The loader puts "#version 430 core", the
// constants shared with C (renderer/gpu/shader_shared.h) and then this file in front of
// each shader source.

float em_linear_to_srgb(float linear)
{
    linear = clamp(linear, 0.0, 1.0);
    return linear <= 0.0031308 ? 12.92 * linear : 1.055 * pow(linear, 1.0 / 2.4) - 0.055;
}

vec3 em_linear_to_srgb(vec3 linear)
{
    return vec3(em_linear_to_srgb(linear.r), em_linear_to_srgb(linear.g),
                em_linear_to_srgb(linear.b));
}
