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

// What a pixel's lights add, before its albedo, occlusion and specular intensity, which
// are the same for every light and multiply the sums once (em_lit_color) instead of each
// light's term: 7 operations fewer a light, side by side at 1280x720 bench/sponza.txt's
// lighting pass 94.0 -> 85.8 and 92.5 -> 88.9 ms (33 lights), bench/lights.txt's tiled one
// 1083 -> 950 ms; the pictures the same but for rounding (the demo's frame 60: one pixel
// of 230400 by 1/255; bench/README.md).
struct EmLit {
    vec3 diffuse;   // sum of attenuation * N.L * colour
    vec3 highlight; // sum of attenuation * (R.V)^shininess * colour
};

// Adds light i to the sums.
void em_shade_light(int i, EmLightLoop loop, vec3 position, vec3 normal, vec3 view_direction,
                    float shininess, inout EmLit lit)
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
    float highlight = pow(max(mirrored, 0.0), shininess);
    // cut off by a select, not an early return: SIMD lanes shade every light anyway, and
    // the return's masks cost more (the demo's lighting 51.6 -> 50.0 ms, bench/lights.txt
    // the same)
    attenuation = distance > light.position.w ? 0.0 : attenuation;
    lit.diffuse += attenuation * diffuse * light.color.rgb;
    lit.highlight += attenuation * highlight * light.color.rgb;
}

// A pixel's lit colour from its lights' sums.
vec3 em_lit_color(EmLit lit, vec3 albedo, float specular, float occlusion)
{
    return (occlusion * lit.diffuse + specular * lit.highlight) * albedo;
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
    EmLit lit = EmLit(vec3(0.0), vec3(0.0));
    for (int i = 0; i < loop.light_count; i++)
        em_shade_light(i, loop, position, normal, view_direction, shininess, lit);
    return color + em_lit_color(lit, albedo, specular, occlusion);
}
