/* image: comparing images (`emerald compare`, the golden suite): choosing the channels to
 * compare, the difference metrics (MAE, max, RMSE, PSNR, SSIM, pixels over a threshold)
 * and the heat map of the per-pixel difference. The images are emerald.h's em_image
 * (em_image_load reads PNG and EXR files). No GL here. */
#ifndef EM_IMAGE_H
#define EM_IMAGE_H

#include <stdbool.h>

#include "emerald.h"


#define EM_IMAGE_MAX_COMPARE 128

/* The channels to compare: a[i] in one image against b[i] in the other. */
typedef struct {
    int count;
    int a[EM_IMAGE_MAX_COMPARE], b[EM_IMAGE_MAX_COMPARE];
} em_channel_pairs;

/* Chooses the channels to compare. list NULL: R,G,B (and A when both have it) if both
 * images have R, G and B, else every channel of a that b has too, in a's order.
 * Otherwise a comma-separated list whose items are channel names ("Z") or group
 * prefixes ("N" is every channel of a named N.*, e.g. N.X,N.Y,N.Z). Errors:
 * EM_EXIT_INPUT for a size mismatch, an item neither image has, a channel that only
 * one image has, or no common channel; EM_EXIT_USAGE for an empty item. */
int em_image_pair_channels(const em_image *a, const em_image *b, const char *list,
                           em_channel_pairs *pairs, em_error *err);

typedef struct {
    long pixels;
    double mean_abs;      /* mean of |a - b| over all pixels and compared channels */
    double max_abs;       /* the largest |a - b| */
    int max_x, max_y;     /* where it is (the first in scan order) ... */
    int max_channel;      /* ... and its channel, an index into a */
    double rmse;          /* sqrt(mean of (a - b)^2) */
    double psnr;          /* 10 log10(1 / MSE), peak 1.0; INFINITY when identical */
    double ssim;          /* mean SSIM of the compared channels, see em_image_ssim */
    float *pixel_max;     /* width * height: the largest |a - b| over the channels */
} em_image_diff;

/* Compares the paired channels of a and b (sizes must match: em_image_pair_channels
 * checks). A NaN against a NaN counts as equal, a NaN against a number as an infinite
 * difference, and so do infinities of opposite sign. Errors: EM_EXIT_INPUT (memory). */
int em_image_compare(const em_image *a, const em_image *b, const em_channel_pairs *pairs,
                     em_image_diff *diff, em_error *err);

/* Pixels whose largest channel difference is more than threshold. */
long em_image_count_over(const em_image_diff *diff, double threshold);

void em_image_diff_free(em_image_diff *diff);

/* SSIM (Wang, Bovik, Sheikh, Simoncelli 2004) of two planes: an 11x11 Gaussian window
 * (sigma 1.5) at every position where it fits in the image, constants
 * C1 = (0.01 L)^2 and C2 = (0.03 L)^2 with L = 1, the mean over the windows. On an image
 * narrower or lower than 11 pixels the window is the middle of the kernel that fits,
 * renormalised. Values are not clamped. Returns NAN when memory runs out. */
double em_image_ssim(const float *x, const float *y, int width, int height);

/* The colour of a per-pixel difference d in the heat map, as 8-bit RGB: black for 0;
 * 0 < d <= threshold from dark to full blue (brighter nearer the threshold); above the
 * threshold red, through yellow, to white at top (the max error). */
void em_image_heat_color(double d, double threshold, double top, unsigned char rgb[3]);

/* Writes the heat map of diff->pixel_max (top = diff->max_abs) to path as an 8-bit RGB
 * PNG, atomically, creating its folders. Errors: EM_EXIT_OUTPUT. */
int em_image_write_heat_map(const char *path, const em_image_diff *diff, int width,
                            int height, double threshold, em_error *err);

#endif
