/* ao_cases: the measured scenes and the render + reference of one case (ao_cases.h). */
#include "ao_cases.h"

#include <stdio.h>
#include <stdlib.h>
#include <sys/wait.h>

const ao_case AO_CASES[] = {
    {"cube on a floor", "tests/ao/cube.txt", 0, 0.5f},
    {"sphere on a floor", "tests/ao/sphere.txt", 0, 0.75f},
    {"figure (wuson)", "tests/ao/figure.txt", 0, 1.2f},
    {"demo frame 0", "scenes/demo.txt", 0, 5.0f},
};
const int AO_CASE_COUNT = sizeof AO_CASES / sizeof AO_CASES[0];

const ao_case AO_REAL_CASES[] = {
    /* inside the atrium, normal-mapped, the scene's own radius */
    {"sponza atrium", "bench/sponza.txt", 0, 0.6f},
};
const int AO_REAL_CASE_COUNT = sizeof AO_REAL_CASES / sizeof AO_REAL_CASES[0];

int ao_case_render(const ao_case *c, const char *method, int width, int height,
                   const char *folder, ao_gbuffer *g)
{
    return ao_case_render_at(c, method, "full", width, height, folder, g);
}

int ao_case_render_at(const ao_case *c, const char *method, const char *resolution, int width,
                      int height, const char *folder, ao_gbuffer *g)
{
    const char *emerald = getenv("EMERALD");
    char path[1024], command[4096];
    snprintf(path, sizeof path, "%s/ao-%s-%s.exr", folder, method, resolution);
    snprintf(command, sizeof command,
             "'%s' render '%s' -f %ld -s %dx%d --ao %s --ssao-resolution %s --ssao-radius %g "
             "-q --exr-float --aov position,normal,depth,ssao,ssao-raw -o '%s'",
             emerald && *emerald ? emerald : "./emerald", c->scene, c->frame, width, height,
             method, resolution, (double)c->radius, path);
    int status = system(command);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        fprintf(stderr, "ao_cases: failed: %s\n", command);
        return -1;
    }
    return ao_gbuffer_read(path, g);
}

int ao_case_reference(const ao_case *c, const ao_gbuffer *g, int rays, float *reference)
{
    ao_mesh mesh;
    if (ao_mesh_from_scene(c->scene, c->frame, &mesh))
        return -1;
    ao_reference_image(&mesh, g, c->radius, rays, reference);
    ao_mesh_free(&mesh);
    return 0;
}
