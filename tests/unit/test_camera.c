/* Math: the original's model-matrix sign conventions and the view frustum. */
#include <cglm/cglm.h>

#include "camera.h"
#include "tap.h"

static void apply(mat4 m, float x, float y, float z, float out[3])
{
    vec4 p = {x, y, z, 1}, r;
    glm_mat4_mulv(m, p, r);
    out[0] = r[0];
    out[1] = r[1];
    out[2] = r[2];
}

static void test_model_matrix(void)
{
    float q = (float)GLM_PI_2, out[3];
    mat4 m;
    /* Rx(-rx): +rx = pi/2 turns +Y to -Z (a right-handed +pi/2 would give +Z) */
    em_model_matrix((float[]){q, 0, 0}, (float[]){0, 0, 0}, 1, m);
    apply(m, 0, 1, 0, out);
    TAP_NEAR(out[2], -1, 1e-6, "rx = +pi/2 maps +Y to -Z (x is negated)");
    /* Ry(-ry): +ry = pi/2 turns +X to +Z */
    em_model_matrix((float[]){0, q, 0}, (float[]){0, 0, 0}, 1, m);
    apply(m, 1, 0, 0, out);
    TAP_NEAR(out[2], 1, 1e-6, "ry = +pi/2 maps +X to +Z (y is negated)");
    /* Rz(rz): +rz = pi/2 turns +X to +Y */
    em_model_matrix((float[]){0, 0, q}, (float[]){0, 0, 0}, 1, m);
    apply(m, 1, 0, 0, out);
    TAP_NEAR(out[1], 1, 1e-6, "rz = +pi/2 maps +X to +Y (z is not negated)");
    /* order: Rx applied last: Rx(-rx) * Ry(-ry) * Rz(rz) on +X with rz = ry = rx = pi/2:
     * Rz: +X -> +Y; Ry(-pi/2) leaves +Y; Rx(-pi/2): +Y -> -Z */
    em_model_matrix((float[]){q, q, q}, (float[]){0, 0, 0}, 1, m);
    apply(m, 1, 0, 0, out);
    TAP_NEAR(out[2], -1, 1e-6, "rotation order is Rx * Ry * Rz (Rz applied first)");
    /* T * R * S: scale before translation */
    em_model_matrix((float[]){0, 0, 0}, (float[]){5, 6, 7}, 2, m);
    apply(m, 1, 1, 1, out);
    TAP_OK(fabsf(out[0] - 7) < 1e-6 && fabsf(out[1] - 8) < 1e-6 && fabsf(out[2] - 9) < 1e-6,
           "T * S: (1,1,1) scaled by 2 then moved by (5,6,7) is (7,8,9)");
}

static void test_frustum(void)
{
    em_camera_params params = {{0, 0, 10}, {0, 0, 0}, 60.0f, 0.1f, 100.0f, 16.0f / 9.0f};
    em_camera camera;
    em_camera_build(&params, &camera);
    TAP_OK(em_frustum_sphere_visible(&camera, (float[]){0, 0, 0}, 0.5f), "a sphere ahead is visible");
    TAP_OK(!em_frustum_sphere_visible(&camera, (float[]){0, 0, 20}, 1.0f), "a sphere behind is culled");
    TAP_OK(!em_frustum_sphere_visible(&camera, (float[]){0, 0, -200}, 1.0f), "a sphere past far is culled");
    TAP_OK(!em_frustum_sphere_visible(&camera, (float[]){50, 0, 0}, 1.0f), "a sphere far right is culled");
    TAP_OK(!em_frustum_sphere_visible(&camera, (float[]){0, 0, 9.99f}, 0.05f),
           "a sphere between eye and near plane is culled");
    /* vertical half-angle 30 degrees: at distance 10 the edge is at y = 5.77 */
    TAP_OK(em_frustum_sphere_visible(&camera, (float[]){0, 6.5f, 0}, 1.0f),
           "a sphere straddling the top plane is visible");
    TAP_OK(!em_frustum_sphere_visible(&camera, (float[]){0, 7.5f, 0}, 1.0f),
           "a sphere just above the top plane is culled");
    TAP_OK(em_frustum_sphere_visible(&camera, (float[]){0, 0, 10}, 0.5f),
           "a sphere around the eye is visible");
}

static void test_projection(void)
{
    em_camera_params params = {{0, 0, 10}, {0, 0, 0}, EM_DEFAULT_FOV_DEGREES, 0.1f, 1000.0f, 1.0f};
    em_camera camera;
    em_camera_build(&params, &camera);
    float half = tanf(glm_rad(EM_DEFAULT_FOV_DEGREES) / 2) * 10;
    vec4 top = {0, half, 0, 1}, clip;
    glm_mat4_mulv(camera.view_projection, top, clip);
    TAP_NEAR(clip[1] / clip[3], 1.0, 1e-5, "the default fov of 58.31 degrees is the vertical one");
    /* a camera looking straight down still has a finite view matrix */
    em_camera_params down = {{0, 10, 0}, {0, 0, 0}, 60, 0.1f, 100, 1};
    em_camera_build(&down, &camera);
    int finite = 1;
    for (int c = 0; c < 4; c++)
        for (int r = 0; r < 4; r++)
            finite &= isfinite(camera.view[c][r]);
    TAP_OK(finite, "looking straight down gives a finite view matrix");
}

static void test_sphere_transform(void)
{
    mat4 m;
    em_model_matrix((float[]){0.3f, 0.2f, 0.1f}, (float[]){1, 2, 3}, 2.5f, m);
    float center[3], radius;
    em_transform_sphere(m, (float[]){0, 0, 0}, 1.0f, center, &radius);
    TAP_NEAR(radius, 2.5, 1e-5, "the bounding radius grows with the scale");
    TAP_NEAR(center[0] + center[1] + center[2], 6, 1e-5, "the centre moves with the translation");
}

int main(void)
{
    test_model_matrix();
    test_frustum();
    test_projection();
    test_sphere_transform();
    return tap_done();
}
