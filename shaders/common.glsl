// common.glsl: helpers shared by every shader. The loader puts "#version 430 core", the
// constants shared with C (renderer/gpu/shader_shared.h) and then this file in front of
// each shader source.

// The per-frame camera (renderer/gpu/gbuffer.h mirrors it in C, std140): gbuffer.glsl's
// uniform block, which fullscreen.vert hands on to full-screen passes as flat outputs.
struct EmCameraData {
    mat4 view;
    mat4 projection;
    vec4 position;   // world, w unused
    vec4 right;      // world axes of the view, unit
    vec4 up;
    vec4 forward;
    vec4 focal_size; // projection[0][0], projection[1][1], render target width, height
};

// em_read_once(u, alive): the uniform value u, read where this is called and nowhere else,
// for the loops. llvmpipe (Mesa 22.3) reads a uniform lane by lane, about 20 instructions
// a component, wherever it cannot count on the first lane being alive (anywhere in a
// fragment shader, inside a compute shader's branches and loops), at each place the code
// uses it; and the GLSL compiler moves a plain copy of a uniform back to its uses, into
// the loops. A select on a condition it cannot decide keeps the read here: alive is a
// condition of the invocation that is true wherever the value is used. Side by side the
// demo's lighting pass 38.7 -> 36.2 ms, its forward pass 60.0 -> 52.9 (bench/README.md).
bool em_read_once(bool u, bool alive) { return alive && u; }
float em_read_once(float u, bool alive) { return alive ? u : 0.0; }
int em_read_once(int u, bool alive) { return alive ? u : 0; }
vec3 em_read_once(vec3 u, bool alive) { return alive ? u : vec3(0.0); }
vec4 em_read_once(vec4 u, bool alive) { return alive ? u : vec4(0.0); }
mat4 em_read_once(mat4 u, bool alive) { return alive ? u : mat4(0.0); }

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
