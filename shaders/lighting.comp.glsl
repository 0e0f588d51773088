// lighting.comp: the deferred lighting pass, tiled: each tile (EM_LIGHT_TILE_SIZE square) finds the depth range
// of its pixels and which lights' spheres of influence reach its part of the view, then
// shades its pixels with those lights only, so the cost per pixel follows the lights
// near it, not every light of the scene. Lights are kept in a bit mask and shaded in
// ascending order, as the untiled loop would: the result does not depend on the tiling
// or on the order threads run in. Alpha is coverage (0 where only background is seen).
// lighting.frag is the same per pixel without the tiles (few lights): keep the two alike.
layout(local_size_x = EM_LIGHT_TILE_SIZE, local_size_y = EM_LIGHT_TILE_SIZE) in;

layout(binding = EM_UNIT_ALBEDO) uniform sampler2D g_albedo_specular;
// 1 x 1 (0, 0, 0, 1) where no material emits (gpu/pipeline.h): every pixel reads that
layout(binding = EM_UNIT_EMISSION) uniform sampler2D g_emission_occlusion;
layout(rgba16f, binding = 0) uniform writeonly image2D u_output;

uniform vec3 u_background;
uniform bool u_cull;   // false: every light is tested at every pixel (--no-cull)

#define CHUNK 4096
shared uint s_min_depth;
shared uint s_max_depth;
shared uint s_mask[CHUNK / 32];

vec4 g_side_planes[4]; // view space, through the eye, inside where dot >= 0

void make_side_planes()
{
    vec2 focal = em_camera.focal_size.xy; // projection[0][0], projection[1][1]
    vec2 low = vec2(gl_WorkGroupID.xy * gl_WorkGroupSize.xy) / em_gbuffer_size() * 2.0 - 1.0;
    vec2 high = vec2((gl_WorkGroupID.xy + 1u) * gl_WorkGroupSize.xy) / em_gbuffer_size() * 2.0 - 1.0;
    g_side_planes[0] = vec4(normalize(vec3(focal.x, 0.0, low.x)), 0.0);
    g_side_planes[1] = vec4(normalize(vec3(-focal.x, 0.0, -high.x)), 0.0);
    g_side_planes[2] = vec4(normalize(vec3(0.0, focal.y, low.y)), 0.0);
    g_side_planes[3] = vec4(normalize(vec3(0.0, -focal.y, -high.y)), 0.0);
}

bool light_reaches_tile(int i, float near_depth, float far_depth)
{
    if (!u_cull)
        return true;
    Light light = em_light(i);
    vec3 center = (em_camera.view * vec4(light.position.xyz, 1.0)).xyz;
    float radius = light.position.w;
    float depth = -center.z;
    if (depth + radius < near_depth || depth - radius > far_depth)
        return false;
    for (int p = 0; p < 4; p++)
        if (dot(g_side_planes[p].xyz, center) < -radius)
            return false;
    return true;
}

void main()
{
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    bool inside = all(lessThan(pixel, ivec2(em_gbuffer_size())));
    uint local = gl_LocalInvocationIndex;
    if (local == 0u) {
        s_min_depth = 0x7f7fffffu;
        s_max_depth = 0u;
    }
    barrier();

    float depth = inside ? em_gbuffer_view_depth(pixel) : 0.0;
    bool covered = depth != 0.0;
    if (covered) {
        atomicMin(s_min_depth, floatBitsToUint(depth)); // positive floats sort as uints
        atomicMax(s_max_depth, floatBitsToUint(depth));
    }
    barrier();
    bool tile_has_geometry = s_max_depth != 0u || s_min_depth != 0x7f7fffffu;
    float near_depth = uintBitsToFloat(s_min_depth), far_depth = uintBitsToFloat(s_max_depth);
    make_side_planes();

    // read after the barriers, so that less of the pixel is kept across them
    EmGeometry g = em_gbuffer_geometry(covered ? pixel : ivec2(0));

    vec4 albedo_specular = covered ? texelFetch(g_albedo_specular, pixel, 0) : vec4(0.0);
    ivec2 emission_size = textureSize(g_emission_occlusion, 0);
    vec4 emission_occlusion = covered ? texelFetch(g_emission_occlusion, min(pixel, emission_size - 1), 0) : vec4(0.0, 0.0, 0.0, 1.0);
    float occlusion = covered ? em_ao_term(pixel, g) * emission_occlusion.a : 1.0;
    vec3 view_direction = normalize(u_camera_position - g.position);
    vec3 color = covered ? em_ambient(albedo_specular.rgb, occlusion) : u_background;

    for (int base = 0; base < u_light_count; base += CHUNK) {
        int count = min(CHUNK, u_light_count - base);
        if (local < uint(CHUNK / 32))
            s_mask[local] = 0u;
        barrier();
        for (int i = int(local); tile_has_geometry && i < count; i += EM_LIGHT_TILE_SIZE * EM_LIGHT_TILE_SIZE)
            if (light_reaches_tile(base + i, near_depth, far_depth))
                atomicOr(s_mask[i >> 5], 1u << uint(i & 31));
        barrier();
        for (int w = 0; covered && w < (count + 31) / 32; w++) {
            uint bits = s_mask[w];
            while (bits != 0u) {
                int b = findLSB(bits);
                bits &= bits - 1u;
                color += em_shade_light(base + w * 32 + b, g.position, g.normal,
                                        view_direction, albedo_specular.rgb, albedo_specular.a,
                                        g.shininess, occlusion);
            }
        }
        barrier();
    }
    color += emission_occlusion.rgb; // emission is unlit
    if (inside)
        imageStore(u_output, pixel, vec4(color, covered ? 1.0 : 0.0));
}
