/* Frame specs of -f/--frames and output names of -o. */
#include <string.h>

#include "framespec.h"
#include "output.h"
#include "tap.h"

static void expect_frames(const char *text, const long *expected, long count)
{
    em_frame_spec spec;
    char message[256];
    int rc = em_frame_spec_parse(text, &spec, message, sizeof message);
    int same = rc == 0 && spec.frame_count == count;
    for (long i = 0; same && i < count; i++)
        same = em_frame_spec_at(&spec, i) == expected[i];
    TAP_OK(same, "\"%s\" lists %ld frames as expected", text, count);
    em_frame_spec_free(&spec);
}

static void expect_error(const char *text, const char *words)
{
    em_frame_spec spec;
    char message[256] = "";
    int rc = em_frame_spec_parse(text, &spec, message, sizeof message);
    TAP_OK(rc == -1 && strstr(message, words), "\"%s\" is refused: %s", text, message);
}

int main(void)
{
    expect_frames("7", (long[]){7}, 1);
    expect_frames("0-4", (long[]){0, 1, 2, 3, 4}, 5);
    expect_frames("0-9:3", (long[]){0, 3, 6, 9}, 4);
    expect_frames("1,5,9-12", (long[]){1, 5, 9, 10, 11, 12}, 6);
    expect_frames("3-3", (long[]){3}, 1);
    em_frame_spec big;
    char message[256];
    TAP_OK(em_frame_spec_parse("0-239", &big, message, sizeof message) == 0 &&
               big.frame_count == 240 && em_frame_spec_at(&big, 239) == 239,
           "0-239 is 240 frames");
    em_frame_spec_free(&big);
    expect_error("", "empty");
    expect_error("abc", "frame number");
    expect_error("5-", "last frame");
    expect_error("9-3", "ends before");
    expect_error("0-9:0", "step");
    expect_error("1,,2", "frame number");
    expect_error("-4", "frame number");
    expect_error("1.5", "unexpected");
    expect_error("999999999999", "frame number");

    char path[64];
    TAP_OK(em_output_path("out/frame_####.png", 7, path, sizeof path) == 0 &&
               strcmp(path, "out/frame_0007.png") == 0, "#### pads to four digits: %s", path);
    TAP_OK(em_output_path("f_#.png", 123, path, sizeof path) == 0 && strcmp(path, "f_123.png") == 0,
           "a number longer than the run is written in full: %s", path);
    TAP_OK(em_output_path("a##/b###.png", 5, path, sizeof path) == 0 &&
               strcmp(path, "a05/b005.png") == 0, "every run is replaced: %s", path);
    TAP_OK(em_output_path("still.png", 5, path, sizeof path) == 0 && strcmp(path, "still.png") == 0,
           "no # keeps the name");
    TAP_OK(em_output_path("frame_####.png", 1, path, 8) == -1, "a name too long is refused");
    return tap_done();
}
