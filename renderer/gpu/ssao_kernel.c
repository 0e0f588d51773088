/* ssao_kernel: emerald's fixed, documented SSAO sample generator. */
#include "ssao_kernel.h"

#include <math.h>
#include <stdint.h>

static float next_uniform(uint32_t *state)
{
    uint32_t x = *state;
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    *state = x;
    return (float)(x >> 8) / 16777216.0f;
}

void em_ssao_generate(int count, float (*kernel)[3], float (*noise)[3])
{
    uint32_t state = EM_SSAO_SEED;
    for (int i = 0; i < count; i++) {
        float x = next_uniform(&state) * 2.0f - 1.0f;
        float y = next_uniform(&state) * 2.0f - 1.0f;
        float z = next_uniform(&state);
        float length = sqrtf(x * x + y * y + z * z);
        if (length < 1e-6f) { /* all but impossible; keep the sample on the normal */
            x = y = 0;
            z = length = 1;
        }
        float fraction = (float)i / (float)count;
        float scale = next_uniform(&state) * (0.1f + 0.9f * fraction * fraction);
        kernel[i][0] = x / length * scale;
        kernel[i][1] = y / length * scale;
        kernel[i][2] = z / length * scale;
    }
    for (int i = 0; i < EM_SSAO_NOISE_SIZE * EM_SSAO_NOISE_SIZE; i++) {
        noise[i][0] = next_uniform(&state) * 2.0f - 1.0f;
        noise[i][1] = next_uniform(&state) * 2.0f - 1.0f;
        noise[i][2] = 0.0f;
    }
}
