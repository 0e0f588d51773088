/* path: `emerald path SCENE --dump FILE.csv`: the camera of every frame as CSV, computed
 * exactly as `emerald render` places it, without any GL work. */
#include <stdio.h>
#include <string.h>

#include "commands.h"
#include "job.h"
#include "output_file.h"
#include "shortest_float.h"

/* Each number the shortest text that reads back to the same float: 0.1, not
 * 0.100000001. */
static void write_rows(FILE *file, em_job *job)
{
    fputs("frame,time,position_x,position_y,position_z,target_x,target_y,target_z\n", file);
    for (long i = 0; i < job->frames.frame_count; i++) {
        long frame = em_frame_spec_at(&job->frames, i);
        em_frame_evaluate(&job->state, &job->scene, &job->assets, &job->camera, &job->options,
                          frame);
        const em_camera *c = &job->state.camera;
        const float values[7] = {(float)job->state.time, c->position[0], c->position[1],
                                 c->position[2], c->target[0], c->target[1], c->target[2]};
        fprintf(file, "%ld", frame);
        for (int v = 0; v < 7; v++) {
            char text[32];
            em_format_shortest_float(values[v], text, sizeof text);
            fprintf(file, ",%s", text);
        }
        fputc('\n', file);
    }
}

/* Written to a temporary name and renamed, like frames; folders are created. */
static int dump(const char *path, em_job *job)
{
    if (strcmp(path, "-") == 0) {
        write_rows(stdout, job);
        return fflush(stdout) == 0 ? 0 : EM_EXIT_OUTPUT;
    }
    em_output_file out;
    int status = em_output_file_open(&out, path);
    if (status)
        return status;
    write_rows(out.file, job);
    return em_output_file_close(&out, true);
}

int em_command_path(int argc, char **argv)
{
    em_render_request request;
    int status = em_render_parse_arguments("path", argc, argv, &request);
    if (status >= 0)
        return status;
    em_job job;
    if ((status = em_job_prepare(&request, &job)))
        return status;
    status = dump(request.dump_path, &job);
    em_job_free(&job);
    return status;
}
