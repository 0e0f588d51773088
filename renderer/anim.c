/* anim: uniform Catmull-Rom closed loops exactly as SCENE-FORMAT.md defines them. */
#include "anim.h"

#include <math.h>

static double wrap_time(double t, double period)
{
    double wrapped = fmod(t, period);
    if (wrapped < 0)
        wrapped += period;
    /* fmod can return period itself for tiny negative t after the addition */
    return wrapped >= period ? 0.0 : wrapped;
}

void em_path_evaluate(const em_path *path, double t, float out[3])
{
    int n = path->point_count;
    double segment_time = path->period / n;
    double local = wrap_time(t, path->period);
    int k = (int)floor(local / segment_time);
    if (k >= n) /* rounding at the very end of the loop */
        k = n - 1;
    double u = (local - k * segment_time) / segment_time;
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
            sum += weights[j] * path->points[(k + j) % n][axis];
        out[axis] = (float)sum;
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
