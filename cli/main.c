/* main: dispatches `emerald COMMAND ...` to the subcommands, and --help / --version. */
#include <stdio.h>
#include <string.h>

#include "args.h"
#include "commands.h"
#include "error.h"

static const char MAIN_HELP[] =
    "Usage: emerald COMMAND [options]\n"
    "\n"
    "A headless batch renderer for Emerald Engine scenes: deferred shading with SSAO on an\n"
    "EGL context without a window, PNG frames out.\n"
    "\n"
    "Commands:\n"
    "  render SCENE   render frames of a scene to image files\n"
    "  info SCENE     list what a scene holds: models, meshes, triangles, lights, paths\n"
    "  path SCENE     write the camera position and target of every frame as CSV\n"
    "  sweep SCENE    time every combination of render option values (CSV)\n"
    "  compare A B    compare two images (PNG, EXR): error metrics, pass/fail thresholds\n"
    "\n"
    "  -h, --help     show this help ('emerald COMMAND --help' for a command's options)\n"
    "      --version  print the version\n"
    "\n"
    "Exit status: 0 success, 2 usage error, 3 bad input, 4 output error, 5 no usable\n"
    "OpenGL context. See emerald(1) and emerald-scene(5).\n";

int main(int argc, char **argv)
{
    if (argc < 2) {
        fputs(MAIN_HELP, stderr);
        return EM_EXIT_USAGE;
    }
    const char *command = argv[1];
    if (strcmp(command, "--help") == 0 || strcmp(command, "-h") == 0 ||
        strcmp(command, "help") == 0) {
        fputs(MAIN_HELP, stdout);
        return 0;
    }
    if (strcmp(command, "--version") == 0) {
        printf("emerald %s\n", EM_VERSION);
        return 0;
    }
    if (strcmp(command, "render") == 0)
        return em_command_render(argc - 1, argv + 1);
    if (strcmp(command, "info") == 0)
        return em_command_info(argc - 1, argv + 1);
    if (strcmp(command, "path") == 0)
        return em_command_path(argc - 1, argv + 1);
    if (strcmp(command, "sweep") == 0)
        return em_command_sweep(argc - 1, argv + 1);
    if (strcmp(command, "compare") == 0)
        return em_command_compare(argc - 1, argv + 1);
    fprintf(stderr, "emerald: error: unknown command \"%s\"\n", command);
    fputs(MAIN_HELP, stderr);
    return EM_EXIT_USAGE;
}
