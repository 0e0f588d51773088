// forward.frag: the forward mode: material and lighting in one pass, no G-buffer and so
// no SSAO (only the material's occlusion map), as the original's forward path.
layout(location = 0) out vec4 out_color;

void main()
{
    Surface s = em_surface();
    // 1 / clip w, positive at every fragment drawn, and a condition the compiler cannot
    // decide (em_read_once)
    bool alive = gl_FragCoord.w > 0.0;
    vec3 lit = em_shade(s.position, s.normal, s.albedo, s.specular, s.shininess, s.occlusion,
                        alive);
    out_color = vec4(lit + s.emission, 1.0);
}
