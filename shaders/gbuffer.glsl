// gbuffer.glsl: the one place that knows how the G-buffer's geometry is stored
// (renderer/gpu/pipeline.h has the table): every pass that reads or writes position,
// view depth, normal, shininess or albedo goes through these functions, so that the
// layout can change here and in pipeline.c/gbuffer.c only.
//
//   view depth + shininess  RG32F        linear view depth (distance along the camera's
//                                        forward axis, 0 = background), shininess
//   normal                  RG16_SNORM   octahedral world normal
//   albedo + specular       RGBA8        the albedo's square root (gamma 2), specular
//
// World position is not stored: it is camera + ray(pixel) * view depth, where ray has
// forward component 1 and passes through the pixel's centre, where the geometry pass
// sampled the surface: within 3e-6 of the distance from the camera of the stored
// position it replaces (demo frame at 1280x720; tests/unit/test_gbuffer.c checks 1e-4). The octahedral normal at 16 bits per axis is within 0.004
// degrees of the unit normal written (renderer/gpu/gbuffer.h), finer than the half
// floats it replaces (up to 0.023 degrees).
//
// The camera block (EmCameraData, common.glsl; renderer/gpu/gbuffer.c uploads it once per
// frame) carries what the reconstruction and the screen-space passes need. Full-screen
// passes (EM_CAMERA_VARYINGS, programs.h EM_SCREEN_GBUFFER) take it as flat inputs that
// fullscreen.vert copies from the block: llvmpipe reads a uniform block lane by lane in a
// fragment shader (about 20 instructions a component, common.glsl em_read_once) and an
// input in one; side by side the demo's frame 105.5 -> 99.9 ms, GTAO's at half size
// 131.7 -> 107.6 (bench/README.md).
#ifdef EM_CAMERA_VARYINGS
flat in EmCameraData em_camera;
#else
layout(std140, binding = EM_CAMERA_BLOCK_BINDING) uniform EmCamera {
    EmCameraData em_camera;
};
#endif

layout(binding = EM_UNIT_VIEW_DEPTH) uniform sampler2D g_view_depth_shininess;
layout(binding = EM_UNIT_NORMAL) uniform sampler2D g_octahedral_normal;

// ---------------------------------------------------------------- writing (geometry pass)

vec2 em_sign_not_zero(vec2 v)
{
    return vec2(v.x >= 0.0 ? 1.0 : -1.0, v.y >= 0.0 ? 1.0 : -1.0);
}

// A unit normal folded onto the octahedron and unfolded into [-1, 1]^2.
vec2 em_gbuffer_encode_normal(vec3 n)
{
    n /= abs(n.x) + abs(n.y) + abs(n.z);
    return n.z >= 0.0 ? n.xy : (1.0 - abs(n.yx)) * em_sign_not_zero(n.xy);
}

// Albedo is stored as its square root in 8 bits, a gamma-2 curve that spends its codes
// much as sRGB's does: above albedo 0.003 its steps are 0.75-1.34 times an sRGB8 code's,
// finer below, and a value is within 0.0039 of the one written (sRGB8: 0.0045). It
// replaces an SRGB8_ALPHA8 target, whose conversions llvmpipe runs as a function call per
// read and a long one per write: side by side (bench/README.md) the demo's geometry pass
// 23.7 -> 22.0 ms and lighting 56.5 -> 49.7, bench/sponza.txt's 172 -> 158 and 131 -> 121.
// Against the albedo kept in floats, the demo's beauty is within 1/255 (mean 0.00065),
// where the sRGB8 target's was within 2/255 (mean 0.00092).
vec4 em_gbuffer_encode_albedo_specular(vec3 albedo, float specular)
{
    return vec4(sqrt(max(albedo, 0.0)), specular);
}

// ---------------------------------------------------------------- reading

vec4 em_gbuffer_decode_albedo_specular(vec4 stored)
{
    return vec4(stored.rgb * stored.rgb, stored.a);
}

vec2 em_gbuffer_size()
{
    return em_camera.focal_size.zw;
}

// The texel a texture(uv) lookup with nearest filtering and clamp-to-edge would read.
ivec2 em_gbuffer_texel(vec2 uv)
{
    return clamp(ivec2(floor(uv * em_gbuffer_size())), ivec2(0), ivec2(em_gbuffer_size()) - 1);
}

float em_gbuffer_view_depth(ivec2 pixel)
{
    return texelFetch(g_view_depth_shininess, pixel, 0).r;
}

bool em_gbuffer_covered(ivec2 pixel)
{
    return em_gbuffer_view_depth(pixel) != 0.0;
}

float em_gbuffer_shininess(ivec2 pixel)
{
    return texelFetch(g_view_depth_shininess, pixel, 0).g;
}

// The pixel's centre in normalized device coordinates.
vec2 em_gbuffer_ndc(ivec2 pixel)
{
    return (vec2(pixel) + 0.5) / em_gbuffer_size() * 2.0 - 1.0;
}

// The camera ray through the pixel's centre, in view space, with z = -1.
vec3 em_gbuffer_view_ray(ivec2 pixel)
{
    return vec3(em_gbuffer_ndc(pixel) / em_camera.focal_size.xy, -1.0);
}

// The camera ray through window position w (forward component 1) is forward + right
// ndc.x / focal.x + up ndc.y / focal.y, so its dot with a world vector n is
// dot(em_gbuffer_normal_ndc(n), vec3(ndc(w), 1)): linear in ndc. A point at view depth d
// on that ray lies d times it from the camera, which takes the distance of a pixel's
// point to a plane without rebuilding the point (the AO passes' surface tests).
vec3 em_gbuffer_normal_ndc(vec3 n)
{
    vec2 focal = em_camera.focal_size.xy;
    return vec3(dot(n, em_camera.right.xyz) / focal.x, dot(n, em_camera.up.xyz) / focal.y,
                dot(n, em_camera.forward.xyz));
}

// The same ray in world space: forward component 1.
vec3 em_gbuffer_ray(ivec2 pixel)
{
    vec3 r = em_gbuffer_view_ray(pixel);
    return em_camera.forward.xyz + em_camera.right.xyz * r.x + em_camera.up.xyz * r.y;
}

// Positions from a view depth already read (each read is a texel fetch: the passes read
// a pixel's depth once and pass it on).
vec3 em_gbuffer_view_position(ivec2 pixel, float view_depth)
{
    return em_gbuffer_view_ray(pixel) * view_depth;
}

vec3 em_gbuffer_position(ivec2 pixel, float view_depth)
{
    return em_camera.position.xyz + em_gbuffer_ray(pixel) * view_depth;
}

// World position; the camera's position on background.
vec3 em_gbuffer_position(ivec2 pixel)
{
    return em_gbuffer_position(pixel, em_gbuffer_view_depth(pixel));
}

// The direction an octahedral normal encodes, not of unit length: enough for which way
// a surface faces.
vec3 em_gbuffer_normal_direction(vec2 e)
{
    vec3 n = vec3(e, 1.0 - abs(e.x) - abs(e.y));
    float fold = max(-n.z, 0.0);
    n.xy -= fold * em_sign_not_zero(n.xy);
    return n;
}

vec3 em_gbuffer_decode_normal(vec2 e)
{
    return normalize(em_gbuffer_normal_direction(e));
}

// Unit world normal of a covered pixel (on background: (0, 0, 1), meaningless).
vec3 em_gbuffer_normal(ivec2 pixel)
{
    return em_gbuffer_decode_normal(texelFetch(g_octahedral_normal, pixel, 0).rg);
}

// All of a pixel's geometry, one fetch per target (the lighting and buffer passes).
struct EmGeometry {
    bool covered;
    float view_depth; // 0 on background
    float shininess;
    vec3 position;    // world; 0 on background, as the old position target held
    vec3 normal;      // world, unit; 0 on background
};

EmGeometry em_gbuffer_geometry(ivec2 pixel)
{
    vec2 depth_shininess = texelFetch(g_view_depth_shininess, pixel, 0).rg;
    EmGeometry g;
    g.covered = depth_shininess.x != 0.0;
    g.view_depth = depth_shininess.x;
    g.shininess = depth_shininess.y;
    g.position = g.covered ? em_gbuffer_position(pixel, g.view_depth) : vec3(0.0);
    g.normal = g.covered ? em_gbuffer_normal(pixel) : vec3(0.0);
    return g;
}

// By uv, for samples at any screen position: the targets sample nearest with
// clamp-to-edge (gl_util.c), so texture() reads the texel em_gbuffer_texel names, with
// less arithmetic per sample (SSAO takes 16 or more).
float em_gbuffer_view_depth(vec2 uv)
{
    return texture(g_view_depth_shininess, uv).r;
}

// A neighbour's point counts as the pixel's own surface within this distance of the
// pixel's tangent plane, as a fraction of the view depth (the AO denoise and upsample,
// so that neither carries AO across a silhouette).
#define EM_GBUFFER_SAME_SURFACE 0.02
