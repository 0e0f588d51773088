// forward.frag: the forward mode: material and lighting in one pass, no G-buffer and so
// no SSAO (occlusion 1), as the original's forward path.
layout(location = 0) out vec4 out_color;

void main()
{
    Surface s = em_surface();
    out_color = vec4(em_shade(s.position, s.normal, s.albedo, s.specular, s.shininess, 1.0), 1.0);
}
