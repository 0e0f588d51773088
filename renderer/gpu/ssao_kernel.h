/* ssao_kernel: the SSAO sample kernel and rotation noise, from emerald's own fixed
 * generator so that frames are reproducible on every machine and compiler (the
 * original used std::default_random_engine, whose sequence depends on the library).
 *
 * Generator: xorshift32 (x ^= x << 13; x ^= x >> 17; x ^= x << 5) seeded with
 * EM_SSAO_SEED; a uniform float in [0, 1) is (x >> 8) / 2^24. Kernel sample i: a point
 * (2a-1, 2b-1, c) normalised, times d, times lerp(0.1, 1, (i/n)^2), with a, b, c, d four
 * consecutive draws. Noise: 16 vectors (2a-1, 2b-1, 0) drawn after the kernel. */
#ifndef EM_SSAO_KERNEL_H
#define EM_SSAO_KERNEL_H

#define EM_SSAO_SEED 0x2545F491u
#define EM_SSAO_NOISE_SIZE 4

/* Fills kernel[0..count-1] and noise[0..15]. */
void em_ssao_generate(int count, float (*kernel)[3], float (*noise)[3]);

#endif
