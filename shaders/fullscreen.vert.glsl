// fullscreen.vert: one triangle that covers the screen, from gl_VertexID alone; with
// EM_CAMERA_VARYINGS it hands the camera block on as flat outputs (gbuffer.glsl).
out vec2 v_uv;
#ifdef EM_CAMERA_VARYINGS
layout(std140, binding = EM_CAMERA_BLOCK_BINDING) uniform EmCamera {
    EmCameraData em_camera_block;
};
flat out EmCameraData em_camera;
#endif

void main()
{
    vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    v_uv = corner;
    gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
#ifdef EM_CAMERA_VARYINGS
    em_camera = em_camera_block;
#endif
}
