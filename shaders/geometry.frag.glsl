// geometry.frag: fills the G-buffer. Position w = 1 marks covered pixels (the clear
// value 0 marks background), which the SSAO and lighting passes test.
in vec3 v_world_position;
in vec3 v_normal;
in vec3 v_tangent;
in vec2 v_uv;

layout(location = 0) out vec4 g_position;           // world xyz, coverage
layout(location = 1) out vec4 g_normal_shininess;   // world normal, shininess
layout(location = 2) out vec4 g_albedo_specular;    // sRGB-stored albedo, specular

uniform sampler2D u_diffuse_map;
uniform sampler2D u_specular_map;
uniform sampler2D u_normal_map;
uniform bool u_has_diffuse_map;
uniform bool u_has_specular_map;
uniform bool u_has_normal_map;
uniform vec3 u_diffuse_color;
uniform float u_shininess;

// Interpolated tangents can cancel out; never let that become a NaN normal.
vec3 mapped_normal(vec3 normal)
{
    if (!u_has_normal_map)
        return normal;
    vec3 tangent = v_tangent - dot(v_tangent, normal) * normal; // Gram-Schmidt
    if (dot(tangent, tangent) < 1e-12)
        return normal;
    tangent = normalize(tangent);
    vec3 bitangent = cross(normal, tangent);
    vec3 texel = texture(u_normal_map, v_uv).rgb * 2.0 - 1.0;
    vec3 mapped = mat3(tangent, bitangent, normal) * texel;
    return dot(mapped, mapped) > 1e-12 ? normalize(mapped) : normal;
}

void main()
{
    vec3 normal = v_normal;
    normal = dot(normal, normal) > 1e-12 ? normalize(normal) : vec3(0.0, 1.0, 0.0);
    normal = mapped_normal(normal);

    vec4 diffuse = u_has_diffuse_map ? texture(u_diffuse_map, v_uv) : vec4(u_diffuse_color, 1.0);
    // The original's rule: specular intensity is the specular map's red channel, or the
    // diffuse map's (as stored, i.e. sRGB-encoded) red channel when there is none.
    float specular = u_has_specular_map ? texture(u_specular_map, v_uv).r
                                        : em_linear_to_srgb(diffuse.r);

    g_position = vec4(v_world_position, 1.0);
    g_normal_shininess = vec4(normal, u_shininess);
    g_albedo_specular = vec4(diffuse.rgb, specular);
}
