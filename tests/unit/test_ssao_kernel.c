/* The SSAO program's kernel source (em_programs_set_ssao_kernel) holds the kernel of
 * ssao_kernel.h bit for bit: every sample, in order, read back from the GLSL text as the
 * shader compiler reads a float literal, equals the generated float, and the largest
 * kernel fits the source buffer whole. A kernel printed with fewer digits, a sample
 * dropped or the array cut short fails here; the images themselves would pass the
 * goldens' tolerance. */
#include <stdlib.h>
#include <string.h>

#include "programs.h"
#include "ssao_kernel.h"
#include "tap.h"

/* Parses "vec3(x, y, z)" at *text into xyz and moves past it; false when it is not one. */
static bool read_vec3(const char **text, float xyz[3])
{
    const char *at = *text;
    if (strncmp(at, "vec3(", 5) != 0)
        return false;
    at += 5;
    for (int c = 0; c < 3; c++) {
        char *end;
        xyz[c] = strtof(at, &end);
        if (end == at)
            return false;
        at = end;
        const char *separator = c < 2 ? ", " : ")";
        if (strncmp(at, separator, strlen(separator)) != 0)
            return false;
        at += strlen(separator);
    }
    *text = at;
    return true;
}

/* The number of samples of source that equal kernel[i] bit for bit, in order; -1 when
 * the text around them is not the expected declaration. */
static int samples_matching(const char *source, const float (*kernel)[3], int count)
{
    char head[128];
    snprintf(head, sizeof head,
             "#define EM_SSAO_SAMPLES %d\nconst vec3 EM_SSAO_KERNEL[%d] = vec3[%d](", count,
             count, count);
    if (strncmp(source, head, strlen(head)) != 0)
        return -1;
    const char *at = source + strlen(head);
    int matching = 0;
    for (int i = 0; i < count; i++) {
        if (i > 0) {
            if (strncmp(at, ", ", 2) != 0)
                return matching;
            at += 2;
        }
        float xyz[3];
        if (!read_vec3(&at, xyz) || memcmp(xyz, kernel[i], sizeof xyz) != 0)
            return matching;
        matching++;
    }
    return strcmp(at, ");\n") == 0 ? matching : -1;
}

static void check_kernel(em_programs *programs, int count)
{
    float kernel[EM_MAX_SSAO_SAMPLES][3], noise[EM_SSAO_NOISE_SIZE * EM_SSAO_NOISE_SIZE][3];
    em_ssao_generate(count, kernel, noise);
    em_programs_set_ssao_kernel(programs, kernel, count);
    int matching = samples_matching(programs->ssao_kernel_library, kernel, count);
    TAP_OK(matching == count, "a %d-sample kernel is in the SSAO source whole, bit for bit "
                              "(%d samples match)", count, matching);
}

int main(void)
{
    em_programs *programs = calloc(1, sizeof *programs);
    if (!programs)
        return 1;
    em_programs_init(programs);
    check_kernel(programs, 1);
    check_kernel(programs, 16);
    check_kernel(programs, 37);
    check_kernel(programs, EM_MAX_SSAO_SAMPLES);
    free(programs);
    return tap_done();
}
