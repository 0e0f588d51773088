/* Model files rendered directly, and orbits: a unit box is framed fully at every orbit
 * frame (its projected corners inside the image, filling at least a third of it), the
 * orbit closes after N frames, `emerald path --dump` writes what render uses, and each
 * model of ../shared/models renders as a non-blank turntable. */
#include <math.h>
#include <sys/stat.h>

#include "camera.h"
#include "render_util.h"
#include "tap.h"

#define FRAMES 12
#define WIDTH 160
#define HEIGHT 90

static const char *folder;

static const char BOX_OBJ[] =
    "v -0.5 -0.5 -0.5\nv 0.5 -0.5 -0.5\nv 0.5 0.5 -0.5\nv -0.5 0.5 -0.5\n"
    "v -0.5 -0.5 0.5\nv 0.5 -0.5 0.5\nv 0.5 0.5 0.5\nv -0.5 0.5 0.5\n"
    "f 1 4 3\nf 1 3 2\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 4 8 7\nf 4 7 3\n"
    "f 1 5 8\nf 1 8 4\nf 2 3 7\nf 2 7 6\n";

typedef struct {
    float position[3], target[3];
} camera_row;

static int read_dump(const char *path, camera_row *rows, int capacity)
{
    FILE *file = fopen(path, "r");
    if (!file)
        return -1;
    char line[512];
    int count = 0;
    if (!fgets(line, sizeof line, file)) { /* the header */
        fclose(file);
        return -1;
    }
    long frame;
    double time;
    while (count < capacity && fgets(line, sizeof line, file)) {
        camera_row *r = &rows[count];
        if (sscanf(line, "%ld,%lf,%f,%f,%f,%f,%f,%f", &frame, &time, &r->position[0], &r->position[1],
                   &r->position[2], &r->target[0], &r->target[1], &r->target[2]) == 8)
            count++;
    }
    fclose(file);
    return count;
}

/* Projects the box's corners; returns whether all are inside and the larger fraction of
 * the image's width or height that they span. */
static bool box_framed(const camera_row *row, double *fill)
{
    em_camera_params params = {{row->position[0], row->position[1], row->position[2]},
                               {row->target[0], row->target[1], row->target[2]},
                               EM_DEFAULT_FOV_DEGREES, 0.1f, 1000.0f, (float)WIDTH / HEIGHT};
    em_camera camera;
    em_camera_build(&params, &camera);
    double low[2] = {1e9, 1e9}, high[2] = {-1e9, -1e9};
    bool inside = true;
    for (int c = 0; c < 8; c++) {
        vec4 corner = {c & 1 ? 0.5f : -0.5f, c & 2 ? 0.5f : -0.5f, c & 4 ? 0.5f : -0.5f, 1}, clip;
        glm_mat4_mulv(camera.view_projection, corner, clip);
        for (int a = 0; a < 2; a++) {
            double ndc = clip[a] / clip[3];
            inside &= clip[3] > 0 && fabs(ndc) <= 1.0;
            low[a] = fmin(low[a], ndc);
            high[a] = fmax(high[a], ndc);
        }
    }
    *fill = fmax(high[0] - low[0], high[1] - low[1]) / 2.0;
    return inside;
}

static void test_orbit_frames_box(void)
{
    write_text_file(folder, "box.obj", BOX_OBJ);
    char csv[1024];
    snprintf(csv, sizeof csv, "%s/orbit.csv", folder);
    int rc = run_emerald("path %s/box.obj --orbit %d -s %dx%d -f 0-%d --dump %s", folder, FRAMES,
                         WIDTH, HEIGHT, FRAMES, csv);
    camera_row rows[FRAMES + 1];
    int count = rc == 0 ? read_dump(csv, rows, FRAMES + 1) : -1;
    TAP_OK(count == FRAMES + 1, "emerald path --dump writes one row per frame (%d)", count);
    if (count != FRAMES + 1)
        return;
    bool all_inside = true;
    double least_fill = 1;
    for (int i = 0; i < FRAMES; i++) {
        double fill;
        all_inside &= box_framed(&rows[i], &fill);
        least_fill = fmin(least_fill, fill);
    }
    TAP_OK(all_inside, "every corner of the unit box is in the image at every orbit frame");
    TAP_OK(least_fill >= 1.0 / 3.0, "the box fills at least a third of the image (least %.2f)", least_fill);
    double gap = 0, spread = 0;
    for (int a = 0; a < 3; a++) {
        gap += pow(rows[FRAMES].position[a] - rows[0].position[a], 2);
        spread += pow(rows[FRAMES / 2].position[a] - rows[0].position[a], 2);
    }
    TAP_OK(sqrt(gap) < 1e-3 && sqrt(spread) > 1.0, "frame N is back at frame 0, half-way is across");
    TAP_OK(rows[0].position[1] > 0.2f, "the default elevation of 20 degrees puts the camera above");
}

static void test_turntables(void)
{
    static const char *const models[] = {"spider/spider.obj", "wuson/WusonOBJ.obj", "duck/duck.dae",
                                         "teapots/teapots.DAE", "box-textured/BoxTextured.gltf",
                                         "emerald/cube/cube.obj", "emerald/sphere/sphere.obj"};
    struct stat info;
    if (stat("../shared/models", &info) != 0) {
        printf("ok %d # SKIP ../shared/models is absent\n", ++tap_count);
        return;
    }
    for (size_t m = 0; m < sizeof models / sizeof models[0]; m++) {
        int rc = run_emerald("render ../shared/models/%s --orbit 4 -s 96x72 -q -o %s/turn%zu_#.png",
                             models[m], folder, m);
        int blank_frames = 0;
        for (int f = 0; f < 4 && rc == 0; f++) {
            char path[1024];
            test_image image;
            snprintf(path, sizeof path, "%s/turn%zu_%d.png", folder, m, f);
            if (read_png_rgb(path, &image)) {
                blank_frames++;
                continue;
            }
            long lit = 0;
            for (long i = 0; i < (long)image.width * image.height; i++)
                lit += image.rgb[3 * i] + image.rgb[3 * i + 1] + image.rgb[3 * i + 2] > 30;
            blank_frames += lit < image.width * image.height / 50;
            free(image.rgb);
        }
        TAP_OK(rc == 0 && blank_frames == 0, "%s renders as a 4-frame turntable, no frame blank", models[m]);
    }
}

static void test_model_options(void)
{
    int rc = run_emerald("render %s/box.obj -s 64x48 -q --up z --fov 40 --light 0,3,3,1,1,1 "
                         "--camera-position 0,0,4 --look-at 0,0,0 -o %s/options.png", folder, folder);
    TAP_OK(rc == 0, "a model renders with --up, --fov, --light, --camera-position and --look-at");
    test_image image;
    char path[1024];
    snprintf(path, sizeof path, "%s/options.png", folder);
    if (rc == 0 && read_png_rgb(path, &image) == 0) {
        const unsigned char *centre = pixel_at(&image, 32, 24), *corner = pixel_at(&image, 1, 1);
        TAP_OK(centre[1] > 40 && corner[1] == 0, "the box is lit in the centre and the corner is background");
        free(image.rgb);
    }
}

int main(void)
{
    folder = make_temp_folder();
    if (!folder) {
        TAP_OK(0, "cannot make a temporary folder");
        return tap_done();
    }
    test_orbit_frames_box();
    test_model_options();
    test_turntables();
    remove_temp_folder(folder);
    return tap_done();
}
