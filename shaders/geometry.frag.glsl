// geometry.frag: fills the G-buffer. Position w = 1 marks covered pixels (the clear
// value 0 marks background), which the later passes test.
layout(location = 0) out vec4 g_position;           // world xyz, coverage
layout(location = 1) out vec4 g_normal_shininess;   // world normal, shininess
layout(location = 2) out vec4 g_albedo_specular;    // sRGB-stored albedo, specular
layout(location = 3) out vec4 g_emission_occlusion; // emission (unlit), material AO

void main()
{
    Surface surface = em_surface();
    g_position = vec4(surface.position, 1.0);
    g_normal_shininess = vec4(surface.normal, surface.shininess);
    g_albedo_specular = vec4(surface.albedo, surface.specular);
    g_emission_occlusion = vec4(surface.emission, surface.occlusion);
}
