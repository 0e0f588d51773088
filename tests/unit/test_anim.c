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
    return (em_path){.points = square_points, .point_count = 5, .period = 50.0f, .line = 1};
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

/* Points evenly spaced on a circle: every knot interval is the same, so centripetal and
 * chordal Catmull-Rom are the uniform curve. */
static void test_parameterisations_agree(void)
{
    float circle[8][3];
    for (int i = 0; i < 8; i++) {
        circle[i][0] = 5 * cosf((float)i * 0.785398163f);
        circle[i][1] = 2;
        circle[i][2] = 5 * sinf((float)i * 0.785398163f);
    }
    em_path uniform = {.points = circle, .point_count = 8, .period = 16, .line = 1};
    em_path centripetal = uniform, chordal = uniform;
    centripetal.alpha = 0.5f;
    chordal.alpha = 1.0f;
    double worst = 0;
    for (int i = 0; i <= 160; i++) {
        float a[3], b[3], c[3];
        em_path_evaluate(&uniform, i * 0.1, a);
        em_path_evaluate(&centripetal, i * 0.1, b);
        em_path_evaluate(&chordal, i * 0.1, c);
        worst = fmax(worst, fmax(distance3(a, b), distance3(a, c)));
    }
    TAP_NEAR(worst, 0, 1e-4, "centripetal and chordal agree with uniform on evenly spaced points");
}

/* Centripetal Catmull-Rom stays within a segment's reach where uniform overshoots: on a
 * path with one very short segment next to long ones, uniform loops out past its points. */
static void test_centripetal_keeps_close(void)
{
    float points[5][3] = {{0, 0, 0}, {10, 0, 0}, {10.2f, 0.2f, 0}, {10.4f, 10, 0}, {0, 10, 0}};
    em_path uniform = {.points = points, .point_count = 5, .period = 5, .line = 1};
    em_path centripetal = uniform;
    centripetal.alpha = 0.5f;
    double overshoot_uniform = 0, overshoot_centripetal = 0;
    for (int i = 0; i <= 100; i++) { /* segment 1 runs from C[2] to C[3]... use segment 0: C[1] -> C[2] */
        float a[3], b[3];
        em_path_evaluate(&uniform, i * 0.01, a);
        em_path_evaluate(&centripetal, i * 0.01, b);
        overshoot_uniform = fmax(overshoot_uniform, fmax(a[0] - 10.2, -a[1]));
        overshoot_centripetal = fmax(overshoot_centripetal, fmax(b[0] - 10.2, -b[1]));
    }
    TAP_OK(overshoot_centripetal < overshoot_uniform,
           "centripetal overshoots a short segment less than uniform (%.3f < %.3f)",
           overshoot_centripetal, overshoot_uniform);
}

/* --constant-speed: equal time steps cover equal lengths, within 1 %. */
static void test_constant_speed(void)
{
    /* a loop of radius 10 with its points at uneven angles: uniform timing speeds up and
     * slows down between them */
    static const float degrees[6] = {0, 20, 50, 120, 200, 300};
    float points[6][3];
    for (int i = 0; i < 6; i++) {
        points[i][0] = 10 * cosf(degrees[i] * 0.0174532925f);
        points[i][1] = 0.5f * (float)(i % 2);
        points[i][2] = 10 * sinf(degrees[i] * 0.0174532925f);
    }
    em_path path = {.points = points, .point_count = 6, .period = 30, .line = 1};
    em_path_options options = {EM_PATH_UNIFORM, true};
    em_error err;
    TAP_OK(em_paths_prepare(&path, 1, &options, &err) == 0 && path.arc_lengths, "the arc-length table is built");
    double shortest = 1e30, longest = 0, uneven_shortest = 1e30, uneven_longest = 0;
    em_path plain = path;
    plain.arc_lengths = NULL;
    for (int i = 0; i < 300; i++) {
        float a[3], b[3], c[3], d[3];
        em_path_evaluate(&path, i * 0.1, a);
        em_path_evaluate(&path, (i + 1) * 0.1, b);
        em_path_evaluate(&plain, i * 0.1, c);
        em_path_evaluate(&plain, (i + 1) * 0.1, d);
        shortest = fmin(shortest, distance3(a, b));
        longest = fmax(longest, distance3(a, b));
        uneven_shortest = fmin(uneven_shortest, distance3(c, d));
        uneven_longest = fmax(uneven_longest, distance3(c, d));
    }
    TAP_OK(longest <= shortest * 1.01, "constant speed: steps from %.4f to %.4f, within 1%%", shortest, longest);
    TAP_OK(uneven_longest > uneven_shortest * 1.5, "without it the same path is uneven (%.4f to %.4f)",
           uneven_shortest, uneven_longest);
    em_paths_release(&path, 1);
}

int main(void)
{
    test_control_points();
    test_wrap();
    test_c1_joins();
    test_camera_guard();
    test_parameterisations_agree();
    test_centripetal_keeps_close();
    test_constant_speed();
    return tap_done();
}
