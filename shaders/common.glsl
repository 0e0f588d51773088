// common.glsl: constants and helpers shared by every shader. The loader puts
// "#version 430 core" and then this file in front of each shader source.

#define EM_MAX_SSAO_SAMPLES 256

// Binding points shared with renderer/pipeline.c.
#define EM_LIGHT_BUFFER_BINDING 0

// G-buffer texture units.
#define EM_UNIT_POSITION 0
#define EM_UNIT_NORMAL 1
#define EM_UNIT_ALBEDO 2
#define EM_UNIT_AO 3
#define EM_UNIT_NOISE 4
#define EM_UNIT_AO_RAW 8
#define EM_UNIT_EMISSION 9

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
