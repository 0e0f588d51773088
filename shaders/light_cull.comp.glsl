// light_cull.comp: the tiled lighting's first half. Each tile (EM_LIGHT_TILE_SIZE square)
// bounds the view-space points its pixels see by a box (their x, y and depth ranges) and
// keeps, in a bit mask, the lights whose spheres of influence reach that box; the tiled
// lighting.frag then shades each pixel with its tile's lights only, so the cost per pixel
// follows the lights near it, not every light of the scene. The mask keeps every light
// that can reach a pixel of the tile (the box holds them all, and the radius is padded
// for rounding), so the picture is the untiled pass's.
//
// Shading is not done here: on llvmpipe a compute shader's per-pixel work costs several
// times a fragment shader's (bench/lights.txt, 1 light: 55 ms against 14 ms for the
// lighting alone), so this pass only reads depth.
layout(local_size_x = EM_LIGHT_TILE_SIZE) in;

// (the masks' layout: tile_lights.glsl)
uniform bool u_cull;   // false: every light is kept in every tile (--no-cull)

// lights tested a round, each round's masks built in shared memory; whole summary words
#define CHUNK 4096
#if CHUNK % 1024 != 0
#error "a chunk must fill whole summary words"
#endif
shared uint s_min_depth;
shared uint s_max_depth;
shared uint s_min_xy[2]; // view-space x and y of the tile's points, as ordered_bits
shared uint s_max_xy[2];
shared uint s_mask[CHUNK / 32];

// A float's bits as a uint that sorts as the float does, negative ones too (atomicMin and
// atomicMax take integers).
uint ordered_bits(float f)
{
    uint u = floatBitsToUint(f);
    return (u & 0x80000000u) != 0u ? ~u : u | 0x80000000u;
}

float ordered_float(uint u)
{
    return uintBitsToFloat((u & 0x80000000u) != 0u ? u & 0x7fffffffu : ~u);
}

// Whether light i's sphere reaches the box. The padding covers the rounding between this
// view-space test and the shading's world-space one (em_shade_light's cut-off).
bool light_reaches_box(int i, mat4 view, bool cull, vec3 box_low, vec3 box_high)
{
    if (!cull)
        return true;
    Light light = em_light(i);
    vec3 center = (view * vec4(light.position.xyz, 1.0)).xyz;
    vec3 outside = center - clamp(center, box_low, box_high);
    float reach = light.position.w * 1.0001 + 1e-4 * abs(box_low.z);
    return dot(outside, outside) <= reach * reach;
}

// Each invocation bounds one column of the tile in registers, then merges it.
void bound_tile_points(uint local)
{
    if (local == 0u) {
        s_min_depth = s_min_xy[0] = s_min_xy[1] = 0xffffffffu;
        s_max_depth = s_max_xy[0] = s_max_xy[1] = 0u;
    }
    barrier();
    vec3 low = vec3(1e38), high = vec3(-1e38);
    ivec2 size = ivec2(em_gbuffer_size());
    int x = int(gl_WorkGroupID.x) * EM_LIGHT_TILE_SIZE + int(local);
    for (int row = 0; row < EM_LIGHT_TILE_SIZE; row++) {
        ivec2 pixel = ivec2(x, int(gl_WorkGroupID.y) * EM_LIGHT_TILE_SIZE + row);
        float depth = all(lessThan(pixel, size)) ? em_gbuffer_view_depth(pixel) : 0.0;
        if (depth != 0.0) {
            vec3 point = vec3(em_gbuffer_view_position(pixel, depth).xy, depth);
            low = min(low, point);
            high = max(high, point);
        }
    }
    if (high.z > 0.0) {
        atomicMin(s_min_depth, ordered_bits(low.z));
        atomicMax(s_max_depth, ordered_bits(high.z));
        atomicMin(s_min_xy[0], ordered_bits(low.x));
        atomicMin(s_min_xy[1], ordered_bits(low.y));
        atomicMax(s_max_xy[0], ordered_bits(high.x));
        atomicMax(s_max_xy[1], ordered_bits(high.y));
    }
    barrier();
}

void main()
{
    uint local = gl_LocalInvocationIndex;
    bound_tile_points(local);
    bool tile_has_geometry = s_max_depth != 0u;
    vec3 box_low = vec3(ordered_float(s_min_xy[0]), ordered_float(s_min_xy[1]),
                        -ordered_float(s_max_depth));
    vec3 box_high = vec3(ordered_float(s_max_xy[0]), ordered_float(s_max_xy[1]),
                         -ordered_float(s_min_depth));
    int summaries = em_tile_summaries();
    int first = em_tile_first_word(ivec2(gl_WorkGroupID.xy));
    // read before the loops (em_read_once)
    mat4 view = em_read_once(em_camera.view, tile_has_geometry);
    bool cull = em_read_once(u_cull, tile_has_geometry);

    for (int base = 0; base < u_light_count; base += CHUNK) {
        int count = min(CHUNK, u_light_count - base);
        for (int w = int(local); w < CHUNK / 32; w += EM_LIGHT_TILE_SIZE)
            s_mask[w] = 0u;
        barrier();
        for (int i = int(local); tile_has_geometry && i < count; i += EM_LIGHT_TILE_SIZE)
            if (light_reaches_box(base + i, view, cull, box_low, box_high))
                atomicOr(s_mask[i >> 5], 1u << uint(i & 31));
        barrier();
        int chunk_words = (count + 31) / 32;
        for (int w = int(local); w < chunk_words; w += EM_LIGHT_TILE_SIZE)
            tile_masks[first + summaries + base / 32 + w] = s_mask[w];
        for (int j = int(local); j < (chunk_words + 31) / 32; j += EM_LIGHT_TILE_SIZE) {
            uint used = 0u;
            for (int k = 0; k < 32 && j * 32 + k < chunk_words; k++)
                used |= s_mask[j * 32 + k] != 0u ? 1u << uint(k) : 0u;
            tile_masks[first + base / 1024 + j] = used;
        }
        barrier();
    }
}
