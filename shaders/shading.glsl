// shading.glsl: Phong point lights (reflection vector) with the original's attenuation,
// ambient and occlusion terms, in linear HDR. Shared by the deferred lighting pass and
// the forward pass, so both modes shade by the same code.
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

vec3 em_shade(vec3 position, vec3 normal, vec3 albedo, float specular, float shininess,
              float occlusion)
{
    vec3 view_direction = normalize(u_camera_position - position);
    vec3 color = u_ambient * occlusion * albedo;
    for (int i = 0; i < u_light_count; i++) {
        vec3 to_light = lights[i].position.xyz - position;
        float distance = length(to_light);
        vec3 light_direction = to_light / max(distance, 1e-6);
        float attenuation = 1.0 / (u_attenuation.x + u_attenuation.y * distance +
                                   u_attenuation.z * distance * distance);
        float diffuse = max(dot(normal, light_direction), 0.0);
        vec3 reflected = reflect(-light_direction, normal);
        float highlight = specular * pow(max(dot(view_direction, reflected), 0.0), shininess);
        color += attenuation * (occlusion * diffuse + highlight) * lights[i].color.rgb * albedo;
    }
    return color;
}
