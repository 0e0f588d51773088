// gtao.frag: horizon-based, cosine-weighted ambient occlusion (Jimenez et al. 2016,
// XeGTAO) from the world-space G-buffer; renderer/ao_pass.h. Output 1 = open.
//
// Each pixel takes GTAO_SLICES planes through the view direction, rotated by a 4x4
// interleaved pattern (the denoise averages the 16), finds the highest horizon on both
// sides of each slice within u_radius (world units) by GTAO_STEPS screen-space samples
// per side, and integrates the cosine-weighted visibility between the two horizons in
// closed form. Everything is done in world space: the slice direction on screen is a
// world direction along the camera's right and up axes.
in vec2 v_uv;
layout(location = 0) out float out_occlusion;

layout(binding = EM_UNIT_POSITION) uniform sampler2D g_position;
layout(binding = EM_UNIT_NORMAL) uniform sampler2D g_normal_shininess;

uniform mat4 u_view_projection;
uniform vec3 u_camera_position;
uniform vec3 u_camera_right;
uniform vec3 u_camera_up;
uniform vec3 u_camera_forward;
uniform float u_radius;
uniform float u_pixel_scale; // pixels per world unit at view depth 1
uniform vec2 u_size;

#define GTAO_SLICES 2
#define GTAO_STEPS 4
#define PI 3.14159265
#define HALF_PI 1.57079633
// Samples fade out over the last part of the radius, the reference's hard limit.
#define GTAO_FALLOFF 0.1
// Thickness heuristic: a surface seen in front of the pixel is taken to be this
// thick (times the radius) along its camera ray. A depth buffer is a height field, as
// if everything were infinitely thick, which darkens open surfaces behind a silhouette
// (a halo); a sample counts as an occluder where the slab behind it comes within the
// radius, so an overhang whose underside is hidden from the camera still occludes.
#define GTAO_THICKNESS 0.5
#define GTAO_SLAB_FRONT 1.0
// The nearest sample, in pixels: closer ones see the pixel's own surface.
#define GTAO_MIN_PIXELS 1.5

const float BAYER[16] = float[16](0.0, 8.0, 2.0, 10.0, 12.0, 4.0, 14.0, 6.0,
                                  3.0, 11.0, 1.0, 9.0, 15.0, 7.0, 13.0, 5.0);

// The surface point seen through uv: the texel holds the point seen through its
// centre, so the camera ray through uv is taken to the plane through that point with
// the pixel's own normal. That is exact on the pixel's own flat surface, where a
// snapped sample would leave the slice and tilt the horizon, and off by less than a
// pixel on others.
vec3 surface_point(vec3 ray, vec3 texel_point, vec3 texel_normal)
{
    vec3 to_texel = texel_point - u_camera_position;
    float facing = dot(ray, texel_normal);
    float texel_size = dot(to_texel, u_camera_forward) / u_pixel_scale;
    if (abs(facing) < 1e-6)
        return texel_point;
    vec3 q = u_camera_position + ray * (dot(to_texel, texel_normal) / facing);
    return distance(q, texel_point) < 2.0 * texel_size ? q : texel_point;
}

// The cosine of the elevation of the sample at window position `at` seen from p
// (against view direction v), or `low` when it is background, off screen or beyond the
// radius. ray: the camera ray through `at`.
float horizon_cos(vec2 at, vec3 ray, vec3 p, vec3 normal, vec3 v, vec3 axis, float low)
{
    ivec2 texel_at = ivec2(floor(at));
    if (any(lessThan(texel_at, ivec2(0))) || any(greaterThanEqual(texel_at, ivec2(u_size))))
        return low;
    vec4 texel = texelFetch(g_position, texel_at, 0);
    if (texel.w == 0.0)
        return low;
    vec3 delta = surface_point(ray, texel.xyz, normal) - p;
    delta -= axis * dot(delta, axis); // what is left off the slice's plane
    float dist = length(delta);
    if (dist > u_radius) {
        // the nearest point of the slab [delta, delta + thickness * r] within the radius
        vec3 r = normalize(ray);
        float b = dot(delta, r), c = dist * dist - u_radius * u_radius;
        float entry = -b - sqrt(max(b * b - c, 0.0));
        if (b >= 0.0 || b * b < c || entry > GTAO_THICKNESS * u_radius ||
            dot(delta, v) > GTAO_SLAB_FRONT * u_radius)
            return low;
        delta += r * entry;
        return max(low, dot(delta, v) / u_radius);
    }
    float weight = clamp((u_radius - dist) / (GTAO_FALLOFF * u_radius), 0.0, 1.0);
    return mix(low, dot(delta, v) / max(dist, 1e-9), weight);
}

// The integral of cos(theta - n) |sin theta| from 0 to h (XeGTAO's iarc).
float arc(float h, float n, float cos_n, float sin_n)
{
    return 0.25 * (cos_n + 2.0 * h * sin_n - cos(2.0 * h - n));
}

void main()
{
    vec4 world = texelFetch(g_position, ivec2(gl_FragCoord.xy), 0);
    if (world.w == 0.0) {
        out_occlusion = 1.0;
        return;
    }
    vec3 p = world.xyz;
    vec3 normal = normalize(texelFetch(g_normal_shininess, ivec2(gl_FragCoord.xy), 0).xyz);
    vec3 v = normalize(u_camera_position - p);
    float view_depth = dot(p - u_camera_position, u_camera_forward);
    vec3 centre_ray = (p - u_camera_position) / view_depth; // forward component 1
    float radius_pixels = u_radius * u_pixel_scale / view_depth;
    if (radius_pixels < GTAO_MIN_PIXELS) {
        out_occlusion = 1.0;
        return;
    }
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    int cell = (pixel.x & 3) + 4 * (pixel.y & 3);
    float rotation = (BAYER[cell] + 0.5) / 16.0;
    float jitter = fract(0.5 + float(cell) * 0.618034);

    // Each slice's visibility is divided by what it would be unoccluded, summed over the
    // pixel's slices: a single slice over- or underestimates an open hemisphere (only
    // the average over all slice angles is exactly 1), which would otherwise show as
    // the rotation pattern and, clamped to 1, as a darkening of open surfaces.
    float visibility = 0.0, open = 0.0;
    for (int s = 0; s < GTAO_SLICES; s++) {
        float phi = (float(s) + rotation) * PI / float(GTAO_SLICES);
        vec2 omega = vec2(cos(phi), sin(phi));
        vec3 direction = u_camera_right * omega.x + u_camera_up * omega.y;
        vec3 ortho = normalize(direction - dot(direction, v) * v);
        vec3 axis = normalize(cross(ortho, v));
        vec3 projected = normal - axis * dot(normal, axis);
        float projected_length = length(projected);
        if (projected_length < 1e-6)
            continue;
        float cos_n = clamp(dot(projected, v) / projected_length, 0.0, 1.0);
        float n = (dot(projected, ortho) < 0.0 ? -1.0 : 1.0) * acos(cos_n);
        float low_plus = cos(n + HALF_PI), low_minus = cos(n - HALF_PI);
        float cos_plus = low_plus, cos_minus = low_minus;
        for (int j = 0; j < GTAO_STEPS; j++) {
            float t = (float(j) + jitter) / float(GTAO_STEPS);
            float pixels = max(t * t * radius_pixels, GTAO_MIN_PIXELS + float(j));
            vec2 offset = omega * pixels;
            vec3 ray_offset = direction * (pixels / u_pixel_scale);
            cos_plus = max(cos_plus, horizon_cos(gl_FragCoord.xy + offset, centre_ray + ray_offset,
                                                 p, normal, v, axis, low_plus));
            cos_minus = max(cos_minus, horizon_cos(gl_FragCoord.xy - offset, centre_ray - ray_offset,
                                                   p, normal, v, axis, low_minus));
        }
        float h_plus = min(acos(clamp(cos_plus, -1.0, 1.0)), n + HALF_PI);
        float h_minus = max(-acos(clamp(cos_minus, -1.0, 1.0)), n - HALF_PI);
        float sin_n = sin(n);
        visibility += projected_length * (arc(h_plus, n, cos_n, sin_n) + arc(h_minus, n, cos_n, sin_n));
        open += projected_length * (cos_n + n * sin_n);
    }
    out_occlusion = open > 0.0 ? clamp(visibility / open, 0.0, 1.0) : 1.0;
}
