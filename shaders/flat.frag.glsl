// flat.frag: one linear colour, no lighting; with EM_LIGHTING_RESOLVES (and tonemap.glsl)
// tone-mapped into the output target, as the lighting pass before it.
layout(location = 0) out vec4 out_color;

uniform vec3 u_color;

void main()
{
#ifdef EM_LIGHTING_RESOLVES
    out_color = em_resolved(u_color);
#else
    out_color = vec4(u_color, 1.0);
#endif
}
