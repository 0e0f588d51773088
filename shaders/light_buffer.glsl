// light_buffer.glsl: the lights in a storage buffer, any number of them (the tiled
// lighting pass, the forward pass).
layout(std430, binding = EM_LIGHT_BUFFER_BINDING) readonly buffer LightBuffer {
    Light lights[];
};

Light em_light(int i)
{
    return lights[i];
}
