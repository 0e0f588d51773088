// gtao.frag: horizon-based, cosine-weighted ambient occlusion (Jimenez et al. 2016,
// XeGTAO) from the world-space G-buffer; renderer/ao_pass.h. Output 1 = open.
//
// Each pixel takes GTAO_SLICES planes through the view direction, rotated by a 4x4
// interleaved pattern (3x3 at half size; the denoise averages them), finds the highest
// horizon on both sides of each slice within u_radius (world units) by GTAO_STEPS
// screen-space samples per side, and integrates the cosine-weighted visibility between
// the two horizons in closed form. Where a sample is an overhang (sample_blocks), it
// blocks only its own span of angles, not everything below it: what it hides between the
// horizons is taken off in closed form too, as with a visibility bitmask (Therrien et al.
// 2023) of a single run per side. Everything is done in world space: the slice direction
// on screen is a world direction along the camera's right and up axes (the camera block
// of gbuffer.glsl).
//
// A sample reads one texel of ao_texel.glsl: its view depth, the back behind it and which
// way it faces, in one fetch of 8 bytes (the pixel's own depth is read there too, its
// normal from the G-buffer). At full size ao_coverage.frag packs them from the G-buffer
// and the back faces' pass (back_depth.frag). GTAO_HALF (--ssao-resolution half) reads
// the coverage pass's texels at half size (texel q is the G-buffer's texel 2q): a
// quarter of the texels, an eighth of the bytes of the G-buffer's view depth, which took
// the demo's AO pass from 37 to 26 ms at 1280x720 on llvmpipe (the same pixels' fetches,
// from memory that stays in the cache); its backs are guessed where a surface is a
// ball, as the back faces are not drawn at half size.
in vec2 v_uv;
// AO, and the view depth (0: background) that the denoise and the half-size upsample
// test texels by; at full size the AO alone goes to the raw target too (the ssao-raw
// AOV, the lighting without blur), and both to GTAO's own term, which the denoise reads
layout(location = 0) out vec2 out_occlusion;
#ifndef GTAO_HALF
layout(location = 1) out vec2 out_term;
#endif

uniform float u_radius;
// RG32UI: view depth, back, normal (ao_texel.glsl, written by ao_coverage.frag)
layout(binding = EM_UNIT_AO_TEXELS) uniform usampler2D u_ao_texels;
uniform float u_pixel_scale; // pixels per world unit at view depth 1
uniform int u_scale;  // 1, or 2 at half size: a fragment stands for G-buffer texel 2 x its own

#define GTAO_SLICES 2
#define GTAO_STEPS 4
#define PI 3.14159265
#define HALF_PI 1.57079633
// Samples fade out over the last part of the radius, the reference's hard limit.
#define GTAO_FALLOFF 0.1
// Thickness: a surface seen in front of the pixel spans, along its camera ray, from its
// depth to the nearest back face behind it (back_depth.frag; at half size a ball's
// guessed back), or where it has none (an open mesh; at half size anything but a ball)
// this thick times the radius. A depth buffer alone is a height field, as if
// everything were infinitely thick, which darkens open surfaces behind a silhouette (a
// halo); a sample counts as an occluder where its span comes within the radius, so an
// overhang whose underside is hidden from the camera still occludes. Measured against
// the assumed 0.5 R (make ao-check): the sphere's crease bias +0.265 -> +0.074, the
// demo's +0.100 -> +0.069.
#define GTAO_THICKNESS 0.5
#define GTAO_SLAB_FRONT 1.0
// A sample far in front facing away counts where its back faces reach to within this
// times the radius of the pixel's depth (an overhang, not a halo). Measured on the
// tests/ao cases: 0.5 keeps the sphere's crease bias at +0.079 against the +-0.08 target,
// 0.8 lets the demo's halo reach -0.019 against -0.02; 0.65 is between.
#define GTAO_BACK_REACH 0.65
// The nearest sample, in pixels: closer ones see the pixel's own surface.
#define GTAO_MIN_PIXELS 1.5
// Where a slice's samples lie, as a fraction of the radius for t = (step + jitter) /
// GTAO_STEPS: evenly. Against t^2, which crowds them near the pixel and reaches 0.77 R at
// most, make ao-check's demo MAE 0.034 -> 0.029 and its crease bias +0.068 -> +0.041, the
// sphere's +0.082 -> +0.035 and every case's r higher (at half size too: the demo's crease
// bias +0.098 -> +0.072).
#define GTAO_SPACING(t) (t)

// The slice rotations, each pattern's cells in an order that puts distant rotations side
// by side. At half size the denoise's 3 taps are centred on the pixel: the 4 of a 4x4
// pattern (offsets -2..1) shifted the term by a full-size pixel and spread it over 8, which
// took ao-check's cube crease bias at half size to +0.069 and the demo's halo to -0.036
// (3x3: +0.040, -0.023).
#ifdef GTAO_HALF
#define GTAO_PATTERN 3
const float ROTATION_ORDER[9] = float[9](0.0, 7.0, 3.0, 6.0, 5.0, 2.0, 4.0, 1.0, 8.0);
#else
#define GTAO_PATTERN 4
const float ROTATION_ORDER[16] = float[16](0.0, 8.0, 2.0, 10.0, 12.0, 4.0, 14.0, 6.0,
                                           3.0, 11.0, 1.0, 9.0, 15.0, 7.0, 13.0, 5.0);
#endif

// The view depth of the nearest back face behind a G-buffer texel, 0 where there is none
// (passes.c, back_depth_pass), as its texel holds it (depth_back: its view depth and
// back). At half size, where the back faces are not drawn, the one
// the coverage pass guessed where the surface is a ball (ao_coverage.frag), where that
// is thicker along the sample's ray than the assumed thickness (ray_length: the ray's
// length per unit of view depth). Against no guess (make ao-check, half size): the
// sphere's crease bias +0.235 -> +0.066 and its r 0.902 -> 0.983, the figure's and the
// demo's figures the same within 0.002, the Sponza atrium's too. A ball guessed wherever
// the surface is convex along either axis, not only where it curves alike both ways,
// made the figure's halo -0.044 and the demo's -0.052 (the figure's belly is a tube, far
// thinner than a ball of its girth).
float back_face_depth(vec2 depth_back, float ray_length)
{
#ifdef GTAO_HALF
    float thickness = (depth_back.y - depth_back.x) * ray_length;
    return thickness > GTAO_THICKNESS * u_radius ? depth_back.y : 0.0;
#else
    return depth_back.y;
#endif
}

// What the samples (and the pixel itself) read of texel q: its view depth (0:
// background), the back behind it and its octahedral normal, all in one fetch
// (ao_texel.glsl), near the other samples' in memory.
vec4 geometry_texel(ivec2 q)
{
    return em_ao_texel_unpack(texelFetch(u_ao_texels, q, 0).xy);
}

// The normal of a sample's texel, whose geometry_texel is texel, for which way it faces:
// 8 bits an axis, not of unit length (a square root and a division fewer a sample).
vec3 sample_normal(vec4 texel)
{
    return em_gbuffer_normal_direction(texel.ba);
}

// What every sample of a pixel needs.
struct Pixel {
    vec3 centre_ray;  // camera ray through the pixel, forward component 1
    float view_depth; // p = camera + centre_ray * view_depth
    vec3 p_offset;    // p - camera: centre_ray * view_depth
    vec3 normal;
    vec3 normal_ndc;    // em_gbuffer_normal_ndc(normal): a texel's plane tests take no
                        // rebuilt position
    float plane_offset; // dot(normal, p_offset)
    vec3 v;           // unit, towards the camera
};

// acos to within 0.01 radians, far cheaper on a CPU rasteriser (XeGTAO's FastACos).
float fast_acos(float x)
{
    float a = abs(x);
    float r = (-0.156583 * a + HALF_PI) * sqrt(1.0 - a);
    return x >= 0.0 ? r : PI - r;
}

// The integral of cos(theta - n) |sin theta| from 0 to h (XeGTAO's iarc).
float arc(float h, float n, float cos_n, float sin_n)
{
    return 0.25 * (cos_n + 2.0 * h * sin_n - cos(2.0 * h - n));
}

// What a sample blocks, (top, bottom), in cosines of elevations against v on the sample's
// side of the slice: as a height field everything from its elevation `top` down to the
// hemisphere's edge (bottom FIELD); a span only the elevations from top down to bottom;
// nothing (BLOCKS_NOTHING). Cosines lie in [-1, 1], so the markers compare with them.
#define FIELD -2.0
const vec2 BLOCKS_NOTHING = vec2(-2.0, 2.0);
bool is_field(vec2 b)
{
    return b.y < -1.5;
}
bool is_span(vec2 b)
{
    return b.x > -1.5 && b.y > -1.5;
}

// What the sample at window position `at` blocks, seen from the pixel. ray: the camera
// ray through `at` (forward component 1), in the slice's plane; facing: its dot with the
// pixel's normal; low: the cosine of the hemisphere's edge on the sample's side.
//
// The texel holds the point seen through its centre, not through `at` (at half size the
// centre of the G-buffer's texel 2q, up to 1.5 pixels away): the sample is taken where the
// ray through `at` meets the plane through that point with the pixel's normal, which
// keeps it in the slice's plane and its height above the pixel's plane, and is exact on
// the pixel's own flat surface (a snapped sample would tilt its horizon). Where that
// meeting is far along the ray (grazing) and the point is off the pixel's plane, the
// sample is at the texel's depth on the ray instead. That a point on the plane keeps the
// meeting matters at half size, where the snap is longer: without it the far floor of
// ao-check's cases darkened (cube halo -0.212).
//
// A sample within the radius blocks as a height field. One beyond it blocks through its
// slab, the part of its camera ray it occupies (its thickness), where that comes within
// the radius: as a height field from where the slab enters the radius if its surface
// faces the pixel (a wall or a crate rising from the pixel's floor), but only the slab's
// own angles within the radius if it faces away (an overhang: the floor under a figure's
// belly sees past it, below it). Against a height field there too (make ao-check, with
// add_sample's joins), the figure's r 0.908 -> 0.920 at full size and 0.894 -> 0.900 at
// half, the demo's halo at half -0.023 -> -0.019.
vec2 sample_blocks(vec2 at, vec3 ray, float facing, Pixel px, float low)
{
#ifdef GTAO_HALF
    ivec2 q = ivec2(floor(at * 0.5)), texel_at = q * 2;
#else
    ivec2 q = ivec2(floor(at)), texel_at = q;
#endif
    ivec2 bounds = textureSize(u_ao_texels, 0);
    if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, bounds)))
        return BLOCKS_NOTHING;
    vec4 texel = geometry_texel(q);
    float texel_depth = texel.x;
    if (texel_depth == 0.0)
        return BLOCKS_NOTHING;
    // (texel - camera).n
    float along_normal = texel_depth * dot(px.normal_ndc, vec3(em_gbuffer_ndc(texel_at), 1.0));
    float t = along_normal / facing;
    float height = along_normal - px.plane_offset;
    if (!(abs(t - texel_depth) * u_pixel_scale < 4.0 * texel_depth) &&
        !(abs(height) < EM_GBUFFER_SAME_SURFACE * px.view_depth))
        t = texel_depth;
    vec3 delta = ray * t - px.p_offset;
    float dist_squared = dot(delta, delta), radius_squared = u_radius * u_radius;
    if (dist_squared <= radius_squared) {
        float dist = sqrt(dist_squared);
        float weight = clamp((u_radius - dist) / (GTAO_FALLOFF * u_radius), 0.0, 1.0);
        return vec2(mix(low, dot(delta, px.v) / max(dist, 1e-9), weight), FIELD);
    }
    // the part of the slab [delta, delta + thickness * r] within the radius
    vec3 r = ray * inversesqrt(dot(ray, ray));
    float b = dot(delta, r), c = dist_squared - radius_squared;
    float half_chord = sqrt(max(b * b - c, 0.0)); // of the ray's path through the radius
    float entry = -b - half_chord;
    float ray_length = length(ray);
    float back = back_face_depth(texel.xy, ray_length);
    bool measured = back > texel_depth;
    float thickness = measured ? (back - texel_depth) * ray_length : GTAO_THICKNESS * u_radius;
    if (b >= 0.0 || b * b < c || entry > thickness)
        return BLOCKS_NOTHING;
    bool faces_away = dot(sample_normal(texel), delta) > 0.0;
    // Far in front, only a surface that faces the pixel hides an underside near it (an
    // overhang), or one whose back faces reach back to about the pixel's depth; any
    // other facing away is the front of something standing between the pixel and the
    // camera, and its slab would be a halo (the demo's: -0.041 without this test).
    bool reaches_pixel = measured && back > px.view_depth - GTAO_BACK_REACH * u_radius;
    if (!reaches_pixel && dot(delta, px.v) > GTAO_SLAB_FRONT * u_radius && faces_away)
        return BLOCKS_NOTHING;
    float top = dot(delta + r * entry, px.v) / u_radius; // the entry lies on the radius
    if (!faces_away)
        return vec2(max(low, top), FIELD);
    vec3 last = delta + r * min(-b + half_chord, thickness);
    float bottom = dot(last, px.v) * inversesqrt(max(dot(last, last), 1e-18));
    return vec2(max(top, bottom), min(top, bottom));
}

// The cosine-weighted measure from 0 to h, negative below 0.
float signed_arc(float h, float n, float cos_n, float sin_n)
{
    float a = arc(h, n, cos_n, sin_n);
    return h < 0.0 ? -a : a;
}

// Adds a sample's blocks b to its side's: horizon, the highest elevation its height
// fields reach; spans, the hull of its other spans (empty: top < bottom); last, its
// previous sample's. Occluding samples in a row are taken as one surface between them:
// a span beside a height field joins it (the field reaches up to the span's top), and a
// side's other spans count as one, their hull. Against each span on its own (make
// ao-check, full size), the sphere's crease bias +0.064 -> +0.050 and the demo's +0.074
// -> +0.055.
void add_sample(vec2 b, inout float horizon, inout vec2 spans, inout vec2 last)
{
    if (is_field(b) || (is_span(b) && is_field(last)))
        horizon = max(horizon, b.x);
    if (is_field(b) && is_span(last))
        horizon = max(horizon, last.x);
    if (is_span(b) && !is_field(last))
        spans = vec2(max(spans.x, b.x), min(spans.y, b.y));
    last = b;
}

// The cosine-weighted measure of what a side's spans (add_sample; sign: the side's, +1
// or -1) hide between the horizons h_minus and h_plus (slice angles from v towards ortho):
// their hull's, as one run of a visibility bitmask. The two sides' hulls do not overlap,
// one lying on each side of v.
float hidden_by_spans(vec2 spans, float sign, float h_minus, float h_plus, float n,
                      float cos_n, float sin_n)
{
    if (!(spans.x >= spans.y))
        return 0.0;
    float high = sign * fast_acos(clamp(spans.x, -1.0, 1.0));
    float low = sign * fast_acos(clamp(spans.y, -1.0, 1.0));
    float from = max(min(high, low), h_minus), to = min(max(high, low), h_plus);
    return to > from ? signed_arc(to, n, cos_n, sin_n) - signed_arc(from, n, cos_n, sin_n) : 0.0;
}

// term: AO, view depth
void put_term(vec2 term)
{
    out_occlusion = term;
#ifndef GTAO_HALF
    out_term = term;
#endif
}

void main()
{
    // Positions are the G-buffer's pixels throughout; the rotation pattern tiles this
    // pass's own pixels, so that the denoise's taps cover it once at either size.
    ivec2 own = ivec2(gl_FragCoord.xy), pixel = own * u_scale;
    vec2 centre = vec2(pixel) + 0.5;
    vec4 own_texel = geometry_texel(own); // at full size own is pixel
    float view_depth = own_texel.x;
    if (view_depth == 0.0) {
        put_term(vec2(1.0, 0.0));
        return;
    }
    vec3 centre_ray = em_gbuffer_ray(pixel);
    vec3 p_offset = centre_ray * view_depth;
    vec3 normal = em_gbuffer_normal(pixel);
    vec3 v = normalize(-p_offset);
    Pixel px = Pixel(centre_ray, view_depth, p_offset, normal, em_gbuffer_normal_ndc(normal),
                     dot(normal, p_offset), v);
    float centre_facing = dot(px.centre_ray, normal);
    float radius_pixels = u_radius * u_pixel_scale / view_depth;
    if (radius_pixels < GTAO_MIN_PIXELS) {
        put_term(vec2(1.0, view_depth));
        return;
    }
    int cell = own.x % GTAO_PATTERN + GTAO_PATTERN * (own.y % GTAO_PATTERN);
    float rotation = (ROTATION_ORDER[cell] + 0.5) / float(GTAO_PATTERN * GTAO_PATTERN);
    float jitter = fract(0.5 + float(cell) * 0.618034);

    // Each slice's visibility is divided by what it would be unoccluded, summed over the
    // pixel's slices: a single slice over- or underestimates an open hemisphere (only
    // the average over all slice angles is exactly 1), which would otherwise show as
    // the rotation pattern and, clamped to 1, as a darkening of open surfaces.
    float visibility = 0.0, open = 0.0;
    for (int s = 0; s < GTAO_SLICES; s++) {
        float phi = (float(s) + rotation) * PI / float(GTAO_SLICES);
        vec2 omega = vec2(cos(phi), sin(phi));
        vec3 direction = em_camera.right.xyz * omega.x + em_camera.up.xyz * omega.y;
        vec3 ortho = normalize(direction - dot(direction, v) * v);
        vec3 axis = cross(ortho, v); // unit: ortho and v are orthonormal
        vec3 projected = normal - axis * dot(normal, axis);
        float projected_length = length(projected);
        if (projected_length < 1e-6)
            continue;
        float cos_n = clamp(dot(projected, v) / projected_length, 0.0, 1.0);
        float sign_n = dot(projected, ortho) < 0.0 ? -1.0 : 1.0;
        float n = sign_n * fast_acos(cos_n);
        float sin_n = sign_n * sqrt(1.0 - cos_n * cos_n);
        float low_plus = -sin_n, low_minus = sin_n; // cos(n + pi/2), cos(n - pi/2)
        float horizon_plus = low_plus, horizon_minus = low_minus;
        vec2 spans_plus = BLOCKS_NOTHING, spans_minus = BLOCKS_NOTHING; // empty hulls
        vec2 last_plus = BLOCKS_NOTHING, last_minus = BLOCKS_NOTHING;
        float direction_facing = dot(direction, normal);
        for (int j = 0; j < GTAO_STEPS; j++) {
            float t = (float(j) + jitter) / float(GTAO_STEPS);
            float pixels = max(GTAO_SPACING(t) * radius_pixels, GTAO_MIN_PIXELS + float(j));
            vec2 offset = omega * pixels;
            float world_step = pixels / u_pixel_scale; // the ray's shift per unit of depth
            vec3 ray_offset = direction * world_step;
            float facing_offset = direction_facing * world_step;
            add_sample(sample_blocks(centre + offset, px.centre_ray + ray_offset,
                                     centre_facing + facing_offset, px, low_plus),
                       horizon_plus, spans_plus, last_plus);
            add_sample(sample_blocks(centre - offset, px.centre_ray - ray_offset,
                                     centre_facing - facing_offset, px, low_minus),
                       horizon_minus, spans_minus, last_minus);
        }
        float h_plus = min(fast_acos(clamp(horizon_plus, -1.0, 1.0)), n + HALF_PI);
        float h_minus = max(-fast_acos(clamp(horizon_minus, -1.0, 1.0)), n - HALF_PI);
        float seen = arc(h_plus, n, cos_n, sin_n) + arc(h_minus, n, cos_n, sin_n);
        seen -= hidden_by_spans(spans_plus, 1.0, h_minus, h_plus, n, cos_n, sin_n) +
                hidden_by_spans(spans_minus, -1.0, h_minus, h_plus, n, cos_n, sin_n);
        visibility += projected_length * max(seen, 0.0);
        open += projected_length * (cos_n + n * sin_n);
    }
    put_term(vec2(open > 0.0 ? clamp(visibility / open, 0.0, 1.0) : 1.0, view_depth));
}
