/* path: `emerald path SCENE --dump FILE.csv`: the camera of every frame as CSV, computed
 * exactly as `emerald render` places it, without any GL work. */
#include <stdio.h>
#include <string.h>

#include "commands.h"
#include "emerald.h"
#include "request.h"

static const char PATH_HELP[] =
    "Usage: emerald path SCENE|MODEL --dump FILE.csv [options]\n"
    "\n"
    "Writes the camera position and target of every frame as CSV (frame, time, position\n"
    "x, y, z, target x, y, z), so a path can be plotted or checked before rendering.\n"
    "Takes the camera options of 'emerald render'. FILE '-' is standard output.\n";

static const char PATH_FOOTER[] =
    "\n"
    "Exit status: 0 done, 2 usage error, 3 bad scene/model, 4 cannot write the file.\n";

static void write_rows(FILE *file, em_world *world, const em_frame_spec *frames)
{
    fputs("frame,time,position_x,position_y,position_z,target_x,target_y,target_z\n", file);
    for (long i = 0; i < frames->frame_count; i++) {
        em_frame_info c;
        em_world_evaluate(world, em_frame_spec_at(frames, i), &c);
        fprintf(file, "%ld,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", c.frame, c.time,
                c.camera_position[0], c.camera_position[1], c.camera_position[2],
                c.camera_target[0], c.camera_target[1], c.camera_target[2]);
    }
}

/* Written to a temporary name and renamed, like frames. */
static int dump(const char *path, em_world *world, const em_frame_spec *frames)
{
    if (strcmp(path, "-") == 0) {
        write_rows(stdout, world, frames);
        return fflush(stdout) == 0 ? 0 : EM_EXIT_OUTPUT;
    }
    em_error err = {0};
    em_atomic_file file;
    if (em_atomic_open(&file, path, "w", &err) == 0) {
        write_rows(file.file, world, frames);
        if (em_atomic_close(&file, true, &err) == 0)
            return 0;
    }
    em_error_print(&err);
    return err.exit_code;
}

int em_command_path(int argc, char **argv)
{
    em_request request;
    int status = em_request_parse("path", PATH_HELP, PATH_FOOTER, argc, argv, &request);
    if (status >= 0)
        return status;
    em_frame_spec frames;
    em_world *world;
    em_render_options options;
    if ((status = em_request_load(&request, &frames, &world, &options)))
        return status;
    status = dump(request.dump_path, world, &frames);
    em_world_destroy(world);
    em_frame_spec_free(&frames);
    return status;
}
