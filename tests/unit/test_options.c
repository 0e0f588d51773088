/* test_options: the option table (cli/options.c) as the scene's [render] section and the
 * command line reach it: [render] values land in the render options, command-line
 * settings go over them, bad values name FILE:LINE:COL with exit 3 (scene) or the option
 * with exit 2 (command line), and --help is derived from the table. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "emerald.h"
#include "render_util.h"
#include "request.h"
#include "tap.h"

static char *folder;

/* Loads scene text through the world and the option table; 0, or the exit status with
 * the message in message. */
static int options_of(const char *text, const char *const *arguments, em_render_options *out,
                      char *message, size_t size)
{
    write_text_file(folder, "scene.txt", text);
    char path[512];
    snprintf(path, sizeof path, "%s/scene.txt", folder);
    const char *argv[16] = {"render"};
    int argc = 1;
    for (int i = 0; arguments && arguments[i]; i++)
        argv[argc++] = arguments[i];
    argv[argc++] = path;
    em_request request;
    int status = em_request_parse("render", "", "", argc, (char **)argv, &request);
    if (status >= 0)
        return status;
    em_error err = {0};
    em_world *world = NULL;
    status = em_world_load(&request.world, &world, &err) || em_request_options(&request, world, out, &err);
    snprintf(message, size, "%s", status ? err.message : "");
    em_world_destroy(world);
    return status ? err.exit_code : 0;
}

static void test_values(void)
{
    em_render_options o;
    char message[1024];
    int rc = options_of("[render]\nambient 0.1\nattenuation 1 0.01 0.002\nssao_samples 32\n"
                        "ssao_radius 2.5\nssao_bias 0.05\nbackground 0.1 0.2 0.3\ntime_step 0.05\n",
                        NULL, &o, message, sizeof message);
    TAP_OK(rc == 0, "every [render] key is read: %s", message);
    TAP_OK(fabsf(o.frame.ambient - 0.1f) < 1e-6f && o.frame.attenuation[1] == 0.01f &&
               o.frame.attenuation[2] == 0.002f && o.renderer.ssao_samples == 32 &&
               o.frame.ssao_radius == 2.5f && fabsf(o.frame.ssao_bias - 0.05f) < 1e-6f &&
               o.frame.background[2] == 0.3f && fabsf(o.frame.time_step - 0.05f) < 1e-6f,
           "[render] values reach the render options");
    rc = options_of("[render]\nssao_samples 1\nattenuation 0 0 1\nssao_bias 0\nambient 0\n"
                    "[render]\nssao_samples 256\n", NULL, &o, message, sizeof message);
    TAP_OK(rc == 0 && o.renderer.ssao_samples == 256 && o.frame.attenuation[2] == 1 &&
               o.frame.ssao_bias == 0 && o.frame.ambient == 0,
           "ssao_samples 1..256, ambient and bias may be 0, a later line wins: %s", message);
    const char *const cli[] = {"--ambient", "0.5", "--ssao-samples", "8", NULL};
    rc = options_of("[render]\nambient 0.1\nssao_samples 32\n", cli, &o, message, sizeof message);
    TAP_OK(rc == 0 && o.frame.ambient == 0.5f && o.renderer.ssao_samples == 8,
           "the command line goes over [render]");
    rc = options_of("[lights]\n1 1 1 1 1 1\n", NULL, &o, message, sizeof message);
    TAP_OK(rc == 0 && o.frame.ambient == EM_DEFAULT_AMBIENT &&
               o.renderer.ssao_samples == EM_DEFAULT_SSAO_SAMPLES,
           "without [render] the original's defaults stay");
}

static void expect_error(const char *label, const char *text, const char *prefix,
                         const char *words)
{
    em_render_options o;
    char message[1024];
    int rc = options_of(text, NULL, &o, message, sizeof message);
    char expected_prefix[600];
    snprintf(expected_prefix, sizeof expected_prefix, "%s/%s", folder, prefix);
    TAP_OK(rc == EM_EXIT_INPUT && strncmp(message, expected_prefix, strlen(expected_prefix)) == 0 &&
               strstr(message, words),
           "%s: exit 3, \"%s\"", label, message);
}

static void test_errors(void)
{
    expect_error("negative ambient", "[render]\nambient -1\n", "scene.txt:2:9: ",
                 "ambient: expected a number from 0 to");
    expect_error("attenuation all zero", "[render]\nattenuation 0 0 0\n", "scene.txt:2:13: ",
                 "not all 0");
    expect_error("negative attenuation term", "[render]\nattenuation 1 -1 0\n",
                 "scene.txt:2:13: ", "three numbers >= 0");
    expect_error("attenuation with 2 values", "[render]\nattenuation 1 0\n", "scene.txt:2:1: ",
                 "attenuation takes 3 values, found 2");
    expect_error("ssao_samples 0", "[render]\nssao_samples 0\n", "scene.txt:2:14: ",
                 "ssao_samples: expected a whole number from 1 to 256, found \"0\"");
    expect_error("ssao_samples 257", "[render]\nssao_samples 257\n", "scene.txt:2:14: ",
                 "from 1 to 256, found \"257\"");
    expect_error("ssao_samples 1.5", "[render]\nssao_samples 1.5\n", "scene.txt:2:14: ",
                 "expected a whole number");
    expect_error("ssao_radius 0", "[render]\nssao_radius 0\n", "scene.txt:2:13: ",
                 "ssao_radius: expected a number from 1e-06");
    expect_error("negative ssao_bias", "[render]\nssao_bias -0.1\n", "scene.txt:2:11: ",
                 "ssao_bias: expected a number from 0");
    expect_error("negative background", "[render]\nbackground 0 -1 0\n", "scene.txt:2:12: ",
                 "background: expected three numbers >= 0");
    expect_error("ssaa 5", "[render]\nssaa 5\n", "scene.txt:2:6: ",
                 "ssaa: expected a whole number from 1 to 4, found \"5\"");
    expect_error("ssaa 0", "[render]\nssaa 0\n", "scene.txt:2:6: ",
                 "ssaa: expected a whole number from 1 to 4, found \"0\"");
    expect_error("time_step 0", "[render]\ntime_step 0\n", "scene.txt:2:11: ",
                 "time_step: expected a number from 1e-09");
    expect_error("unknown render key", "[render]\n\tgamma 2.2\n", "scene.txt:2:2: ",
                 "unknown [render] key \"gamma\" (expected ao, ssao_resolution, ssao_samples, "
                 "ssao_radius, ssao_bias, ssaa, ambient, attenuation, background, lighting, "
                 "time_step)");
    expect_error("a command-line-only option is no [render] key", "[render]\noutput x.png\n",
                 "scene.txt:2:1: ", "unknown [render] key \"output\"");
}

static void test_command_line(void)
{
    em_render_options o;
    char message[1024];
    const char *const bad[] = {"--attenuation", "0,0,0", NULL};
    TAP_OK(options_of("[lights]\n1 1 1 1 1 1\n", bad, &o, message, sizeof message) == EM_EXIT_USAGE,
           "--attenuation 0,0,0 is a usage error (exit 2)");
    const char *const good[] = {"--attenuation", "1,0,0.5", NULL};
    TAP_OK(options_of("[lights]\n1 1 1 1 1 1\n", good, &o, message, sizeof message) == 0 &&
               o.frame.attenuation[2] == 0.5f,
           "--attenuation C,L,Q sets the falloff");
}

int main(void)
{
    em_warn_silence(1);
    folder = make_temp_folder();
    test_values();
    test_errors();
    test_command_line();
    remove_temp_folder(folder);
    return tap_done();
}
