/* camera: model, view and projection matrices, and the view frustum used for culling.
 * All matrices are column-major cglm mat4s, as GL takes them. */
#ifndef EM_CAMERA_H
#define EM_CAMERA_H

#include <cglm/cglm.h>
#include <stdbool.h>

#include "emerald.h"


typedef struct {
    vec3 position;
    vec3 target;
    float fov_y_degrees;
    float near_plane, far_plane;
    float aspect; /* width / height */
} em_camera_params;

typedef struct {
    mat4 view;
    mat4 projection;
    mat4 view_projection;
    vec4 frustum_planes[6]; /* normalised, inside where dot(plane, (p,1)) >= 0 */
    vec3 position;
    vec3 target;
} em_camera;

/* T(position) * Rx(-rx) * Ry(-ry) * Rz(rz) * S(scale): the original's convention. */
void em_model_matrix(const float rotation[3], const float position[3], float scale, mat4 out);

/* Builds view (up +Y), projection and frustum. A target equal to the position, or a view
 * direction parallel to +Y, still gives a finite matrix. */
void em_camera_build(const em_camera_params *params, em_camera *camera);

/* True when a sphere (world space) touches the frustum. */
bool em_frustum_sphere_visible(const em_camera *camera, const float center[3], float radius);

/* Transforms a model-space bounding sphere by a model matrix (the radius grows by the
 * largest axis scale). */
void em_transform_sphere(mat4 model, const float center[3], float radius, float out_center[3],
                         float *out_radius);

#endif
