/* anim: Catmull-Rom closed loops: the original's uniform form exactly as SCENE-FORMAT.md
 * defines it, the centripetal and chordal forms, and arc-length timing. */
#include "anim.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Arc-length samples per segment: enough for steps equal to well under 1 %. */
#define ARC_SAMPLES_PER_SEGMENT 256

static double wrap_time(double t, double period)
{
    double wrapped = fmod(t, period);
    if (wrapped < 0)
        wrapped += period;
    /* fmod can return period itself for tiny negative t after the addition */
    return wrapped >= period ? 0.0 : wrapped;
}

/* The original's weights for (P1, P2, P3, P4) at u. */
static void uniform_segment(const float *p[4], double u, float out[3])
{
    double u2 = u * u, u3 = u2 * u;
    double weights[4] = {
        -0.5 * u3 + u2 - 0.5 * u,
        1.5 * u3 - 2.5 * u2 + 1.0,
        -1.5 * u3 + 2.0 * u2 + 0.5 * u,
        0.5 * u3 - 0.5 * u2,
    };
    for (int axis = 0; axis < 3; axis++) {
        double sum = 0;
        for (int j = 0; j < 4; j++)
            sum += weights[j] * p[j][axis];
        out[axis] = (float)sum;
    }
}

static double knot_step(const float *a, const float *b, double alpha)
{
    double d2 = 0;
    for (int i = 0; i < 3; i++)
        d2 += (b[i] - (double)a[i]) * (b[i] - (double)a[i]);
    double step = pow(d2, 0.5 * alpha);
    return step > 1e-9 ? step : 1e-9; /* repeated points: keep the knots distinct */
}

static double lerp_at(double a, double b, double ta, double tb, double t)
{
    return (tb - t) / (tb - ta) * a + (t - ta) / (tb - ta) * b;
}

/* Barry-Goldman pyramid with knots spaced by distance^alpha. */
static void general_segment(const float *p[4], double u, double alpha, float out[3])
{
    double t0 = 0, t1 = t0 + knot_step(p[0], p[1], alpha);
    double t2 = t1 + knot_step(p[1], p[2], alpha), t3 = t2 + knot_step(p[2], p[3], alpha);
    double t = t1 + u * (t2 - t1);
    for (int i = 0; i < 3; i++) {
        double a1 = lerp_at(p[0][i], p[1][i], t0, t1, t);
        double a2 = lerp_at(p[1][i], p[2][i], t1, t2, t);
        double a3 = lerp_at(p[2][i], p[3][i], t2, t3, t);
        double b1 = lerp_at(a1, a2, t0, t2, t);
        double b2 = lerp_at(a2, a3, t1, t3, t);
        out[i] = (float)lerp_at(b1, b2, t1, t2, t);
    }
}

/* Position at curve parameter s in [0, N): segment floor(s), local u = s - floor(s). */
static void evaluate_parameter(const em_path *path, double s, float out[3])
{
    int n = path->point_count;
    int k = (int)floor(s);
    if (k >= n) /* rounding at the very end of the loop */
        k = n - 1;
    if (k < 0)
        k = 0;
    double u = s - k;
    const float *p[4];
    for (int j = 0; j < 4; j++)
        p[j] = path->points[(k + j) % n];
    if (path->alpha == 0.0f)
        uniform_segment(p, u, out);
    else
        general_segment(p, u, path->alpha, out);
}

/* Curve parameter at which the loop has covered `fraction` of its length. */
static double parameter_at_length(const em_path *path, double fraction)
{
    const float *lengths = path->arc_lengths;
    int last = path->arc_samples - 1;
    double target = fraction * lengths[last];
    int low = 0, high = last;
    while (high - low > 1) {
        int middle = (low + high) / 2;
        if (lengths[middle] <= target)
            low = middle;
        else
            high = middle;
    }
    double span = lengths[high] - lengths[low];
    double within = span > 0 ? (target - lengths[low]) / span : 0;
    return (low + within) * path->point_count / (double)last;
}

void em_path_evaluate(const em_path *path, double t, float out[3])
{
    double fraction = wrap_time(t, path->period) / path->period;
    double s = path->arc_lengths ? parameter_at_length(path, fraction)
                                 : fraction * path->point_count;
    evaluate_parameter(path, s, out);
}

static int build_arc_table(em_path *path)
{
    int samples = path->point_count * ARC_SAMPLES_PER_SEGMENT + 1;
    float *lengths = malloc(sizeof *lengths * (size_t)samples);
    if (!lengths)
        return -1;
    float previous[3], here[3];
    double total = 0;
    evaluate_parameter(path, 0.0, previous);
    lengths[0] = 0;
    for (int i = 1; i < samples; i++) {
        evaluate_parameter(path, (double)i * path->point_count / (samples - 1), here);
        double d2 = 0;
        for (int a = 0; a < 3; a++)
            d2 += (here[a] - (double)previous[a]) * (here[a] - (double)previous[a]);
        total += sqrt(d2);
        lengths[i] = (float)total;
        memcpy(previous, here, sizeof previous);
    }
    if (!(total > 0)) { /* a loop of one repeated point: uniform timing is as good */
        free(lengths);
        return 0;
    }
    path->arc_lengths = lengths;
    path->arc_samples = samples;
    return 0;
}

int em_paths_prepare(em_path *paths, int count, const em_path_options *options, em_error *err)
{
    static const float alphas[] = {0.0f, 0.5f, 1.0f};
    for (int i = 0; i < count; i++) {
        free(paths[i].arc_lengths);
        paths[i].arc_lengths = NULL;
        paths[i].arc_samples = 0;
        paths[i].alpha = alphas[options->param];
        if (options->constant_speed && build_arc_table(&paths[i]))
            return em_error_set(err, EM_EXIT_INPUT, NULL, 0, 0,
                                "out of memory for the arc-length table of path %d", i);
    }
    return 0;
}

void em_paths_release(em_path *paths, int count)
{
    for (int i = 0; i < count; i++) {
        free(paths[i].arc_lengths);
        paths[i].arc_lengths = NULL;
        paths[i].arc_samples = 0;
    }
}

void em_camera_path_times(const em_camera_anim *anim, double time, double *move_time,
                          double *look_time)
{
    *move_time = anim->move_start + time;
    *look_time = anim->look_start + time;
    if (anim->move_path == anim->look_path &&
        fabs(anim->look_start - anim->move_start) < EM_CAMERA_LOOK_AHEAD)
        *look_time = *move_time + EM_CAMERA_LOOK_AHEAD;
}
