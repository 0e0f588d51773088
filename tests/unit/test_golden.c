/* Golden image: a frame of the demo scene compared with the approved image in golden/.
 * Tolerance: a mean absolute error of at most 1/255 per channel, and at most 0.5% of the
 * pixels off by more than 16/255 in any channel, so that rounding differences between
 * llvmpipe builds pass while a changed pass (lighting, SSAO, textures, paths) fails. */
#include "render_util.h"
#include "tap.h"

#define GOLDEN "golden/demo_0060.png"

static void compare(const test_image *expected, const test_image *actual)
{
    TAP_OK(expected->width == actual->width && expected->height == actual->height,
           "the frame has the golden image's size (%dx%d)", expected->width, expected->height);
    if (expected->width != actual->width || expected->height != actual->height)
        return;
    double total = 0;
    long far_off = 0, pixels = (long)expected->width * expected->height;
    for (long i = 0; i < pixels; i++) {
        int worst = 0;
        for (int c = 0; c < 3; c++) {
            int d = abs(expected->rgb[3 * i + c] - actual->rgb[3 * i + c]);
            total += d;
            worst = d > worst ? d : worst;
        }
        far_off += worst > 16;
    }
    double mean = total / (pixels * 3.0);
    TAP_OK(mean <= 1.0, "mean absolute error %.3f/255 is at most 1/255", mean);
    TAP_OK(far_off <= pixels / 200, "%ld pixels (of %ld) differ by more than 16/255", far_off, pixels);
}

int main(void)
{
    char *folder = make_temp_folder();
    test_image expected, actual;
    TAP_OK(read_png_rgb(GOLDEN, &expected) == 0, "the golden image %s is readable", GOLDEN);
    int rc = run_emerald("render scenes/demo.txt -f 60 -s 320x180 -q -o %s/demo_####.png", folder);
    char path[1024];
    snprintf(path, sizeof path, "%s/demo_0060.png", folder);
    TAP_OK(rc == 0 && read_png_rgb(path, &actual) == 0, "demo frame 60 renders (exit %d)", rc);
    if (rc == 0) {
        compare(&expected, &actual);
        free(actual.rgb);
    }
    free(expected.rgb);
    remove(path);
    rmdir(folder);
    return tap_done();
}
