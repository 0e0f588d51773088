// material.glsl: a surface's material by the original engine's rules, shared by the
// geometry pass (deferred) and the forward pass. Needs the varyings of geometry.vert.
in vec3 v_world_position;
in vec3 v_normal;
in vec3 v_tangent;
in float v_handedness;
in vec2 v_uv;

uniform sampler2D u_diffuse_map;
uniform sampler2D u_specular_map;
uniform sampler2D u_normal_map;
uniform bool u_has_diffuse_map;
uniform bool u_has_specular_map;
uniform bool u_has_normal_map;
uniform vec3 u_diffuse_color;
uniform float u_shininess;

struct Surface {
    vec3 position;
    vec3 normal;
    vec3 albedo;
    float specular;
    float shininess;
};

// Interpolated tangents can cancel out; never let that become a NaN normal.
vec3 em_mapped_normal(vec3 normal)
{
    if (!u_has_normal_map)
        return normal;
    vec3 tangent = v_tangent - dot(v_tangent, normal) * normal; // Gram-Schmidt
    if (dot(tangent, tangent) < 1e-12)
        return normal;
    tangent = normalize(tangent);
    // w = -1 where the texture is mirrored (glTF TANGENT.w, Assimp's bitangent)
    vec3 bitangent = (v_handedness < 0.0 ? -1.0 : 1.0) * cross(normal, tangent);
    vec3 texel = texture(u_normal_map, v_uv).rgb * 2.0 - 1.0;
    vec3 mapped = mat3(tangent, bitangent, normal) * texel;
    return dot(mapped, mapped) > 1e-12 ? normalize(mapped) : normal;
}

Surface em_surface()
{
    vec3 normal = dot(v_normal, v_normal) > 1e-12 ? normalize(v_normal) : vec3(0.0, 1.0, 0.0);
    vec4 diffuse = u_has_diffuse_map ? texture(u_diffuse_map, v_uv) : vec4(u_diffuse_color, 1.0);
    // The original's rule: specular intensity is the specular map's red channel, or the
    // diffuse colour's (as stored, i.e. sRGB-encoded) red channel when there is none.
    float specular = u_has_specular_map ? texture(u_specular_map, v_uv).r
                                        : em_linear_to_srgb(diffuse.r);
    return Surface(v_world_position, em_mapped_normal(normal), diffuse.rgb, specular,
                   u_shininess);
}
