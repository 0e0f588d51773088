// buffer.frag: one G-buffer quantity as an image: raw values for EXR AOVs, or the
// documented 0..1 visualisation (with the file's transfer for colours) for PNG AOVs and
// the --mode views, by the EM_AOV_* codes of renderer/gpu/shader_shared.h.
in vec2 v_uv;
layout(location = 0) out vec4 out_value;

layout(binding = EM_UNIT_ALBEDO) uniform sampler2D g_albedo_specular;
layout(binding = EM_UNIT_AO) uniform sampler2D u_occlusion;
layout(binding = EM_UNIT_AO_RAW) uniform sampler2D u_occlusion_raw;
layout(binding = EM_UNIT_EMISSION) uniform sampler2D g_emission_occlusion;
layout(binding = EM_UNIT_IDS) uniform usampler2D g_ids;
layout(binding = EM_UNIT_MOTION) uniform sampler2D g_motion;

// The quantity, an EM_AOV_* code: each is its own program (EM_BUFFER_AOV, gpu/programs.c),
// as llvmpipe would run every quantity's branch for each one (a demo normal view 59 ->
// 15 ms with a uniform choosing it).
const int em_aov = EM_BUFFER_AOV;
uniform bool u_visualise;
uniform bool u_srgb;
uniform vec4 u_bounds;      // scene bounding sphere: centre, radius
uniform vec2 u_depth_range; // shown as 0..1
uniform float u_far;        // raw depth of background pixels
uniform float u_shininess_range;
uniform float u_motion_range; // pixels shown at full saturation

// With --ssaa N the G-buffer is N times the output's size per axis: colour-like
// quantities (albedo, specular, shininess, ssao, ssao-raw, emission) are the mean of a
// pixel's N x N samples; position, normal and depth are never averaged (a mean of two
// surfaces is neither) and come from its sample (N/2, N/2) counted from the top left
// (integer division), as does coverage.
uniform int u_ssaa;
ivec2 g_sample; // the sample read, when u_ssaa > 1

vec4 at(sampler2D target)
{
    return u_ssaa <= 1 ? texture(target, v_uv) : texelFetch(target, g_sample, 0);
}

// The G-buffer texel read (gbuffer.glsl), by the same rule.
ivec2 gbuffer_pixel()
{
    return u_ssaa <= 1 ? em_gbuffer_texel(v_uv) : g_sample;
}

bool averaged()
{
    return em_aov == EM_AOV_ALBEDO || em_aov == EM_AOV_SPECULAR ||
           em_aov == EM_AOV_SHININESS || em_aov == EM_AOV_SSAO ||
           em_aov == EM_AOV_SSAO_RAW || em_aov == EM_AOV_EMISSION;
}

vec4 raw_value(EmGeometry g)
{
    bool covered = g.covered;
    if (em_aov == EM_AOV_POSITION)
        return vec4(g.position, 1.0);
    if (em_aov == EM_AOV_NORMAL)
        return vec4(g.normal, 1.0);
    if (em_aov == EM_AOV_ALBEDO)
        return vec4(em_gbuffer_decode_albedo_specular(at(g_albedo_specular)).rgb, 1.0);
    if (em_aov == EM_AOV_SPECULAR)
        return vec4(vec3(em_gbuffer_decode_albedo_specular(at(g_albedo_specular)).a), 1.0);
    if (em_aov == EM_AOV_SHININESS)
        return vec4(vec3(g.shininess), 1.0);
    if (em_aov == EM_AOV_DEPTH)
        return vec4(vec3(covered ? g.view_depth : u_far), 1.0);
    if (em_aov == EM_AOV_SSAO)
        return vec4(vec3(at(u_occlusion).r), 1.0);
    if (em_aov == EM_AOV_SSAO_RAW)
        return vec4(vec3(at(u_occlusion_raw).r), 1.0);
    if (em_aov == EM_AOV_EMISSION)
        return vec4(at(g_emission_occlusion).rgb, 1.0);
    // ids and motion are never averaged: with --ssaa, the pixel's sample (N/2, N/2)
    ivec2 pixel = gbuffer_pixel();
    if (em_aov == EM_AOV_MOTION)
        return vec4(covered ? texelFetch(g_motion, pixel, 0).xy : vec2(0.0), 0.0, 1.0);
    uvec3 ids = covered ? texelFetch(g_ids, pixel, 0).xyz : uvec3(0u);
    uint id = em_aov == EM_AOV_INSTANCE ? ids.x : em_aov == EM_AOV_MESH ? ids.y : ids.z;
    return vec4(vec3(float(id)), 1.0);
}

// A stable false colour per id, black for 0: the bytes of a hash of the id (C. Wellons'
// lowbias32), each raised to 64..255. scene/ids.c (em_id_colour) has the same one.
vec3 id_colour(uint id)
{
    if (id == 0u)
        return vec3(0.0);
    uint h = id;
    h ^= h >> 16;
    h *= 0x7feb352du;
    h ^= h >> 15;
    h *= 0x846ca68bu;
    h ^= h >> 16;
    return vec3(uvec3(64u) + (uvec3(h, h >> 8, h >> 16) & 255u) * 3u / 4u) / 255.0;
}

// Optical-flow colours: hue the direction, saturation the length (u_motion_range full).
vec3 motion_colour(vec2 motion)
{
    float hue = atan(-motion.y, motion.x) / 6.2831853 + 0.5;
    float saturation = clamp(length(motion) / u_motion_range, 0.0, 1.0);
    vec3 rgb = clamp(abs(mod(hue * 6.0 + vec3(0.0, 4.0, 2.0), 6.0) - 3.0) - 1.0, 0.0, 1.0);
    return mix(vec3(1.0), rgb, saturation);
}

vec3 visualised(vec3 raw, bool covered)
{
    if (em_aov == EM_AOV_POSITION)
        return covered ? clamp((raw - (u_bounds.xyz - u_bounds.w)) / (2.0 * u_bounds.w), 0.0, 1.0) : vec3(0.0);
    if (em_aov == EM_AOV_NORMAL)
        return covered ? raw * 0.5 + 0.5 : vec3(0.0);
    if (em_aov == EM_AOV_ALBEDO || em_aov == EM_AOV_EMISSION)
        return u_srgb ? em_linear_to_srgb(raw) : clamp(raw, 0.0, 1.0);
    if (em_aov == EM_AOV_SHININESS)
        return clamp(raw / u_shininess_range, 0.0, 1.0);
    if (em_aov == EM_AOV_DEPTH)
        return clamp((raw - u_depth_range.x) / (u_depth_range.y - u_depth_range.x), 0.0, 1.0);
    if (em_aov == EM_AOV_INSTANCE || em_aov == EM_AOV_MESH || em_aov == EM_AOV_MATERIAL)
        return id_colour(uint(raw.x + 0.5));
    if (em_aov == EM_AOV_MOTION)
        return covered ? motion_colour(raw.xy) : vec3(0.0);
    return clamp(raw, 0.0, 1.0);
}

void main()
{
    bool covered;
    vec4 raw;
    if (u_ssaa <= 1) {
        EmGeometry g = em_gbuffer_geometry(gbuffer_pixel());
        covered = g.covered;
        raw = raw_value(g);
    } else {
        ivec2 origin = ivec2(gl_FragCoord.xy) * u_ssaa;
        // (N/2, N/2) counted from the top left, as images are; GL's rows go up
        g_sample = origin + ivec2(u_ssaa / 2, u_ssaa - 1 - u_ssaa / 2);
        EmGeometry g = em_gbuffer_geometry(g_sample);
        covered = g.covered;
        raw = raw_value(g);
        if (averaged()) {
            raw = vec4(0.0);
            for (int y = 0; y < u_ssaa; y++)
                for (int x = 0; x < u_ssaa; x++) {
                    g_sample = origin + ivec2(x, y);
                    raw += raw_value(em_gbuffer_geometry(g_sample));
                }
            raw /= float(u_ssaa * u_ssaa);
        }
    }
    out_value = u_visualise ? vec4(visualised(raw.rgb, covered), 1.0) : raw;
}
