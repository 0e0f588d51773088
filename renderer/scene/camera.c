/* camera: matrix conventions of the original engine and frustum culling. */
#include "camera.h"

#include <math.h>

void em_model_matrix(const float rotation[3], const float position[3], float scale, mat4 out)
{
    mat4 rx, ry, rz;
    glm_rotate_make(rx, -rotation[0], (vec3){1, 0, 0});
    glm_rotate_make(ry, -rotation[1], (vec3){0, 1, 0});
    glm_rotate_make(rz, rotation[2], (vec3){0, 0, 1});
    glm_translate_make(out, (float *)position);
    glm_mat4_mul(out, rx, out);
    glm_mat4_mul(out, ry, out);
    glm_mat4_mul(out, rz, out);
    glm_scale_uni(out, scale);
}

/* Gribb/Hartmann: the planes are sums and differences of the rows of view_projection. */
static void extract_frustum(mat4 m, vec4 planes[6])
{
    for (int i = 0; i < 3; i++) {
        for (int c = 0; c < 4; c++) {
            planes[2 * i][c] = m[c][3] + m[c][i];
            planes[2 * i + 1][c] = m[c][3] - m[c][i];
        }
    }
    for (int p = 0; p < 6; p++) {
        float length = sqrtf(planes[p][0] * planes[p][0] + planes[p][1] * planes[p][1] +
                             planes[p][2] * planes[p][2]);
        if (length > 0)
            glm_vec4_scale(planes[p], 1.0f / length, planes[p]);
    }
}

static void choose_up(const vec3 direction, vec3 up)
{
    glm_vec3_copy((vec3){0, 1, 0}, up);
    vec3 unit;
    glm_vec3_normalize_to((float *)direction, unit);
    if (fabsf(unit[1]) > 0.9999f) /* looking straight up or down: +Y is degenerate */
        glm_vec3_copy((vec3){0, 0, -1}, up);
}

void em_camera_build(const em_camera_params *params, em_camera *camera)
{
    vec3 direction, target, up;
    glm_vec3_sub((float *)params->target, (float *)params->position, direction);
    glm_vec3_copy((float *)params->target, target);
    if (glm_vec3_norm(direction) < 1e-6f) {
        glm_vec3_copy((vec3){0, 0, -1}, direction);
        glm_vec3_add((float *)params->position, direction, target);
    }
    choose_up(direction, up);
    glm_lookat((float *)params->position, target, up, camera->view);
    glm_perspective(glm_rad(params->fov_y_degrees), params->aspect, params->near_plane,
                    params->far_plane, camera->projection);
    glm_mat4_mul(camera->projection, camera->view, camera->view_projection);
    extract_frustum(camera->view_projection, camera->frustum_planes);
    glm_vec3_copy((float *)params->position, camera->position);
    glm_vec3_copy(target, camera->target);
}

bool em_frustum_sphere_visible(const em_camera *camera, const float center[3], float radius)
{
    for (int p = 0; p < 6; p++) {
        const float *plane = camera->frustum_planes[p];
        float distance =
            plane[0] * center[0] + plane[1] * center[1] + plane[2] * center[2] + plane[3];
        if (distance < -radius)
            return false;
    }
    return true;
}

void em_transform_sphere(mat4 model, const float center[3], float radius, float out_center[3],
                         float *out_radius)
{
    vec4 c = {center[0], center[1], center[2], 1.0f};
    vec4 world;
    glm_mat4_mulv(model, c, world);
    float max_scale = 0;
    for (int col = 0; col < 3; col++) {
        float s = sqrtf(model[col][0] * model[col][0] + model[col][1] * model[col][1] +
                        model[col][2] * model[col][2]);
        if (s > max_scale)
            max_scale = s;
    }
    out_center[0] = world[0];
    out_center[1] = world[1];
    out_center[2] = world[2];
    *out_radius = radius * max_scale;
}
