// lighting.frag: the deferred lighting pass over the G-buffer. Alpha is coverage: 0 where
// no geometry was drawn (background), 1 elsewhere.
in vec2 v_uv;
layout(location = 0) out vec4 out_color;

layout(binding = EM_UNIT_POSITION) uniform sampler2D g_position;
layout(binding = EM_UNIT_NORMAL) uniform sampler2D g_normal_shininess;
layout(binding = EM_UNIT_ALBEDO) uniform sampler2D g_albedo_specular;
layout(binding = EM_UNIT_AO) uniform sampler2D u_occlusion;

uniform vec3 u_background;

void main()
{
    vec4 world = texture(g_position, v_uv);
    if (world.w == 0.0) {
        out_color = vec4(u_background, 0.0);
        return;
    }
    vec4 normal_shininess = texture(g_normal_shininess, v_uv);
    vec4 albedo_specular = texture(g_albedo_specular, v_uv);
    float occlusion = texture(u_occlusion, v_uv).r;
    vec3 color = em_shade(world.xyz, normal_shininess.xyz, albedo_specular.rgb,
                          albedo_specular.a, normal_shininess.w, occlusion);
    out_color = vec4(color, 1.0);
}
