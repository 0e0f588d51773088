/* path: `emerald path SCENE --dump FILE.csv`: the camera of every frame as CSV, computed
 * exactly as `emerald render` places it, without any GL work. */
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "commands.h"
#include "job.h"

static void write_rows(FILE *file, em_job *job)
{
    fputs("frame,time,position_x,position_y,position_z,target_x,target_y,target_z\n", file);
    for (long i = 0; i < job->frames.frame_count; i++) {
        long frame = em_frame_spec_at(&job->frames, i);
        em_frame_evaluate(&job->state, &job->scene, &job->assets, &job->camera, &job->options,
                          frame);
        const em_camera *c = &job->state.camera;
        fprintf(file, "%ld,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", frame, job->state.time,
                c->position[0], c->position[1], c->position[2], c->target[0], c->target[1],
                c->target[2]);
    }
}

/* Written to a temporary name and renamed, like frames. */
static int dump(const char *path, em_job *job)
{
    if (strcmp(path, "-") == 0) {
        write_rows(stdout, job);
        return fflush(stdout) == 0 ? 0 : EM_EXIT_OUTPUT;
    }
    char temporary[4200];
    snprintf(temporary, sizeof temporary, "%s.tmp%ld", path, (long)getpid());
    FILE *file = fopen(temporary, "w");
    if (!file) {
        fprintf(stderr, "emerald: error: %s: cannot write: %s\n", path, strerror(errno));
        return EM_EXIT_OUTPUT;
    }
    write_rows(file, job);
    int failed = ferror(file);
    failed |= fclose(file) != 0;
    if (failed || rename(temporary, path) != 0) {
        fprintf(stderr, "emerald: error: %s: cannot write: %s\n", path, strerror(errno));
        remove(temporary);
        return EM_EXIT_OUTPUT;
    }
    return 0;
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
