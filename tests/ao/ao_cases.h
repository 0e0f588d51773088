/* ao_cases: the scenes AO is measured on (issue 13) and one measurement of a case: the
 * real binary ($EMERALD) renders the G-buffer and AO into an EXR file, the reference is
 * ray traced from that G-buffer, and the metrics compare the two. */
#ifndef EM_AO_CASES_H
#define EM_AO_CASES_H

#include "ao_reference.h"

typedef struct {
    const char *name;
    const char *scene; /* relative to the repository root */
    long frame;
    float radius;      /* --ssao-radius */
} ao_case;

extern const ao_case AO_CASES[];
extern const int AO_CASE_COUNT;

/* Real assets, measured by `make ao-check` only with AO_REAL=1 (their reference takes
 * minutes): no target is set on them. */
extern const ao_case AO_REAL_CASES[];
extern const int AO_REAL_CASE_COUNT;

/* Renders case c with --ao `method` at width x height into folder and reads it back.
 * 0 or -1 (message printed). */
int ao_case_render(const ao_case *c, const char *method, int width, int height,
                   const char *folder, ao_gbuffer *g);

/* The same with --ssao-resolution `resolution` (full or half). */
int ao_case_render_at(const ao_case *c, const char *method, const char *resolution, int width,
                      int height, const char *folder, ao_gbuffer *g);

/* The case's triangles and the reference image of g (width * height floats). */
int ao_case_reference(const ao_case *c, const ao_gbuffer *g, int rays, float *reference);

#endif
