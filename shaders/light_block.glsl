// light_block.glsl: the lights in a std140 uniform block, at most EM_MAX_BLOCK_LIGHTS
// (the fragment lighting pass, for few lights: uniform reads are cheaper than buffer
// reads there). Light's two vec4 have the same layout in std140 as in std430.
layout(std140, binding = EM_LIGHT_BLOCK_BINDING) uniform LightBlock {
    Light block_lights[EM_MAX_BLOCK_LIGHTS];
};

Light em_light(int i)
{
    return block_lights[i];
}
