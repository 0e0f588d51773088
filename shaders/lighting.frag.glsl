// lighting.frag: the deferred lighting pass. Phong (reflection vector) point lights with
// the original's attenuation, ambient and SSAO terms, in linear HDR.
in vec2 v_uv;
layout(location = 0) out vec4 out_color;

layout(binding = EM_UNIT_POSITION) uniform sampler2D g_position;
layout(binding = EM_UNIT_NORMAL) uniform sampler2D g_normal_shininess;
layout(binding = EM_UNIT_ALBEDO) uniform sampler2D g_albedo_specular;
layout(binding = EM_UNIT_AO) uniform sampler2D u_occlusion;

struct Light {
    vec4 position;
    vec4 color;
};
layout(std430, binding = EM_LIGHT_BUFFER_BINDING) readonly buffer LightBuffer {
    Light lights[];
};

uniform int u_light_count;
uniform vec3 u_camera_position;
uniform vec3 u_attenuation; // constant, linear, quadratic
uniform float u_ambient;
uniform vec3 u_background;

void main()
{
    vec4 world = texture(g_position, v_uv);
    if (world.w == 0.0) {
        out_color = vec4(u_background, 1.0);
        return;
    }
    vec4 normal_shininess = texture(g_normal_shininess, v_uv);
    vec4 albedo_specular = texture(g_albedo_specular, v_uv);
    vec3 position = world.xyz;
    vec3 normal = normal_shininess.xyz;
    float shininess = normal_shininess.w;
    vec3 albedo = albedo_specular.rgb;
    float specular = albedo_specular.a;
    float occlusion = texture(u_occlusion, v_uv).r;
    vec3 view_direction = normalize(u_camera_position - position);

    vec3 color = u_ambient * occlusion * albedo;
    for (int i = 0; i < u_light_count; i++) {
        vec3 to_light = lights[i].position.xyz - position;
        float distance = length(to_light);
        vec3 light_direction = to_light / max(distance, 1e-6);
        float attenuation = 1.0 / (u_attenuation.x + u_attenuation.y * distance +
                                   u_attenuation.z * distance * distance);
        vec3 light = lights[i].color.rgb;
        float diffuse = max(dot(normal, light_direction), 0.0);
        vec3 reflected = reflect(-light_direction, normal);
        float highlight = specular * pow(max(dot(view_direction, reflected), 0.0), shininess);
        color += attenuation * (occlusion * diffuse + highlight) * light * albedo;
    }
    out_color = vec4(color, 1.0);
}
