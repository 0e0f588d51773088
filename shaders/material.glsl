// material.glsl: a surface's material by the original engine's rules, shared by the
// geometry pass (deferred) and the forward pass. Needs the varyings of geometry.vert.
in vec3 v_world_position;
in vec3 v_normal;
in vec3 v_tangent;
in float v_handedness;
in vec2 v_uv;

// Which maps the material has and what cuts it away are not uniforms: each program is
// built once per set of them (EM_MATERIAL_MAPS, EM_MAP_* bits; gpu/programs.c). llvmpipe
// runs both sides of a branch on a uniform and samples in both, so each map a material
// lacks cost every pixel its fetch (the demo's geometry pass 23.9 -> 13.6 ms, sponza.txt's
// 156 -> 139); here the compiler drops them.
const bool em_has_diffuse_map = (EM_MATERIAL_MAPS & EM_MAP_DIFFUSE) != 0;
const bool em_has_specular_map = (EM_MATERIAL_MAPS & EM_MAP_SPECULAR) != 0;
const bool em_has_normal_map = (EM_MATERIAL_MAPS & EM_MAP_NORMAL) != 0;
const bool em_has_emissive_map = (EM_MATERIAL_MAPS & EM_MAP_EMISSIVE) != 0;
const bool em_has_occlusion_map = (EM_MATERIAL_MAPS & EM_MAP_OCCLUSION) != 0;
const bool em_has_metallic_roughness_map = (EM_MATERIAL_MAPS & EM_MAP_METALLIC_ROUGHNESS) != 0;
// the normal map's texture holds the metallic-roughness map's G, B in its B, A
// (gpu_scene.c, pair_maps): one fetch for both
const bool em_metallic_roughness_in_normal_map =
    (EM_MATERIAL_MAPS & EM_MAP_PACKED_METALLIC_ROUGHNESS) != 0;
const bool em_alpha_from_opacity_map = (EM_MATERIAL_MAPS & EM_MAP_OPACITY) != 0;
const bool em_alpha_from_base_color = (EM_MATERIAL_MAPS & EM_MAP_BASE_ALPHA) != 0;
// The same for what else a material is: metallic-roughness (glTF: its base colour factor
// tints its texture, its Phong terms come from metallic and roughness) or not, emitting
// or not. As uniforms, their branches cost the demo's geometry pass 27.8 against 22.8 ms
// (bench/README.md).
const bool em_metallic_model = (EM_MATERIAL_MAPS & EM_MAP_METALLIC_MODEL) != 0;
const bool em_emits = (EM_MATERIAL_MAPS & EM_MAP_EMISSION) != 0;

uniform sampler2D u_diffuse_map;
uniform sampler2D u_specular_map;
uniform sampler2D u_normal_map;
uniform vec3 u_diffuse_color; // a metallic-roughness material's tints its diffuse map
uniform float u_shininess;

// The file's fields beyond the original's (man/emerald.1, MATERIALS).
uniform sampler2D u_emissive_map;
uniform sampler2D u_occlusion_map;
uniform sampler2D u_metallic_roughness_map;
uniform sampler2D u_opacity_map;
uniform float u_specular_intensity; // Ks
uniform vec3 u_emissive_color;
uniform float u_metallic;
uniform float u_roughness;
uniform bool u_opacity_has_alpha;   // the opacity map's alpha cuts, else its red
uniform float u_opacity;            // base colour alpha factor
uniform float u_alpha_cutoff;

struct Surface {
    vec3 position;
    vec3 normal;
    vec3 albedo;
    float specular;
    float shininess;
    vec3 emission;   // added unlit
    float occlusion; // the material's, multiplied into SSAO
};

// Interpolated tangents can cancel out; never let that become a NaN normal. normal_texel:
// the normal map's (x and y only: normal maps are stored as RG8, gpu_scene.c, or in the
// R, G of a texture shared with the metallic-roughness map).
vec3 em_mapped_normal(vec3 normal, vec4 normal_texel)
{
    if (!em_has_normal_map)
        return normal;
    vec3 tangent = v_tangent - dot(v_tangent, normal) * normal; // Gram-Schmidt
    if (dot(tangent, tangent) < 1e-12)
        return normal;
    tangent = normalize(tangent);
    // w = -1 where the texture is mirrored (glTF TANGENT.w, Assimp's bitangent)
    vec3 bitangent = (v_handedness < 0.0 ? -1.0 : 1.0) * cross(normal, tangent);
    // z >= 0 rebuilt as the unit vector's, as engines reading BC5 normal maps do
    vec2 xy = normal_texel.rg * 2.0 - 1.0;
    vec3 texel = vec3(xy, sqrt(max(1.0 - dot(xy, xy), 0.0)));
    vec3 mapped = mat3(tangent, bitangent, normal) * texel;
    return dot(mapped, mapped) > 1e-12 ? normalize(mapped) : normal;
}

// The view depth of the surface a mesh's fragment is drawn for, which the geometry pass
// writes into the view depth target (gbuffer.glsl): its distance along the camera's
// forward axis, the clip w of the perspective projection, whose inverse the rasteriser
// interpolates anyway. Against the interpolated world position's distance (the same up to rounding:
// a relative 1e-7), the geometry pass has 3 of its 12 varyings fewer, which llvmpipe
// sets up per triangle and interpolates per pixel: side by side at 1280x720 the demo's
// geometry pass 11.9 -> 10.7 ms, bench/sponza.txt's 82.0 -> 72.6 (bench/README.md).
float em_fragment_view_depth()
{
    return 1.0 / gl_FragCoord.w;
}

// Alpha cut-outs: there is no sorted transparency, so BLEND is a mask at 0.5 too.
void em_alpha_test(vec4 diffuse)
{
    float alpha = 1.0;
    if (em_alpha_from_opacity_map) {
        vec4 texel = texture(u_opacity_map, v_uv);
        alpha = u_opacity_has_alpha ? texel.a : texel.r;
    } else if (em_alpha_from_base_color) {
        alpha = diffuse.a * u_opacity;
    }
    // a program without an alpha test has no discard: llvmpipe then writes depth early
    if ((em_alpha_from_opacity_map || em_alpha_from_base_color) && alpha < u_alpha_cutoff)
        discard;
}

// glTF metallic-roughness to the Phong terms: shininess = 2 / a^2 - 2 with a = roughness^2
// (the Blinn-Phong exponent whose lobe matches a Beckmann/GGX lobe of that width), and
// the specular intensity is the luminance of F0 = mix(0.04, base colour, metallic).
void em_metallic_roughness(vec3 base, vec4 normal_texel, inout float specular,
                           inout float shininess)
{
    float metallic = u_metallic, roughness = u_roughness;
    if (em_has_metallic_roughness_map) {
        vec2 roughness_metallic = em_metallic_roughness_in_normal_map
                                      ? normal_texel.ba
                                      : texture(u_metallic_roughness_map, v_uv).gb;
        roughness *= roughness_metallic.x;
        metallic *= roughness_metallic.y;
    }
    float a = max(roughness * roughness, 0.03);
    shininess = clamp(2.0 / (a * a) - 2.0, 1.0, 2048.0);
    vec3 f0 = mix(vec3(0.04), base, metallic);
    specular = dot(f0, vec3(0.2126, 0.7152, 0.0722));
}

Surface em_surface()
{
    vec3 normal = dot(v_normal, v_normal) > 1e-12 ? normalize(v_normal) : vec3(0.0, 1.0, 0.0);
    vec4 diffuse = em_has_diffuse_map ? texture(u_diffuse_map, v_uv) : vec4(u_diffuse_color, 1.0);
    if (em_has_diffuse_map && em_metallic_model)
        diffuse.rgb *= u_diffuse_color;
    em_alpha_test(diffuse);
    vec4 normal_texel = em_has_normal_map ? texture(u_normal_map, v_uv) : vec4(0.0);
    // The original's rule: specular intensity is the specular map's red channel, or the
    // diffuse colour's (as stored, i.e. sRGB-encoded) red channel when there is none;
    // scaled by the file's Ks, which the original ignored.
    float specular = u_specular_intensity *
                     (em_has_specular_map ? texture(u_specular_map, v_uv).r
                                         : em_linear_to_srgb(diffuse.r));
    float shininess = u_shininess;
    if (em_metallic_model)
        em_metallic_roughness(diffuse.rgb, normal_texel, specular, shininess);
    vec3 emission = em_emits ? u_emissive_color : vec3(0.0);
    if (em_has_emissive_map) // only with em_emits (programs.c)
        emission *= texture(u_emissive_map, v_uv).rgb;
    float occlusion = em_has_occlusion_map ? texture(u_occlusion_map, v_uv).r : 1.0;
    return Surface(v_world_position, em_mapped_normal(normal, normal_texel), diffuse.rgb,
                   specular, shininess, emission, occlusion);
}
