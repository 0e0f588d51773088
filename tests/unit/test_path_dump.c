/* Paths between their knots, through the real binary: `emerald path --dump` of the
 * crate-path golden scene's two paths (taken from golden/scenes/crate-path.txt and
 * followed by the camera: position on the crate's path, target on the marker's) and of an
 * uneven five-point path, at every frame of a lap, against the uniform Catmull-Rom
 * formula of SCENE-FORMAT.md written out here. Most frames lie between knots, where a
 * changed tension or weight moves the point; the test also checks that the formula
 * there is far from a straight line between the knots and from a cardinal spline of
 * another tension, so that such a change cannot pass within the tolerance. */
#include <ctype.h>

#include "render_util.h"
#include "tap.h"

#define MAX_POINTS 16
#define MAX_ROWS 200
#define TOLERANCE 1e-4 /* the engine evaluates in double and stores floats */

static const char *folder;

typedef struct {
    double points[MAX_POINTS][3];
    int count;
    double period;
} path;

typedef struct {
    long frame;
    double time, position[3], target[3];
} dump_row;

/* Cardinal spline weights for (P1, P2, P3, P4); tension 0.5 is the uniform Catmull-Rom
 * of SCENE-FORMAT.md: -0.5u^3 + u^2 - 0.5u, 1.5u^3 - 2.5u^2 + 1, -1.5u^3 + 2u^2 + 0.5u,
 * 0.5u^3 - 0.5u^2. */
static void weights(double u, double tension, double w[4])
{
    double u2 = u * u, u3 = u2 * u, s = tension;
    w[0] = -s * u3 + 2 * s * u2 - s * u;
    w[1] = (2 - s) * u3 + (s - 3) * u2 + 1;
    w[2] = (s - 2) * u3 + (3 - 2 * s) * u2 + s * u;
    w[3] = s * u3 - s * u2;
}

/* SCENE-FORMAT.md: s = period / N, t wrapped into [0, period), k = floor(t / s),
 * u = (t - k s) / s, points C[k .. k+3] mod N. */
static double evaluate(const path *p, double t, double tension, double out[3])
{
    double s = p->period / p->count;
    t = fmod(t, p->period);
    if (t < 0)
        t += p->period;
    int k = (int)floor(t / s);
    double u = (t - k * s) / s, w[4];
    weights(u, tension, w);
    for (int a = 0; a < 3; a++) {
        out[a] = 0;
        for (int j = 0; j < 4; j++)
            out[a] += w[j] * p->points[(k + j) % p->count][a];
    }
    return u;
}

/* Reads the [animations] lines of a scene file ('|' is decoration, '#' a comment). */
static int read_paths(const char *file_name, path *paths, int max)
{
    FILE *file = fopen(file_name, "r");
    if (!file)
        return -1;
    char line[1024];
    int count = 0, inside = 0;
    while (fgets(line, sizeof line, file)) {
        char *p = line;
        while (isspace((unsigned char)*p))
            p++;
        if (*p == '#' || *p == '\0')
            continue;
        if (*p == '[') {
            inside = strncmp(p, "[animations]", 12) == 0;
            continue;
        }
        if (!inside || count == max)
            continue;
        for (char *c = p; *c; c++)
            if (*c == '|')
                *c = ' ';
        double numbers[3 * MAX_POINTS + 1];
        int n = 0, used;
        while (n < 3 * MAX_POINTS + 1 && sscanf(p, "%lf%n", &numbers[n], &used) == 1) {
            n++;
            p += used;
        }
        path *out = &paths[count++];
        out->count = (n - 1) / 3;
        out->period = numbers[n - 1];
        memcpy(out->points, numbers, sizeof(double) * 3 * (size_t)out->count);
    }
    fclose(file);
    return count;
}

static int read_dump(const char *file_name, dump_row *rows, int max)
{
    FILE *file = fopen(file_name, "r");
    if (!file)
        return -1;
    char line[512];
    int count = 0;
    if (!fgets(line, sizeof line, file)) /* the header */
        count = -1;
    while (count >= 0 && count < max && fgets(line, sizeof line, file)) {
        dump_row *r = &rows[count];
        if (sscanf(line, "%ld,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &r->frame, &r->time, &r->position[0],
                   &r->position[1], &r->position[2], &r->target[0], &r->target[1],
                   &r->target[2]) == 8)
            count++;
    }
    fclose(file);
    return count;
}

static double distance(const double a[3], const double b[3])
{
    return sqrt(pow(a[0] - b[0], 2) + pow(a[1] - b[1], 2) + pow(a[2] - b[2], 2));
}

typedef struct {
    const path *move, *look;
    double move_start, look_start; /* path times of frame 0 */
} camera_paths;

/* Every row against the formula; between knots (u not 0), the formula is also checked
 * to be far from a straight line and from tension 0.4, so the dump tells them apart. */
static void check_rows(const char *what, const camera_paths *c, const dump_row *rows, int count,
                       int expected_count)
{
    TAP_OK(count == expected_count, "%s: the dump has %d rows (%d)", what, expected_count, count);
    int wrong = 0, between = 0, telling = 0;
    double worst = 0;
    for (int i = 0; i < count; i++) {
        double position[3], target[3], tense[3];
        double u = evaluate(c->move, c->move_start + rows[i].time, 0.5, position);
        evaluate(c->look, c->look_start + rows[i].time, 0.5, target);
        double error = fmax(distance(position, rows[i].position), distance(target, rows[i].target));
        worst = fmax(worst, error);
        if (!(error <= TOLERANCE)) {
            if (wrong++ < 3)
                printf("# frame %ld: position %g %g %g, expected %g %g %g\n", rows[i].frame,
                       rows[i].position[0], rows[i].position[1], rows[i].position[2],
                       position[0], position[1], position[2]);
        }
        if (u > 1e-6 && u < 1 - 1e-6) {
            between++;
            evaluate(c->move, c->move_start + rows[i].time, 0.4, tense);
            telling += distance(tense, position) > 20 * TOLERANCE;
        }
    }
    TAP_OK(wrong == 0, "%s: every frame's camera position and target follow the uniform "
           "Catmull-Rom formula (%d off; worst %.2g)", what, wrong, worst);
    TAP_OK(between >= count / 2 && telling >= between / 2,
           "%s: %d of %d frames lie between knots, %d of them where tension 0.4 would move "
           "the point by over 20 times the tolerance", what, between, count, telling);
}

/* The two paths of the crate-path golden scene, followed by a camera file built from
 * them: position on path 0 (the crate's, period 4) from 0, target on path 1 (the
 * marker's, period 8) from 0; frames 0 to 79 are two laps of the crate's path. */
static void test_crate_paths(void)
{
    static const char *const SCENE = "golden/scenes/crate-path.txt";
    path paths[2];
    int count = read_paths(SCENE, paths, 2);
    TAP_OK(count == 2 && paths[0].count == 4 && paths[1].count == 4,
           "%s has the two four-point paths this test expects (%d)", SCENE, count);
    if (count != 2) {
        TAP_OK(0, "crate-path: the dump cannot be checked without the scene's paths");
        return;
    }
    char camera[2048];
    int used = snprintf(camera, sizeof camera, "[animations]\n");
    for (int p = 0; p < 2; p++) {
        for (int i = 0; i < paths[p].count; i++)
            used += snprintf(camera + used, sizeof camera - (size_t)used, "%.9g %.9g %.9g | ",
                             paths[p].points[i][0], paths[p].points[i][1], paths[p].points[i][2]);
        used += snprintf(camera + used, sizeof camera - (size_t)used, "%.9g\n", paths[p].period);
    }
    snprintf(camera + used, sizeof camera - (size_t)used, "[camera_animation]\n0 0 | 1 0\n");
    write_text_file(folder, "crate-camera.txt", camera);
    int rc = run_emerald("path %s --camera-path %s/crate-camera.txt -f 0-79 --dump %s/crate.csv",
                         SCENE, folder, folder);
    TAP_OK(rc == 0, "emerald path --dump of the crate-path scene's paths (exit %d)", rc);
    char csv[1024];
    snprintf(csv, sizeof csv, "%s/crate.csv", folder);
    dump_row rows[MAX_ROWS];
    camera_paths c = {&paths[0], &paths[1], 0, 0};
    check_rows("crate-path", &c, rows, read_dump(csv, rows, MAX_ROWS), 80);
}

/* An uneven five-point loop (period 7.5, so knots fall at 1.5, 3, ...: frames 15, 30, ...),
 * followed by the camera with a start time and, on the same path 1.0 ahead, the target:
 * the guard pushes the target 2.0 ahead of the position. --time-step 0.25 takes 30
 * frames a lap. */
static void test_uneven_path(void)
{
    static const path UNEVEN = {{{0, 0, 0}, {4, 1, -1}, {5, 3, 2}, {1, 2.5, 6}, {-3, 0.5, 3}},
                                5, 7.5};
    write_text_file(folder, "uneven.txt",
                    "[animations]\n0 0 0 | 4 1 -1 | 5 3 2 | 1 2.5 6 | -3 0.5 3 | 7.5\n"
                    "[camera_animation]\n0 0.4 | 0 1.4\n");
    int rc = run_emerald("path %s/uneven.txt -f 0-59 --time-step 0.25 --dump %s/uneven.csv", folder,
                         folder);
    TAP_OK(rc == 0, "emerald path --dump of an uneven path (exit %d)", rc);
    char csv[1024];
    snprintf(csv, sizeof csv, "%s/uneven.csv", folder);
    dump_row rows[MAX_ROWS];
    int count = read_dump(csv, rows, MAX_ROWS);
    TAP_NEAR(count > 1 ? rows[1].time : -1, 0.25, 1e-6, "--time-step 0.25: frame 1 is at time 0.25");
    camera_paths c = {&UNEVEN, &UNEVEN, 0.4, 0.4 + 2.0};
    check_rows("uneven path", &c, rows, count, 60);
}

int main(void)
{
    folder = make_temp_folder();
    if (!folder) {
        TAP_OK(0, "cannot make a temporary folder");
        return tap_done();
    }
    test_crate_paths();
    test_uneven_path();
    remove_temp_folder(folder);
    return tap_done();
}
