// buffer.frag: one G-buffer quantity as an image: raw values for EXR AOVs, or the
// documented 0..1 visualisation (with the file's transfer for colours) for PNG AOVs and
// the --mode views. Buffer codes match em_aov in renderer/aov.h.
in vec2 v_uv;
layout(location = 0) out vec4 out_value;

layout(binding = EM_UNIT_POSITION) uniform sampler2D g_position;
layout(binding = EM_UNIT_NORMAL) uniform sampler2D g_normal_shininess;
layout(binding = EM_UNIT_ALBEDO) uniform sampler2D g_albedo_specular;
layout(binding = EM_UNIT_AO) uniform sampler2D u_occlusion;
layout(binding = EM_UNIT_AO_RAW) uniform sampler2D u_occlusion_raw;
layout(binding = EM_UNIT_EMISSION) uniform sampler2D g_emission_occlusion;

uniform int u_buffer;
uniform bool u_visualise;
uniform bool u_srgb;
uniform mat4 u_view;
uniform vec4 u_bounds;      // scene bounding sphere: centre, radius
uniform vec2 u_depth_range; // shown as 0..1
uniform float u_far;        // raw depth of background pixels
uniform float u_shininess_range;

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

bool averaged()
{
    return u_buffer == 2 || u_buffer == 3 || u_buffer == 4 || u_buffer == 6 || u_buffer == 7 ||
           u_buffer == 8;
}

vec4 raw_value(vec4 world)
{
    bool covered = world.w != 0.0;
    if (u_buffer == 0)
        return vec4(world.xyz, 1.0);
    if (u_buffer == 1)
        return vec4(at(g_normal_shininess).xyz, 1.0);
    if (u_buffer == 2)
        return vec4(at(g_albedo_specular).rgb, 1.0);
    if (u_buffer == 3)
        return vec4(vec3(at(g_albedo_specular).a), 1.0);
    if (u_buffer == 4)
        return vec4(vec3(at(g_normal_shininess).w), 1.0);
    if (u_buffer == 5)
        return vec4(vec3(covered ? -(u_view * vec4(world.xyz, 1.0)).z : u_far), 1.0);
    if (u_buffer == 6)
        return vec4(vec3(at(u_occlusion).r), 1.0);
    if (u_buffer == 7)
        return vec4(vec3(at(u_occlusion_raw).r), 1.0);
    return vec4(at(g_emission_occlusion).rgb, 1.0);
}

vec3 visualised(vec3 raw, bool covered)
{
    if (u_buffer == 0)
        return covered ? clamp((raw - (u_bounds.xyz - u_bounds.w)) / (2.0 * u_bounds.w), 0.0, 1.0) : vec3(0.0);
    if (u_buffer == 1)
        return covered ? raw * 0.5 + 0.5 : vec3(0.0);
    if (u_buffer == 2 || u_buffer == 8)
        return u_srgb ? em_linear_to_srgb(raw) : clamp(raw, 0.0, 1.0);
    if (u_buffer == 4)
        return clamp(raw / u_shininess_range, 0.0, 1.0);
    if (u_buffer == 5)
        return clamp((raw - u_depth_range.x) / (u_depth_range.y - u_depth_range.x), 0.0, 1.0);
    return clamp(raw, 0.0, 1.0);
}

void main()
{
    vec4 world, raw;
    if (u_ssaa <= 1) {
        world = texture(g_position, v_uv);
        raw = raw_value(world);
    } else {
        ivec2 origin = ivec2(gl_FragCoord.xy) * u_ssaa;
        // (N/2, N/2) counted from the top left, as images are; GL's rows go up
        g_sample = origin + ivec2(u_ssaa / 2, u_ssaa - 1 - u_ssaa / 2);
        world = texelFetch(g_position, g_sample, 0);
        raw = raw_value(world);
        if (averaged()) {
            raw = vec4(0.0);
            for (int y = 0; y < u_ssaa; y++)
                for (int x = 0; x < u_ssaa; x++) {
                    g_sample = origin + ivec2(x, y);
                    raw += raw_value(texelFetch(g_position, g_sample, 0));
                }
            raw /= float(u_ssaa * u_ssaa);
        }
    }
    out_value = u_visualise ? vec4(visualised(raw.rgb, world.w != 0.0), 1.0) : raw;
}
