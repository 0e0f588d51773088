// floor.frag: the benchmark's floor: one trivial full-screen pass writing constants into
// the G-buffer targets (and depth), the least a frame of this size can cost.
layout(location = 0) out vec4 g_position;
layout(location = 1) out vec4 g_normal_shininess;
layout(location = 2) out vec4 g_albedo_specular;

void main()
{
    g_position = vec4(0.0, 0.0, 0.0, 1.0);
    g_normal_shininess = vec4(0.0, 1.0, 0.0, 10.0);
    g_albedo_specular = vec4(0.5, 0.5, 0.5, 0.5);
    gl_FragDepth = 0.5;
}
