// forward.frag: the forward mode: material and lighting in one pass, no G-buffer and so
// no SSAO (only the material's occlusion map), as the original's forward path.
layout(location = 0) out vec4 out_color;

void main()
{
    Surface s = em_surface();
    vec3 lit = em_shade(s.position, s.normal, s.albedo, s.specular, s.shininess, s.occlusion);
    out_color = vec4(lit + s.emission, 1.0);
}
