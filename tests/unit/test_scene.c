/* test_scene: unit tests of the scene parser, loader and model-path resolver (TAP).
 *
 * Every grammar rule of SCENE-FORMAT.md and every error the parser reports is exercised:
 * parsed values are compared field by field, and each error is checked for its exit
 * code, its "FILE:LINE:COL: " prefix and the words that say what was wrong. Path
 * resolution runs against a throw-away folder tree made with mkdtemp under /tmp. */
#include "scene.h"
#include "tap.h"

#include <limits.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#define SCENE_NAME "scene.txt"
#define TOLERANCE 1e-6

/* A [models] line with everything but the fields a test varies held at simple values. */
#define STATIC_MODEL "m.obj 0 0 0 0 0 0 1 -1 0 0\n"
#define FOUR_POINT_PATH "0 0 0 | 1 0 0 | 1 1 0 | 0 1 0 | 10\n"

/* ---- helpers --------------------------------------------------------------------- */

static int parse_length(const char *text, size_t length, em_scene *scene, em_error *err)
{
    return em_scene_parse(text, length, SCENE_NAME, scene, err);
}

/* Parses text that must be valid; returns false (and says why) when it is not. */
static bool parse_ok(const char *label, const char *text, em_scene *scene)
{
    em_error err = {0};
    int status = parse_length(text, strlen(text), scene, &err);
    TAP_OK(status == 0, "%s: parses", label);
    if (status != 0)
        printf("#   message: %s\n", err.message);
    return status == 0;
}

static bool scene_is_empty(const em_scene *scene)
{
    return !scene->file_path && !scene->folder && !scene->paths && !scene->lights &&
           !scene->instances && scene->path_count == 0 && scene->light_count == 0 &&
           scene->instance_count == 0;
}

static bool message_matches(const char *message, const char *prefix, const char *const *words)
{
    if (strncmp(message, prefix, strlen(prefix)) != 0)
        return false;
    for (; *words; words++)
        if (!strstr(message, *words))
            return false;
    return true;
}

static void check_error(const char *label, int status, const em_scene *scene,
                        const em_error *err, const char *prefix, const char *const *words)
{
    TAP_OK(status == -1 && err->exit_code == EM_EXIT_INPUT && scene_is_empty(scene),
           "%s: fails with exit code 3 and leaves an empty scene", label);
    bool matches = message_matches(err->message, prefix, words);
    TAP_OK(matches, "%s: message has the location and says what is wrong", label);
    if (!matches)
        printf("#   message: %s\n#   wanted prefix: %s\n", err->message, prefix);
}

static void expect_error_length(const char *label, const char *text, size_t length,
                                const char *prefix, const char *const *words)
{
    em_scene scene;
    em_error err = {0};
    int status = parse_length(text, length, &scene, &err);
    check_error(label, status, &scene, &err, prefix, words);
    em_scene_free(&scene); /* harmless on the emptied scene */
}

/* EXPECT_ERROR(label, text, prefix, word...): the parse fails, the message starts with
 * prefix ("scene.txt:LINE:COL: ") and contains every word. */
#define EXPECT_ERROR(label, text, prefix, ...)                                            \
    expect_error_length((label), (text), strlen(text), (prefix),                          \
                        (const char *const[]){__VA_ARGS__, NULL})

static bool vec3_equals(const float *got, float x, float y, float z)
{
    return fabsf(got[0] - x) <= TOLERANCE && fabsf(got[1] - y) <= TOLERANCE &&
           fabsf(got[2] - z) <= TOLERANCE;
}

/* ---- grammar: values of a complete scene ----------------------------------------- */

static const char full_scene[] =
    "# every section once\n"
    "[animations]\n"
    "0 0 0 | 1 0 0 | 1 1 0 | 0 1 0 | 40\n"
    "[camera_animation]\n"
    "0 0.5 | 0 2.5\n"
    "[lights]\n"
    "1 2 3 | 0.5 0.25 2\n"
    "[models]\n"
    "res/models/cube.obj 0.1 0.2 0.3 | 4 5 6 | 2 | 0 1.5 | 1\n"
    "0 1 0 | 1 0.5 0\n"
    "[flat]\n"
    "res/models/sphere.obj 0 0 0 | 7 8 9 | 0.5 | -1 0 | 0\n"
    "[camera]\n"
    "fov 45\n"
    "near 0.5\n"
    "far 500\n"
    "position 1 2 3\n"
    "look_at 4 5 6\n"
    "[render]\n"
    "ambient 0.1\n"
    "attenuation 1 0.01 0.002\n"
    "ssao_samples 32\n"
    "ssao_radius 2.5\n"
    "ssao_bias 0.05\n"
    "background 0.1 0.2 0.3\n"
    "time_step 0.05\n";

static void check_full_paths(const em_scene *scene)
{
    TAP_OK(scene->path_count == 1 && scene->paths[0].point_count == 4, "one path of 4 points");
    TAP_OK(vec3_equals(scene->paths[0].points[0], 0, 0, 0) &&
               vec3_equals(scene->paths[0].points[2], 1, 1, 0) &&
               vec3_equals(scene->paths[0].points[3], 0, 1, 0),
           "path control points in order");
    TAP_NEAR(scene->paths[0].period, 40, TOLERANCE, "path period");
    TAP_OK(scene->paths[0].line == 3, "path line number");
    const em_camera_anim *animation = &scene->camera_anim;
    TAP_OK(animation->present && animation->move_path == 0 && animation->look_path == 0 &&
               animation->line == 5,
           "camera animation ids and line");
    TAP_NEAR(animation->move_start, 0.5, TOLERANCE, "camera move start");
    TAP_NEAR(animation->look_start, 2.5, TOLERANCE, "camera look start");
}

static void check_full_instances(const em_scene *scene)
{
    TAP_OK(scene->light_count == 1 && vec3_equals(scene->lights[0].position, 1, 2, 3) &&
               vec3_equals(scene->lights[0].color, 0.5f, 0.25f, 2) && scene->lights[0].line == 7,
           "free light position, colour above 1 and line");
    TAP_OK(scene->instance_count == 2, "two instances");
    const em_instance_def *cube = &scene->instances[0];
    TAP_OK(strcmp(cube->model_path, "res/models/cube.obj") == 0 && !cube->resolved_path &&
               !cube->flat && cube->line == 9 && cube->path_column == 1,
           "[models] instance path, not resolved yet, lit, line and column");
    TAP_OK(vec3_equals(cube->rotation, 0.1f, 0.2f, 0.3f) && vec3_equals(cube->position, 4, 5, 6),
           "instance rotation and position");
    TAP_OK(cube->scale == 2 && cube->anim_id == 0 && fabsf(cube->anim_start - 1.5f) < 1e-6f,
           "instance scale and animation");
    TAP_OK(cube->light_count == 1 && vec3_equals(cube->lights[0].position, 0, 1, 0) &&
               vec3_equals(cube->lights[0].color, 1, 0.5f, 0) && cube->lights[0].line == 10,
           "attached light offset, colour and line");
    const em_instance_def *sphere = &scene->instances[1];
    TAP_OK(sphere->flat && sphere->anim_id == -1 && sphere->light_count == 0 &&
               !sphere->lights && sphere->scale == 0.5f && vec3_equals(sphere->position, 7, 8, 9),
           "[flat] instance is flat, static, without lights");
}

static void check_full_settings(const em_scene *scene)
{
    const em_camera_def *camera = &scene->camera;
    TAP_OK(camera->has_fov && camera->has_near && camera->has_far && camera->has_position &&
               camera->has_look_at,
           "[camera] sets every has_ flag");
    TAP_OK(camera->fov_degrees == 45 && camera->near_plane == 0.5f && camera->far_plane == 500 &&
               vec3_equals(camera->position, 1, 2, 3) && vec3_equals(camera->look_at, 4, 5, 6),
           "[camera] values");
    /* [render] lines are kept as written; tests/unit/test_options.c checks their meaning */
    static const char *const keys[] = {"ambient", "attenuation", "ssao_samples", "ssao_radius",
                                       "ssao_bias", "background", "time_step"};
    static const char *const values[] = {"0.1", "1,0.01,0.002", "32", "2.5", "0.05",
                                         "0.1,0.2,0.3", "0.05"};
    bool kept = scene->render_entry_count == 7;
    for (int i = 0; kept && i < 7; i++)
        kept = strcmp(scene->render_entries[i].key, keys[i]) == 0 &&
               strcmp(scene->render_entries[i].value, values[i]) == 0 &&
               scene->render_entries[i].line == 20 + i;
    TAP_OK(kept, "[render] lines kept in order: key, values joined by commas, line");
}

static void test_full_scene(void)
{
    em_scene scene;
    if (!parse_ok("scene with every section", full_scene, &scene))
        return;
    TAP_OK(strcmp(scene.file_path, SCENE_NAME) == 0 && strcmp(scene.folder, ".") == 0,
           "file_path as given, folder \".\" for a bare name");
    check_full_paths(&scene);
    check_full_instances(&scene);
    check_full_settings(&scene);
    em_scene_free(&scene);
    TAP_OK(scene_is_empty(&scene), "em_scene_free zeroes the scene");
    em_scene_free(&scene);
    TAP_OK(scene_is_empty(&scene), "em_scene_free twice is harmless");
}

static void test_defaults_absent(void)
{
    em_scene scene;
    if (!parse_ok("scene without [camera], [render], [camera_animation]",
                  "[lights]\n1 1 1 1 1 1\n", &scene))
        return;
    TAP_OK(!scene.camera_anim.present && !scene.camera.has_fov && !scene.camera.has_near &&
               !scene.camera.has_far && !scene.camera.has_position && !scene.camera.has_look_at,
           "no camera animation and no [camera] flag set");
    TAP_OK(scene.render_entry_count == 0, "no [render] line");
    em_scene_free(&scene);
}

/* ---- grammar: lines, decoration, sections ---------------------------------------- */

static void test_bar_decoration(void)
{
    em_scene with_bars, without_bars;
    if (!parse_ok("`0 0 0 | 1 1 1`", "[lights]\n0 0 0 | 1 1 1\n", &with_bars))
        return;
    if (parse_ok("`0 0 0 1 1 1`", "[lights]\n0 0 0 1 1 1\n", &without_bars)) {
        TAP_OK(with_bars.light_count == 1 && without_bars.light_count == 1 &&
                   memcmp(with_bars.lights[0].position, without_bars.lights[0].position,
                          sizeof with_bars.lights[0].position) == 0 &&
                   memcmp(with_bars.lights[0].color, without_bars.lights[0].color,
                          sizeof with_bars.lights[0].color) == 0,
               "`|` is decoration: both lines give the same light");
        em_scene_free(&without_bars);
    }
    em_scene_free(&with_bars);

    em_scene scene;
    if (parse_ok("`|` inside a token and at the ends", "[lights]\n||1|2 3 4|| 5 6 7|\n",
                 &scene)) {
        TAP_OK(scene.light_count == 1 && vec3_equals(scene.lights[0].position, 12, 3, 4) &&
                   vec3_equals(scene.lights[0].color, 5, 6, 7),
               "`|` is deleted, not a separator: `1|2` reads as 12");
        em_scene_free(&scene);
    }
    if (parse_ok("`|` in a section header", "[li|ghts]\n1 2 3 4 5 6\n", &scene)) {
        TAP_OK(scene.light_count == 1, "`[li|ghts]` is [lights]");
        em_scene_free(&scene);
    }
}

static void test_tabs(void)
{
    em_scene scene;
    if (!parse_ok("tabs and runs of blanks", "[lights]\n\t1\t2 \t3\t\t4   5 6\t \n", &scene))
        return;
    TAP_OK(scene.light_count == 1 && vec3_equals(scene.lights[0].position, 1, 2, 3) &&
               vec3_equals(scene.lights[0].color, 4, 5, 6),
           "tabs separate tokens like spaces");
    em_scene_free(&scene);
}

static void test_crlf(void)
{
    em_scene scene;
    if (parse_ok("CRLF line ends", "[lights]\r\n1 2 3 4 5 6\r\n\r\n[models]\r\n" STATIC_MODEL,
                 &scene)) {
        TAP_OK(scene.light_count == 1 && vec3_equals(scene.lights[0].color, 4, 5, 6) &&
                   scene.lights[0].line == 2,
               "CR is not part of the last token");
        TAP_OK(scene.instance_count == 1 && scene.instances[0].line == 5 &&
                   scene.instances[0].light_count == 0,
               "CRLF and LF lines count alike");
        em_scene_free(&scene);
    }
    if (parse_ok("CRLF model line", "[models]\r\nm.obj 0 0 0 0 0 0 1 -1 0 0\r\n", &scene)) {
        TAP_OK(strcmp(scene.instances[0].model_path, "m.obj") == 0,
               "CRLF: model path read without CR");
        em_scene_free(&scene);
    }
    EXPECT_ERROR("CRLF error", "[lights]\r\n\r\n1 2 3 4 5 x\r\n", "scene.txt:3:11: ",
                 "expected a number, found \"x\"");
}

static void test_comments_and_blank_lines(void)
{
    em_scene scene;
    if (!parse_ok("comments and blank lines",
                  "# leading comment\n\n   \n\t# indented comment\n[lights]\n"
                  "  # comment in a section\n| # comment after a bar\n\n1 2 3 4 5 6\n\n",
                  &scene))
        return;
    TAP_OK(scene.light_count == 1 && scene.lights[0].line == 9,
           "comments and blank lines are skipped but counted");
    em_scene_free(&scene);

    if (parse_ok("empty text", "", &scene)) {
        TAP_OK(scene.path_count == 0 && scene.light_count == 0 && scene.instance_count == 0 &&
                   strcmp(scene.folder, ".") == 0,
               "empty text gives an empty scene");
        em_scene_free(&scene);
    }
    if (parse_ok("only comments", "# nothing\n# here\n", &scene)) {
        TAP_OK(scene.instance_count == 0, "a file of comments is an empty scene");
        em_scene_free(&scene);
    }
    if (parse_ok("no newline at the end", "[lights]\n1 2 3 4 5 6", &scene)) {
        TAP_OK(scene.light_count == 1 && scene.lights[0].color[2] == 6,
               "the last line needs no newline");
        em_scene_free(&scene);
    }
    if (parse_ok("UTF-8 byte-order mark", "\xEF\xBB\xBF[lights]\n1 2 3 4 5 6\n", &scene)) {
        TAP_OK(scene.light_count == 1, "a leading byte-order mark is skipped");
        em_scene_free(&scene);
    }
}

static void test_repeated_sections(void)
{
    em_scene scene;
    if (!parse_ok("repeated sections",
                  "[animations]\n" FOUR_POINT_PATH "[lights]\n1 1 1 1 1 1\n"
                  "[animations]\n" FOUR_POINT_PATH "0 0 0 | 2 0 0 | 2 2 0 | 0 2 0 | 0 0 5 | 50\n"
                  "[lights]\n2 2 2 2 2 2\n[models]\nm.obj 0 0 0 0 0 0 1 2 3 0\n",
                  &scene))
        return;
    TAP_OK(scene.path_count == 3 && scene.paths[0].line == 2 && scene.paths[1].line == 6 &&
               scene.paths[2].line == 7,
           "path ids continue across repeated [animations]");
    TAP_OK(scene.paths[2].point_count == 5 && scene.paths[2].period == 50 &&
               vec3_equals(scene.paths[2].points[4], 0, 0, 5),
           "path 2 has its own points and period");
    TAP_OK(scene.light_count == 2 && scene.lights[1].position[0] == 2,
           "lights accumulate across repeated [lights]");
    TAP_OK(scene.instance_count == 1 && scene.instances[0].anim_id == 2 &&
               scene.instances[0].anim_start == 3,
           "a model may follow path 2");
    em_scene_free(&scene);
}

static void test_attached_lights(void)
{
    em_scene scene;
    if (!parse_ok("attached lights with comments and blanks between",
                  "[models]\nm.obj 0 0 0 0 0 0 1 -1 0 2\n# first light\n0 1 0 | 1 0 0\n\n"
                  "  # second light\n0 2 0 | 0 1 0\nn.obj 0 0 0 0 0 0 1 -1 0 0\n",
                  &scene))
        return;
    TAP_OK(scene.instance_count == 2 && scene.instances[0].light_count == 2 &&
               scene.instances[1].light_count == 0,
           "two attached lights, then the next model");
    const em_light_def *lights = scene.instances[0].lights;
    TAP_OK(vec3_equals(lights[0].position, 0, 1, 0) && vec3_equals(lights[0].color, 1, 0, 0) &&
               vec3_equals(lights[1].position, 0, 2, 0) && vec3_equals(lights[1].color, 0, 1, 0),
           "attached light offsets and colours");
    TAP_OK(lights[0].line == 4 && lights[1].line == 7 && scene.light_count == 0,
           "attached lines are not free lights");
    em_scene_free(&scene);

    if (parse_ok("many attached lights",
                 "[flat]\nm.obj 0 0 0 0 0 0 1 -1 0 12\n"
                 "0 0 0 1 1 1\n1 0 0 1 1 1\n2 0 0 1 1 1\n3 0 0 1 1 1\n4 0 0 1 1 1\n"
                 "5 0 0 1 1 1\n6 0 0 1 1 1\n7 0 0 1 1 1\n8 0 0 1 1 1\n9 0 0 1 1 1\n"
                 "10 0 0 1 1 1\n11 0 0 0.5 0.5 0.5\n[lights]\n1 1 1 1 1 1\n",
                 &scene)) {
        TAP_OK(scene.instances[0].flat && scene.instances[0].light_count == 12 &&
                   scene.instances[0].lights[11].position[0] == 11 &&
                   scene.instances[0].lights[11].color[0] == 0.5f && scene.light_count == 1,
               "12 attached lights on a [flat] model, then a free light");
        em_scene_free(&scene);
    }
}

static void test_models_flat_abs(void)
{
    em_scene scene;
    if (!parse_ok("[models], [flat] and abs",
                  "[flat]\na.obj 0 0 0 0 0 0 1 -1 0 0\n[models]\n"
                  "  b.obj abs 1 2 3 4 5 6 7 -1 0 0\n[flat]\nc.obj 0 0 0 0 0 0 1 -1 0 0\n",
                  &scene))
        return;
    TAP_OK(scene.instance_count == 3 && scene.instances[0].flat && !scene.instances[1].flat &&
               scene.instances[2].flat,
           "instances in file order, flat for [flat]");
    const em_instance_def *b = &scene.instances[1];
    TAP_OK(strcmp(b->model_path, "b.obj") == 0 && vec3_equals(b->rotation, 1, 2, 3) &&
               vec3_equals(b->position, 4, 5, 6) && b->scale == 7 && b->path_column == 3,
           "`abs` after the path is accepted and ignored");
    em_scene_free(&scene);
}

static void test_forward_references(void)
{
    em_scene scene;
    if (!parse_ok("path ids used before the paths are defined",
                  "[camera_animation]\n1 0 | 0 3\n[models]\nm.obj 0 0 0 0 0 0 1 1 0 0\n"
                  "[animations]\n" FOUR_POINT_PATH FOUR_POINT_PATH,
                  &scene))
        return;
    TAP_OK(scene.camera_anim.move_path == 1 && scene.camera_anim.look_path == 0 &&
               scene.instances[0].anim_id == 1 && scene.path_count == 2,
           "forward references resolve once the file is read");
    em_scene_free(&scene);

    if (parse_ok("camera animation of -1 ids", "[camera_animation]\n-1 0 -1 0\n", &scene)) {
        TAP_OK(scene.camera_anim.present && scene.camera_anim.move_path == -1 &&
                   scene.camera_anim.look_path == -1,
               "-1 means no camera path and needs no [animations]");
        em_scene_free(&scene);
    }
}

static void test_number_spellings(void)
{
    em_scene scene;
    if (!parse_ok("number spellings",
                  "[lights]\n-1.5e1 +2 .5 1E-3 0x10 -0\n[animations]\n" FOUR_POINT_PATH
                  "[models]\nm.obj 0 0 0 0 0 0 1 0.0 0 2.0\n0 0 0 1 1 1\n0 0 0 1 1 1\n",
                  &scene))
        return;
    TAP_OK(scene.lights[0].position[0] == -15 && scene.lights[0].position[1] == 2 &&
               scene.lights[0].position[2] == 0.5f && fabsf(scene.lights[0].color[0] - 1e-3f) < 1e-9f &&
               scene.lights[0].color[1] == 16 && scene.lights[0].color[2] == 0,
           "signs, exponents, leading dot and hex are strtof numbers");
    TAP_OK(scene.instances[0].anim_id == 0 && scene.instances[0].light_count == 2,
           "integral spellings `0.0` and `2.0` are integers");
    em_scene_free(&scene);

    if (parse_ok("long path", "[animations]\n"
                              "0 0 0 1 0 0 2 0 0 3 0 0 4 0 0 5 0 0 6 0 0 7 0 0 8 0 0 9 0 0 100\n",
                 &scene)) {
        TAP_OK(scene.paths[0].point_count == 10 && scene.paths[0].points[9][0] == 9 &&
                   scene.paths[0].period == 100,
               "a path of 10 points");
        em_scene_free(&scene);
    }
}

static void test_camera_settings(void)
{
    em_scene scene;
    if (parse_ok("[camera] far before near, keys repeated",
                 "[camera]\nfar 5\nfov 10\nnear 1\n[camera]\nfov 90\n", &scene)) {
        TAP_OK(scene.camera.far_plane == 5 && scene.camera.near_plane == 1 &&
                   scene.camera.fov_degrees == 90 && !scene.camera.has_position,
               "far is checked against a near set later; a repeated key replaces the value");
        em_scene_free(&scene);
    }
    if (parse_ok("[camera] far alone above the default near", "[camera]\nfar 0.2\n", &scene)) {
        TAP_OK(scene.camera.has_far && !scene.camera.has_near, "far alone is fine");
        em_scene_free(&scene);
    }
}

static void test_folder_names(void)
{
    struct {
        const char *file_name, *folder;
    } cases[] = {
        {"scene.txt", "."},       {"scenes/demo.txt", "scenes"},  {"/demo.txt", "/"},
        {"a/b/c.txt", "a/b"},     {"a//c.txt", "a"},              {"/x/y.txt", "/x"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        em_scene scene;
        em_error err = {0};
        int status = em_scene_parse("", 0, cases[i].file_name, &scene, &err);
        TAP_OK(status == 0 && strcmp(scene.file_path, cases[i].file_name) == 0 &&
                   strcmp(scene.folder, cases[i].folder) == 0,
               "folder of \"%s\" is \"%s\"", cases[i].file_name, cases[i].folder);
        em_scene_free(&scene);
    }
}

/* ---- errors ---------------------------------------------------------------------- */

static void test_number_errors(void)
{
    EXPECT_ERROR("word for a number", "[lights]\n1 2 3 4 abc 6\n", "scene.txt:2:9: ",
                 "expected a number, found \"abc\"");
    EXPECT_ERROR("column counts the original line with `|`", "[lights]\n1 | 2 | 3 | x 5 6\n",
                 "scene.txt:2:13: ", "expected a number", "\"x\"");
    EXPECT_ERROR("trailing junk", "[lights]\n1 2 3 4 5 1.5x\n", "scene.txt:2:11: ",
                 "expected a number, found \"1.5x\"");
    EXPECT_ERROR("nan", "[lights]\nnan 0 0 1 1 1\n", "scene.txt:2:1: ", "not a finite number",
                 "\"nan\"");
    EXPECT_ERROR("NAN", "[lights]\n0 NAN 0 1 1 1\n", "scene.txt:2:3: ", "not a finite number");
    EXPECT_ERROR("inf", "[lights]\n0 0 inf 1 1 1\n", "scene.txt:2:5: ", "not a finite number");
    EXPECT_ERROR("-infinity", "[lights]\n0 0 0 -infinity 1 1\n", "scene.txt:2:7: ",
                 "not a finite number", "\"-infinity\"");
    EXPECT_ERROR("overflow to inf", "[lights]\n0 0 0 1 1e999 1\n", "scene.txt:2:9: ",
                 "not a finite number", "\"1e999\"");
    EXPECT_ERROR("nan in a path", "[animations]\n0 0 0 1 0 0 1 nan 0 0 1 0 10\n",
                 "scene.txt:2:15: ", "not a finite number");
    static const char with_nul[] = "[lights]\n1 2\0 3 4 5 6\n";
    expect_error_length("NUL byte", with_nul, sizeof with_nul - 1, "scene.txt:2:4: ",
                        (const char *const[]){"unexpected NUL byte", NULL});
}

static void test_integer_errors(void)
{
    /* columns of "m.obj 0 0 0 0 0 0 1 -1 0 0": scale at 19, anim_id at 21, n_lights at 26 */
    EXPECT_ERROR("non-integer anim_id", "[models]\nm.obj 0 0 0 0 0 0 1 1.5 0 0\n",
                 "scene.txt:2:21: ", "expected an integer for anim_id", "\"1.5\"");
    EXPECT_ERROR("word for anim_id", "[models]\nm.obj 0 0 0 0 0 0 1 x 0 0\n",
                 "scene.txt:2:21: ", "expected an integer for anim_id", "\"x\"");
    EXPECT_ERROR("anim_id below -1", "[models]\nm.obj 0 0 0 0 0 0 1 -2 0 0\n",
                 "scene.txt:2:21: ", "expected an animation id >= 0, or -1", "found -2");
    EXPECT_ERROR("non-integer n_lights", "[models]\nm.obj 0 0 0 0 0 0 1 -1 0 1.5\n",
                 "scene.txt:2:26: ", "expected an integer for n_lights", "\"1.5\"");
    EXPECT_ERROR("negative n_lights", "[models]\nm.obj 0 0 0 0 0 0 1 -1 0 -1\n",
                 "scene.txt:2:26: ", "expected a non-negative integer for n_lights",
                 "found -1");
    EXPECT_ERROR("non-integer move_id", "[camera_animation]\n0.5 0 -1 0\n", "scene.txt:2:1: ",
                 "expected an integer for move_id");
    EXPECT_ERROR("look_id below -1", "[camera_animation]\n-1 0 -3 0\n", "scene.txt:2:6: ",
                 "look_id", "found -3");
}

static void test_field_count_errors(void)
{
    EXPECT_ERROR("light with too few fields", "[lights]\n1 2 3 4 5\n", "scene.txt:2:1: ",
                 "expected 6 fields", "found 5");
    EXPECT_ERROR("light with too many fields", "[lights]\n1 2 3 4 5 6 7\n", "scene.txt:2:13: ",
                 "expected 6 fields", "found 7");
    EXPECT_ERROR("model with too few fields", "[models]\nm.obj 0 0 0\n", "scene.txt:2:1: ",
                 "expected 11 fields", "path rx ry rz", "found 4");
    EXPECT_ERROR("model with too many fields", "[models]\nm.obj 0 0 0 0 0 0 1 -1 0 0 9\n",
                 "scene.txt:2:28: ", "expected 11 fields", "found 12");
    EXPECT_ERROR("model with abs and too few fields", "[flat]\nm.obj abs 0 0 0 0 0 0 1 -1 0\n",
                 "scene.txt:2:1: ", "expected 11 fields", "found 10");
    EXPECT_ERROR("camera animation with too few fields", "[camera_animation]\n0 0 0\n",
                 "scene.txt:2:1: ", "expected 4 fields", "move_id move_start look_id",
                 "found 3");
    EXPECT_ERROR("camera animation with too many fields", "[camera_animation]\n0 0 0 0 0\n",
                 "scene.txt:2:9: ", "expected 4 fields", "found 5");
    EXPECT_ERROR("attached light with too few fields",
                 "[models]\nm.obj 0 0 0 0 0 0 1 -1 0 1\n0 0 0 1 1\n", "scene.txt:3:1: ",
                 "expected 6 fields", "attached light", "found 5");
}

static void test_path_errors(void)
{
    EXPECT_ERROR("path of 3 points", "[animations]\n0 0 0 | 1 1 1 | 2 2 2 | 10\n",
                 "scene.txt:2:1: ", "at least 4 points", "found 3");
    EXPECT_ERROR("period alone", "[animations]\n10\n", "scene.txt:2:1: ", "at least 4 points",
                 "found 0");
    EXPECT_ERROR("token count not 3N+1", "[animations]\n0 0 0 1 0 0 1 1 0 0 1 0 10 11\n",
                 "scene.txt:2:1: ", "expected 3N+1 numbers", "found 14");
    EXPECT_ERROR("period 0", "[animations]\n0 0 0 1 0 0 1 1 0 0 1 0 0\n", "scene.txt:2:25: ",
                 "period must be > 0", "found 0");
    EXPECT_ERROR("negative period", "[animations]\n0 0 0 1 0 0 1 1 0 0 1 0 -5\n",
                 "scene.txt:2:25: ", "period must be > 0", "found -5");
    EXPECT_ERROR("model follows a missing path",
                 "[animations]\n" FOUR_POINT_PATH "[models]\nm.obj 0 0 0 0 0 0 1 3 0 0\n",
                 "scene.txt:4:21: ", "animation id 3 does not exist", "0 to 0", "1 path)");
    EXPECT_ERROR("model follows a path when there is none",
                 "[models]\nm.obj 0 0 0 0 0 0 1 0 0 0\n", "scene.txt:2:21: ",
                 "animation id 0 does not exist", "no paths");
    EXPECT_ERROR("missing path reported at the line that uses it",
                 "[models]\nm.obj 0 0 0 0 0 0 1 2 0 0\n[animations]\n" FOUR_POINT_PATH
                     FOUR_POINT_PATH,
                 "scene.txt:2:21: ", "animation id 2 does not exist", "0 to 1", "2 paths");
    EXPECT_ERROR("camera move path missing", "[camera_animation]\n5 0 -1 0\n",
                 "scene.txt:2:1: ", "animation id 5 does not exist");
    EXPECT_ERROR("camera look path missing",
                 "[camera_animation]\n-1 0 7 0\n[animations]\n" FOUR_POINT_PATH,
                 "scene.txt:2:6: ", "animation id 7 does not exist");
}

static void test_line_errors(void)
{
    EXPECT_ERROR("data before any section", "1 2 3 4 5 6\n", "scene.txt:1:1: ",
                 "data line before any section");
    EXPECT_ERROR("indented data before any section", "# c\n\n  m.obj 0 0 0\n[models]\n",
                 "scene.txt:3:3: ", "data line before any section");
    EXPECT_ERROR("line of only bars", "[lights]\n | | \n", "scene.txt:2:2: ",
                 "line of only '|' characters");
    EXPECT_ERROR("line of only bars, no blanks", "[lights]\n1 1 1 1 1 1\n||\n",
                 "scene.txt:3:1: ", "only '|'");
    EXPECT_ERROR("bars before any section", "|\n", "scene.txt:1:1: ", "only '|'");
}

static void test_attached_light_errors(void)
{
    EXPECT_ERROR("section header before all attached lights",
                 "[models]\nm.obj 0 0 0 0 0 0 1 -1 0 2\n0 0 0 1 1 1\n# c\n[lights]\n",
                 "scene.txt:2:26: ", "announces 2 attached light", "only 1",
                 "section header at line 5");
    EXPECT_ERROR("end of file before all attached lights",
                 "[flat]\nm.obj 0 0 0 0 0 0 1 -1 0 3\n0 0 0 1 1 1\n\n# c\n",
                 "scene.txt:2:26: ", "announces 3", "only 1", "end of the file");
    EXPECT_ERROR("no attached light line at all", "[models]\n  m.obj 0 0 0 0 0 0 1 -1 0 1",
                 "scene.txt:2:28: ", "announces 1", "only 0");
}

static void test_instance_errors(void)
{
    EXPECT_ERROR("scale 0", "[models]\nm.obj 0 0 0 0 0 0 0 -1 0 0\n", "scene.txt:2:19: ",
                 "scale must be > 0", "found 0");
    EXPECT_ERROR("negative scale", "[flat]\nm.obj 0 0 0 0 0 0 -2 -1 0 0\n", "scene.txt:2:19: ",
                 "scale must be > 0", "found -2");
    EXPECT_ERROR("rel", "[models]\nm.obj rel 0 0 0 0 0 0 1 -1 0 0\n", "scene.txt:2:7: ",
                 "unsupported: rel (terrain-relative height)");
    EXPECT_ERROR("second camera animation in a later section",
                 "[camera_animation]\n-1 0 -1 0\n[lights]\n[camera_animation]\n-1 0 -1 0\n",
                 "scene.txt:5:1: ", "second [camera_animation] line", "first is at line 2");
    EXPECT_ERROR("second camera animation in the same section",
                 "[camera_animation]\n\n-1 0 -1 0\n-1 0 -1 0\n", "scene.txt:4:1: ",
                 "only one is allowed", "line 3");
}

static void test_section_errors(void)
{
    EXPECT_ERROR("[terrain]", "[lights]\n1 1 1 1 1 1\n[terrain]\n", "scene.txt:3:1: ",
                 "unsupported section [terrain] (heightmap terrain)");
    EXPECT_ERROR("unknown section", "  [foo]\n", "scene.txt:1:3: ", "unknown section [foo]",
                 "expected animations");
    EXPECT_ERROR("section names are case-sensitive", "[Models]\n", "scene.txt:1:1: ",
                 "unknown section [Models]");
    EXPECT_ERROR("empty section name", "[]\n", "scene.txt:1:1: ", "unknown section []");
    EXPECT_ERROR("unclosed section header", "[models\n", "scene.txt:1:1: ",
                 "expected a section header like [models]", "\"[models\"");
    EXPECT_ERROR("text after a section header", "[models] extra\n", "scene.txt:1:10: ",
                 "expected nothing after the section header", "\"extra\"");
}

static void test_camera_errors(void)
{
    EXPECT_ERROR("fov 0", "[camera]\nfov 0\n", "scene.txt:2:5: ",
                 "fov must be between 0 and 180", "found 0");
    EXPECT_ERROR("fov 180", "[camera]\nfov 180\n", "scene.txt:2:5: ", "between 0 and 180");
    EXPECT_ERROR("fov nan", "[camera]\nfov nan\n", "scene.txt:2:5: ", "not a finite number");
    EXPECT_ERROR("near 0", "[camera]\nnear 0\n", "scene.txt:2:6: ", "near must be > 0");
    EXPECT_ERROR("far below a later near", "[camera]\nfar 1\nnear 2\n", "scene.txt:2:5: ",
                 "far must be greater than near (2)", "found 1");
    EXPECT_ERROR("far equal to near", "[camera]\nnear 3\n[lights]\n[camera]\nfar 3\n",
                 "scene.txt:5:5: ", "far must be greater than near");
    EXPECT_ERROR("far below the default near", "[camera]\nfar 0.05\n", "scene.txt:2:5: ",
                 "far must be greater than near (0.1, the default)");
    EXPECT_ERROR("unknown camera key", "[camera]\nzoom 2\n", "scene.txt:2:1: ",
                 "unknown [camera] key \"zoom\"", "fov, near, far, position or look_at");
    EXPECT_ERROR("position with 2 values", "[camera]\nposition 1 2\n", "scene.txt:2:1: ",
                 "expected 4 fields (position x y z), found 3");
    EXPECT_ERROR("fov with 2 values", "[camera]\nfov 40 50\n", "scene.txt:2:8: ",
                 "expected 2 fields (fov DEGREES), found 3");
    EXPECT_ERROR("look_at word", "[camera]\nlook_at 0 y 0\n", "scene.txt:2:11: ",
                 "expected a number, found \"y\"");
}

static void test_render_errors(void)
{
    /* what the values mean is the option table's (tests/unit/test_options.c) */
    EXPECT_ERROR("ambient without a value", "[render]\nambient\n", "scene.txt:2:1: ",
                 "[render] ambient: no value");
    EXPECT_ERROR("too many values", "[render]\nbackground 1 2 3 4 5 6 7 8 9\n",
                 "scene.txt:2:28: ", "more than 8 values");
}

/* ---- files: loading and path resolution ------------------------------------------ */

/* The throw-away folder tree; everything made in it is listed so it can be removed. */
typedef struct {
    char base[64];
    char made[32][PATH_MAX];
    bool made_is_folder[32];
    int made_count;
} temp_tree;

static const char *tree_path(temp_tree *tree, const char *relative)
{
    static char path[PATH_MAX]; /* test helper only: one path in use at a time */
    snprintf(path, sizeof path, "%s/%s", tree->base, relative);
    return path;
}

static void remember(temp_tree *tree, const char *path, bool is_folder)
{
    if (tree->made_count < 32) {
        snprintf(tree->made[tree->made_count], PATH_MAX, "%s", path);
        tree->made_is_folder[tree->made_count++] = is_folder;
    }
}

static void make_folder(temp_tree *tree, const char *relative)
{
    const char *path = tree_path(tree, relative);
    if (mkdir(path, 0700) == 0)
        remember(tree, path, true);
}

static void make_file(temp_tree *tree, const char *relative, const char *content)
{
    const char *path = tree_path(tree, relative);
    FILE *file = fopen(path, "w");
    if (!file)
        return;
    fputs(content, file);
    fclose(file);
    remember(tree, path, false);
}

static void remove_tree(temp_tree *tree)
{
    for (int i = tree->made_count - 1; i >= 0; i--)
        (tree->made_is_folder[i] ? rmdir : unlink)(tree->made[i]);
    rmdir(tree->base);
}

static void test_load(temp_tree *tree)
{
    make_file(tree, "scene/load.txt", "[lights]\r\n1 2 3 4 5 6\r\n");
    char file_name[PATH_MAX];
    snprintf(file_name, sizeof file_name, "%s", tree_path(tree, "scene/load.txt"));
    em_scene scene;
    em_error err = {0};
    int status = em_scene_load(file_name, &scene, &err);
    TAP_OK(status == 0 && scene.light_count == 1 && scene.lights[0].color[2] == 6,
           "em_scene_load reads and parses a file");
    TAP_OK(status == 0 && strcmp(scene.file_path, file_name) == 0 &&
               strcmp(scene.folder, tree_path(tree, "scene")) == 0,
           "em_scene_load sets file_path and folder");
    em_scene_free(&scene);

    make_file(tree, "scene/bad.txt", "[lights]\n1 2 3\n");
    snprintf(file_name, sizeof file_name, "%s", tree_path(tree, "scene/bad.txt"));
    status = em_scene_load(file_name, &scene, &err);
    char prefix[PATH_MAX + 64];
    snprintf(prefix, sizeof prefix, "%s:2:1: ", file_name);
    check_error("em_scene_load of a bad scene", status, &scene, &err, prefix,
                (const char *const[]){"expected 6 fields", NULL});

    snprintf(file_name, sizeof file_name, "%s", tree_path(tree, "scene/absent.txt"));
    status = em_scene_load(file_name, &scene, &err);
    snprintf(prefix, sizeof prefix, "%s: cannot read: No such file or directory", file_name);
    check_error("em_scene_load of a missing file", status, &scene, &err, prefix,
                (const char *const[]){"cannot read", NULL});

    snprintf(file_name, sizeof file_name, "%s", tree_path(tree, "scene"));
    status = em_scene_load(file_name, &scene, &err);
    snprintf(prefix, sizeof prefix, "%s: cannot read: ", file_name);
    check_error("em_scene_load of a folder", status, &scene, &err, prefix,
                (const char *const[]){"Is a directory", NULL});
}

static void make_resolution_tree(temp_tree *tree)
{
    const char *folders[] = {"scene", "scene/sub", "scene/dir.obj", "work", "root1", "root2"};
    for (size_t i = 0; i < sizeof folders / sizeof folders[0]; i++)
        make_folder(tree, folders[i]);
    const char *files[] = {"scene/both.obj", "work/both.obj",  "work/cwd.obj",
                           "root2/r2.obj",   "root1/r12.obj",  "root2/r12.obj",
                           "scene/sub/win.obj", "root1/abs.obj", "work/here.obj"};
    for (size_t i = 0; i < sizeof files / sizeof files[0]; i++)
        make_file(tree, files[i], "o model\n");
}

/* Parses text as the scene file scene_file and resolves its model paths; -2 when the
 * text itself does not parse. */
static int parse_and_resolve(const char *scene_file, const char *text,
                             const char *const *roots, int root_count, em_scene *scene,
                             em_error *err)
{
    if (em_scene_parse(text, strlen(text), scene_file, scene, err) != 0)
        return -2;
    return em_scene_resolve_paths(scene, roots, root_count, err);
}

static bool resolved_is(const em_scene *scene, int index, const char *expected)
{
    const char *got = scene->instances[index].resolved_path;
    bool same = got && strcmp(got, expected) == 0;
    if (!same)
        printf("#   instance %d resolved to %s, expected %s\n", index, got ? got : "(null)",
               expected);
    return same;
}

static void test_resolution_order(temp_tree *tree, const char *const *roots)
{
    char scene_file[PATH_MAX], abs_model[PATH_MAX], text[4 * PATH_MAX];
    snprintf(scene_file, sizeof scene_file, "%s", tree_path(tree, "scene/s.txt"));
    snprintf(abs_model, sizeof abs_model, "%s", tree_path(tree, "root1/abs.obj"));
    snprintf(text, sizeof text,
             "[models]\nboth.obj 0 0 0 0 0 0 1 -1 0 0\ncwd.obj 0 0 0 0 0 0 1 -1 0 0\n"
             "r2.obj 0 0 0 0 0 0 1 -1 0 0\nr12.obj 0 0 0 0 0 0 1 -1 0 0\n"
             "sub\\win.obj 0 0 0 0 0 0 1 -1 0 0\n%s 0 0 0 0 0 0 1 -1 0 0\n",
             abs_model);
    em_scene scene;
    em_error err = {0};
    int status = parse_and_resolve(scene_file, text, roots, 2, &scene, &err);
    TAP_OK(status == 0, "every model path resolves");
    if (status != 0) {
        printf("#   message: %s\n", err.message);
        em_scene_free(&scene);
        return;
    }
    char expected[PATH_MAX];
    snprintf(expected, sizeof expected, "%s", tree_path(tree, "scene/both.obj"));
    TAP_OK(resolved_is(&scene, 0, expected), "the scene folder comes before the current folder");
    TAP_OK(resolved_is(&scene, 1, "cwd.obj"), "then the current folder");
    snprintf(expected, sizeof expected, "%s", tree_path(tree, "root2/r2.obj"));
    TAP_OK(resolved_is(&scene, 2, expected), "then the asset roots");
    snprintf(expected, sizeof expected, "%s", tree_path(tree, "root1/r12.obj"));
    TAP_OK(resolved_is(&scene, 3, expected), "asset roots in order; no doubled '/'");
    snprintf(expected, sizeof expected, "%s", tree_path(tree, "scene/sub/win.obj"));
    TAP_OK(resolved_is(&scene, 4, expected), "backslashes become slashes");
    TAP_OK(resolved_is(&scene, 5, abs_model), "an absolute path is used as it is");
    TAP_OK(strcmp(scene.instances[4].model_path, "sub\\win.obj") == 0,
           "model_path keeps what the file says");
    TAP_OK(em_scene_resolve_paths(&scene, roots, 2, &err) == 0 &&
               resolved_is(&scene, 0, tree_path(tree, "scene/both.obj")),
           "resolving twice replaces the resolved paths");
    em_scene_free(&scene);
}

static void test_resolution_errors(temp_tree *tree, const char *const *roots)
{
    char scene_file[PATH_MAX], prefix[2 * PATH_MAX], scene_place[2 * PATH_MAX],
        root_place[2 * PATH_MAX];
    snprintf(scene_file, sizeof scene_file, "%s", tree_path(tree, "scene/s.txt"));
    em_scene scene;
    em_error err = {0};
    int status = parse_and_resolve(scene_file,
                                   "[models]\nboth.obj 0 0 0 0 0 0 1 -1 0 0\n"
                                   "  missing.obj 0 0 0 0 0 0 1 -1 0 0\n",
                                   roots, 2, &scene, &err);
    snprintf(prefix, sizeof prefix, "%s:3:3: model file \"missing.obj\" not found", scene_file);
    snprintf(scene_place, sizeof scene_place, "\"%s\" (scene folder)",
             tree_path(tree, "scene/missing.obj"));
    snprintf(root_place, sizeof root_place, "\"%s\" (asset root)",
             tree_path(tree, "root2/missing.obj"));
    TAP_OK(status == -1 && err.exit_code == EM_EXIT_INPUT, "a missing model is exit code 3");
    bool matches = message_matches(err.message, prefix,
                                   (const char *const[]){scene_place,
                                                         "\"missing.obj\" (current folder)",
                                                         root_place, NULL});
    TAP_OK(matches, "not-found message names the line, the path and every place tried");
    if (!matches)
        printf("#   message: %s\n", err.message);
    em_scene_free(&scene);

    status = parse_and_resolve(scene_file, "[flat]\ndir.obj 0 0 0 0 0 0 1 -1 0 0\n",
                               NULL, 0, &scene, &err);
    snprintf(prefix, sizeof prefix, "%s:2:1: model file \"dir.obj\" not found", scene_file);
    TAP_OK(status == -1 && strncmp(err.message, prefix, strlen(prefix)) == 0 &&
               !strstr(err.message, "asset root"),
           "a folder is not a model file; no roots, none listed");
    em_scene_free(&scene);

    status = parse_and_resolve("s.txt", "[models]\nnone.obj 0 0 0 0 0 0 1 -1 0 0\n",
                               NULL, 0, &scene, &err);
    TAP_OK(status == -1 && strstr(err.message, "s.txt:2:1: ") == err.message &&
               strstr(err.message, "\"none.obj\" (scene folder)") &&
               !strstr(err.message, "current folder"),
           "a scene in the current folder lists that folder once");
    em_scene_free(&scene);

    status = parse_and_resolve("s.txt", "[models]\nhere.obj 0 0 0 0 0 0 1 -1 0 0\n",
                               NULL, 0, &scene, &err);
    TAP_OK(status == 0 && resolved_is(&scene, 0, "here.obj"),
           "a scene named without a folder resolves in the current folder");
    em_scene_free(&scene);
}

static void test_path_resolution(void)
{
    temp_tree tree = {.made_count = 0};
    snprintf(tree.base, sizeof tree.base, "/tmp/emerald-test-scene-XXXXXX");
    if (!mkdtemp(tree.base)) {
        TAP_OK(false, "mkdtemp under /tmp");
        return;
    }
    char saved_cwd[PATH_MAX];
    bool have_cwd = getcwd(saved_cwd, sizeof saved_cwd) != NULL;
    make_resolution_tree(&tree);
    test_load(&tree);
    char root1[PATH_MAX], root2[PATH_MAX];
    snprintf(root1, sizeof root1, "%s", tree_path(&tree, "root1/")); /* trailing slash */
    snprintf(root2, sizeof root2, "%s", tree_path(&tree, "root2"));
    const char *const roots[] = {root1, root2};
    TAP_OK(chdir(tree_path(&tree, "work")) == 0, "enter the current folder of the test");
    test_resolution_order(&tree, roots);
    test_resolution_errors(&tree, roots);
    if (have_cwd && chdir(saved_cwd) != 0)
        printf("# could not return to %s\n", saved_cwd);
    remove_tree(&tree);
}

int main(void)
{
    test_full_scene();
    test_defaults_absent();
    test_bar_decoration();
    test_tabs();
    test_crlf();
    test_comments_and_blank_lines();
    test_repeated_sections();
    test_attached_lights();
    test_models_flat_abs();
    test_forward_references();
    test_number_spellings();
    test_camera_settings();
    test_folder_names();
    test_number_errors();
    test_integer_errors();
    test_field_count_errors();
    test_path_errors();
    test_line_errors();
    test_attached_light_errors();
    test_instance_errors();
    test_section_errors();
    test_camera_errors();
    test_render_errors();
    test_path_resolution();
    return tap_done();
}
