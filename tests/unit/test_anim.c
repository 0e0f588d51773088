/* Paths: the Catmull-Rom loops pass through their control points, wrap with the period,
 * are C1 at the joins, and the camera's too-close guard. */
#include <math.h>
#include <string.h>

#include "anim.h"
#include "tap.h"

static float square_points[5][3] = {
    {0, 0, 0}, {10, 0, 0}, {10, 0, 10}, {0, 5, 10}, {-3, 2, 4},
};

static em_path make_path(void)
{
    return (em_path){square_points, 5, 50.0f, 1};
}

static double distance3(const float *a, const float *b)
{
    double d = 0;
    for (int i = 0; i < 3; i++)
        d += (a[i] - b[i]) * (double)(a[i] - b[i]);
    return sqrt(d);
}

static void test_control_points(void)
{
    em_path path = make_path();
    double segment = path.period / path.point_count;
    for (int k = 0; k < path.point_count; k++) {
        float at[3];
        em_path_evaluate(&path, k * segment, at);
        /* segment k starts at C[k+1]: t = 0 sits on C[1] */
        const float *expected = square_points[(k + 1) % path.point_count];
        TAP_NEAR(distance3(at, expected), 0, 1e-5, "t = %g lies on control point %d",
                 k * segment, (k + 1) % path.point_count);
    }
}

static void test_wrap(void)
{
    em_path path = make_path();
    float a[3], b[3], c[3];
    em_path_evaluate(&path, 7.3, a);
    em_path_evaluate(&path, 7.3 + 50.0, b);
    em_path_evaluate(&path, 7.3 - 100.0, c);
    TAP_NEAR(distance3(a, b), 0, 1e-4, "t + period gives the same point");
    TAP_NEAR(distance3(a, c), 0, 1e-4, "negative t wraps into the loop");
    float end[3], start[3];
    em_path_evaluate(&path, 50.0 - 1e-6, end);
    em_path_evaluate(&path, 0.0, start);
    TAP_NEAR(distance3(end, start), 0, 1e-3, "the loop closes: t -> period meets t = 0");
}

/* Central difference of the position on each side of a join. */
static void velocity(const em_path *path, double t, double h, int side, double out[3])
{
    float a[3], b[3];
    if (side < 0) {
        em_path_evaluate(path, t - h, a);
        em_path_evaluate(path, t - 2 * h, b);
    } else {
        em_path_evaluate(path, t + 2 * h, a);
        em_path_evaluate(path, t + h, b);
    }
    for (int i = 0; i < 3; i++)
        out[i] = (a[i] - b[i]) / h * (side < 0 ? 1 : 1);
}

static void test_c1_joins(void)
{
    em_path path = make_path();
    double segment = path.period / path.point_count;
    for (int k = 1; k <= path.point_count; k++) {
        double before[3], after[3];
        velocity(&path, k * segment, 1e-3, -1, before);
        velocity(&path, k * segment, 1e-3, +1, after);
        double gap = 0, size = 0;
        for (int i = 0; i < 3; i++) {
            gap += (before[i] - after[i]) * (before[i] - after[i]);
            size += after[i] * after[i];
        }
        TAP_OK(sqrt(gap) <= 0.02 * sqrt(size) + 1e-3,
               "velocity is continuous at join %d (|dv| = %.4f, |v| = %.4f)", k, sqrt(gap),
               sqrt(size));
    }
    /* Catmull-Rom tangent at C[k+1] is (C[k+2] - C[k]) / 2 per unit u */
    double v[3];
    velocity(&path, 0.0, 1e-4, +1, v);
    for (int i = 0; i < 3; i++) {
        double expected = (square_points[2][i] - square_points[0][i]) / 2.0 / segment;
        TAP_NEAR(v[i], expected, 0.01, "tangent at t = 0, axis %d, is (C2 - C0) / 2", i);
    }
}

static void test_camera_guard(void)
{
    em_camera_anim same = {true, 0, 5.0f, 0, 6.0f, 1};
    double move, look;
    em_camera_path_times(&same, 10.0, &move, &look);
    TAP_NEAR(move, 15.0, 1e-9, "camera position time is start + scene time");
    TAP_NEAR(look, 17.0, 1e-9, "same path, times 1.0 apart: look pushed 2.0 ahead");
    em_camera_anim far = {true, 0, 5.0f, 0, 40.0f, 1};
    em_camera_path_times(&far, 10.0, &move, &look);
    TAP_NEAR(look, 50.0, 1e-9, "same path, times far apart: look time kept");
    em_camera_anim other = {true, 0, 5.0f, 1, 5.0f, 1};
    em_camera_path_times(&other, 0.0, &move, &look);
    TAP_NEAR(look, 5.0, 1e-9, "different paths: no guard");
}

int main(void)
{
    test_control_points();
    test_wrap();
    test_c1_joins();
    test_camera_guard();
    return tap_done();
}
