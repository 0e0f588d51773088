// floor.frag: the benchmark's floor: one trivial full-screen pass writing constants into
// the G-buffer targets (and depth), the least a frame of this size can cost.
layout(location = 0) out vec2 g_depth_shininess;
layout(location = 1) out vec2 g_normal;
layout(location = 2) out vec4 g_albedo_specular;

void main()
{
    g_depth_shininess = vec2(1.0, 10.0); // a surface one unit ahead
    g_normal = em_gbuffer_encode_normal(vec3(0.0, 1.0, 0.0));
    g_albedo_specular = em_gbuffer_encode_albedo_specular(vec3(0.5), 0.5);
    gl_FragDepth = 0.5;
}
