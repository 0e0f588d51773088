/* fuzz_framespec: libFuzzer target for the -f/--frames parser. The input is the spec
 * (up to its first NUL byte); a spec that parses must list frames that em_frame_spec_at
 * can walk, each one in 0..EM_MAX_FRAME, and -1 past the end. A failed parse must say
 * why. Any broken rule aborts, which the fuzzer (and the replay test) reports. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "framespec.h"

/* Indices tried per spec: a spec may list 1e8 frames, far too many to walk each time. */
#define SAMPLED_INDICES 64

static void check_frames(const em_frame_spec *spec)
{
    if (spec->range_count < 1 || spec->frame_count < 1)
        abort();
    for (long i = 0; i < SAMPLED_INDICES; i++) {
        long index = i < SAMPLED_INDICES - 1 ? spec->frame_count * i / (SAMPLED_INDICES - 1)
                                             : spec->frame_count - 1;
        long frame = em_frame_spec_at(spec, index);
        if (frame < 0 || frame > EM_MAX_FRAME)
            abort();
    }
    if (em_frame_spec_at(spec, spec->frame_count) != -1)
        abort();
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *text = malloc(size + 1);
    if (!text)
        return 0;
    memcpy(text, data, size);
    text[size] = '\0';
    em_frame_spec spec;
    char message[256] = "";
    if (em_frame_spec_parse(text, &spec, message, sizeof message) == 0)
        check_frames(&spec);
    else if (message[0] == '\0')
        abort();
    em_frame_spec_free(&spec);
    free(text);
    return 0;
}
