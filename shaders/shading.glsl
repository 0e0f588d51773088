// shading.glsl: Phong point lights (reflection vector) with the original's attenuation,
// ambient and occlusion terms, in linear HDR. Shared by the tiled lighting pass and the
// forward pass, so both modes shade by the same code. A light is cut off beyond its
// radius of influence (position.w), where it adds less than a quarter of an 8-bit step.
struct Light {
    vec4 position; // xyz, radius
    vec4 color;
};
layout(std430, binding = EM_LIGHT_BUFFER_BINDING) readonly buffer LightBuffer {
    Light lights[];
};

uniform int u_light_count;
uniform vec3 u_camera_position;
uniform vec3 u_attenuation; // constant, linear, quadratic
uniform float u_ambient;

vec3 em_shade_light(int i, vec3 position, vec3 normal, vec3 view_direction, vec3 albedo,
                    float specular, float shininess, float occlusion)
{
    vec3 to_light = lights[i].position.xyz - position;
    float distance = length(to_light);
    if (distance > lights[i].position.w)
        return vec3(0.0);
    vec3 light_direction = to_light / max(distance, 1e-6);
    float attenuation = 1.0 / (u_attenuation.x + u_attenuation.y * distance +
                               u_attenuation.z * distance * distance);
    float diffuse = max(dot(normal, light_direction), 0.0);
    vec3 reflected = reflect(-light_direction, normal);
    float highlight = specular * pow(max(dot(view_direction, reflected), 0.0), shininess);
    return attenuation * (occlusion * diffuse + highlight) * lights[i].color.rgb * albedo;
}

vec3 em_ambient(vec3 albedo, float occlusion)
{
    return u_ambient * occlusion * albedo;
}

vec3 em_shade(vec3 position, vec3 normal, vec3 albedo, float specular, float shininess,
              float occlusion)
{
    vec3 view_direction = normalize(u_camera_position - position);
    vec3 color = em_ambient(albedo, occlusion);
    for (int i = 0; i < u_light_count; i++)
        color += em_shade_light(i, position, normal, view_direction, albedo, specular,
                                shininess, occlusion);
    return color;
}
