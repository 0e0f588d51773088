// shading.glsl: Phong point lights (reflection vector) with the original's attenuation,
// ambient and occlusion terms, in linear HDR. Shared by both lighting passes (tiled
// compute, fragment) and the forward pass, so every mode shades by the same code in the
// same order. A light is cut off beyond its radius of influence (position.w), where it
// adds less than a quarter of an 8-bit step.
struct Light {
    vec4 position; // xyz, radius
    vec4 color;
};

// The lights in view, EM_LIGHT_TEXELS texels each in the order of Light's members, in a
// buffer bound as an image (passes.c, upload_lights). Not a uniform block or a storage
// buffer: a light's index varies in a loop, and llvmpipe (Mesa 22) reads either at such
// an index lane by lane, one float at a time, where an image load reads a texel per lane
// (side by side the lighting pass 68.7 -> 62.4 ms on the demo, 194 -> 143 on
// bench/sponza.txt, 108 -> 73 in forward mode; bench/README.md, (g)). An image load, not
// a texel fetch, which costs the same in a loop: llvmpipe calls a function for a fetch
// from a float texture but writes an image load in line, so that at a constant index (the
// unrolled lighting pass, lighting.frag.glsl) the compiler makes the lanes' eight loads
// one.
layout(binding = EM_IMAGE_LIGHTS, rgba32f) readonly uniform imageBuffer u_lights;

Light em_light(int i)
{
    return Light(imageLoad(u_lights, EM_LIGHT_TEXELS * i),
                 imageLoad(u_lights, EM_LIGHT_TEXELS * i + 1));
}

uniform int u_light_count;
uniform vec3 u_camera_position;
uniform vec3 u_attenuation; // constant, linear, quadratic
uniform float u_ambient;

// What a light loop reads of the frame, read once before it (em_read_once; alive: its
// condition).
struct EmLightLoop {
    int light_count;
    vec3 attenuation; // u_attenuation
};

EmLightLoop em_light_loop(bool alive)
{
    return EmLightLoop(em_read_once(u_light_count, alive), em_read_once(u_attenuation, alive));
}

vec3 em_shade_light(int i, EmLightLoop loop, vec3 position, vec3 normal, vec3 view_direction,
                    vec3 albedo, float specular, float shininess, float occlusion)
{
    Light light = em_light(i);
    // The direction and distance from one inverse square root, and the reflection's dot
    // product expanded, dot(V, reflect(-L, N)) = 2 (N.L)(V.N) - V.L, with V.N the pixel's
    // (hoisted out of the light loop): side by side the demo's lighting 38.9 -> 35.4 ms,
    // bench/sponza.txt 91.1 -> 86.0, against a division and reflect() (which differ from
    // this by 1/255 at a few pixels of a frame; bench/README.md).
    vec3 to_light = light.position.xyz - position;
    float squared = dot(to_light, to_light);
    float inverse = inversesqrt(max(squared, 1e-12));
    float distance = squared * inverse;
    vec3 light_direction = to_light * inverse;
    float attenuation = 1.0 / (loop.attenuation.x + loop.attenuation.y * distance +
                               loop.attenuation.z * squared);
    float facing = dot(normal, light_direction);
    float diffuse = max(facing, 0.0);
    float mirrored =
        2.0 * facing * dot(view_direction, normal) - dot(view_direction, light_direction);
    float highlight = specular * pow(max(mirrored, 0.0), shininess);
    vec3 lit = attenuation * (occlusion * diffuse + highlight) * light.color.rgb * albedo;
    // cut off by a select, not an early return: SIMD lanes shade every light anyway, and
    // the return's masks cost more (the demo's lighting 51.6 -> 50.0 ms, bench/lights.txt
    // the same)
    return distance > light.position.w ? vec3(0.0) : lit;
}

vec3 em_ambient(vec3 albedo, float occlusion)
{
    return u_ambient * occlusion * albedo;
}

// alive: em_light_loop's condition
vec3 em_shade(vec3 position, vec3 normal, vec3 albedo, float specular, float shininess,
              float occlusion, bool alive)
{
    vec3 view_direction = normalize(u_camera_position - position);
    vec3 color = em_ambient(albedo, occlusion);
    EmLightLoop loop = em_light_loop(alive);
    for (int i = 0; i < loop.light_count; i++)
        color += em_shade_light(i, loop, position, normal, view_direction, albedo, specular,
                                shininess, occlusion);
    return color;
}
