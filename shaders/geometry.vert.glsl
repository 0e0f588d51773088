// geometry.vert: transforms a mesh into the G-buffer pass; world-space position and a
// world-space tangent frame for normal mapping (tangent.w: the frame's handedness); with
// EM_GEOMETRY_IDS (programs.c) the clip positions of this frame and of the next (the next
// frame's model matrix and view-projection) for motion vectors.
layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec2 in_uv;
layout(location = 3) in vec4 in_tangent;

uniform mat4 u_model;
uniform mat3 u_normal_matrix; // inverse transpose of the model matrix's 3x3
uniform mat4 u_view_projection;
uniform mat4 u_next_model;
uniform mat4 u_next_view_projection;

out vec3 v_world_position;
out vec3 v_normal;
out vec3 v_tangent;
out float v_handedness;
out vec2 v_uv;
#ifdef EM_GEOMETRY_IDS
out vec4 v_clip_now;
out vec4 v_clip_next;
#endif

void main()
{
    vec4 world = u_model * vec4(in_position, 1.0);
    v_world_position = world.xyz;
    v_normal = u_normal_matrix * in_normal;
    v_tangent = mat3(u_model) * in_tangent.xyz;
    v_handedness = in_tangent.w;
    v_uv = in_uv;
    gl_Position = u_view_projection * world;
#ifdef EM_GEOMETRY_IDS
    v_clip_now = gl_Position;
    v_clip_next = u_next_view_projection * (u_next_model * vec4(in_position, 1.0));
#endif
}
