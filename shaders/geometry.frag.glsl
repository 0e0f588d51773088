// geometry.frag: fills the G-buffer (its layout: gbuffer.glsl). A view depth of 0 (the
// clear value) marks background, which the later passes test. The id and motion targets
// are attached only when a frame writes them (pipeline.c), with the EM_GEOMETRY_IDS
// variant of this program (programs.c).
#ifdef EM_GEOMETRY_IDS
in vec4 v_clip_now;
in vec4 v_clip_next;
#endif

layout(location = 0) out vec2 g_depth_shininess;    // gbuffer.glsl
layout(location = 1) out vec2 g_normal;             // gbuffer.glsl: octahedral
layout(location = 2) out vec4 g_albedo_specular;    // gbuffer.glsl
#ifdef EM_GEOMETRY_IDS
layout(location = 3) out uvec4 g_ids;               // instance, mesh, material (from 1)
layout(location = 4) out vec2 g_motion;             // to the next frame, pixels, +Y down

uniform uvec3 u_ids;
uniform vec2 u_frame_size; // pixels
#endif
layout(location = 5) out vec4 g_emission_occlusion; // emission (unlit), material AO

void main()
{
    Surface surface = em_surface();
    g_depth_shininess = vec2(em_fragment_view_depth(), surface.shininess);
    g_normal = em_gbuffer_encode_normal(surface.normal);
    g_albedo_specular = em_gbuffer_encode_albedo_specular(surface.albedo, surface.specular);
#ifdef EM_GEOMETRY_IDS
    g_ids = uvec4(u_ids, 0u);
    // NDC y grows up, image rows down: the flow convention has +Y down
    vec2 now = v_clip_now.xy / v_clip_now.w, next = v_clip_next.xy / v_clip_next.w;
    g_motion = (next - now) * 0.5 * vec2(u_frame_size.x, -u_frame_size.y);
#endif
    g_emission_occlusion = vec4(surface.emission, surface.occlusion);
}
