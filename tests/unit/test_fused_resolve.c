/* test_fused_resolve: where a frame keeps no HDR image (PNG files without --ssaa), the
 * lighting and flat passes tone-map into the output target themselves and the resolve
 * pass is skipped (gpu/passes.c, lighting_resolves). That must give the bytes of the
 * separate resolve pass: each look (tone mappings, exposures, transfer functions, HDR
 * values the RGBA16F target stores as subnormals or clamps, a transparent background, 8
 * and 16 bits) and each lighting program (fragment, tiled, half-size AO) renders the
 * demo both ways, its flat markers in view, and the outputs are compared byte for byte. */
#include <stdlib.h>
#include <string.h>

#include "batch.h"
#include "job.h"
#include "tap.h"

#define WIDTH 160
#define HEIGHT 90

typedef struct {
    const char *name;
    void (*change)(em_frame_params *params);
} look;

static void as_is(em_frame_params *params)
{
    (void)params;
}

static void aces_brighter(em_frame_params *params)
{
    params->tonemap = EM_TONEMAP_ACES;
    params->exposure = 1.5f;
}

static void reinhard_darker(em_frame_params *params)
{
    params->tonemap = EM_TONEMAP_REINHARD;
    params->exposure = -0.7f;
}

/* every light and the ambient 10^-5 as bright, scaled back up by 2^14 in linear values:
 * HDR values below 2^-14, which the RGBA16F target stores as subnormals */
static void faint_linear_brighter(em_frame_params *params)
{
    params->srgb = false;
    for (int i = 0; i < 3; i++)
        params->attenuation[i] *= 1e5f;
    params->ambient *= 1e-5f;
    params->light_cutoff = 1e-9f; /* the default would cut every light off */
    params->exposure = 14.0f;
}

/* every light 10^6 as bright, scaled back down by 2^-17: HDR values above 65504, the
 * largest the RGBA16F target stores */
static void glaring_linear_darker(em_frame_params *params)
{
    params->srgb = false;
    for (int i = 0; i < 3; i++)
        params->attenuation[i] *= 1e-6f;
    params->exposure = -17.0f;
}

static void transparent_background(em_frame_params *params)
{
    params->transparent = true;
    params->background[0] = 0.3f;
    params->background[1] = 0.1f;
    params->background[2] = 0.05f;
}

static void tiled(em_frame_params *params)
{
    params->lighting = EM_LIGHTING_TILED;
}

static void half_ao(em_frame_params *params)
{
    params->ao_resolution = EM_AO_HALF;
}

static const look LOOKS[] = {
    {"the defaults (fragment lighting)", as_is},
    {"ACES at +1.5 stops", aces_brighter},
    {"Reinhard at -0.7 stops", reinhard_darker},
    {"faint light in linear values at +14 stops", faint_linear_brighter},
    {"glaring light in linear values at -17 stops", glaring_linear_darker},
    {"a transparent background", transparent_background},
    {"the tiled lighting", tiled},
    {"half-size AO", half_ao},
};

static int load(em_world **world, em_render_options *options, int bit_depth)
{
    em_world_desc desc = {.input_path = "scenes/demo.txt", .quiet = true};
    em_error err = {0};
    if (em_world_load(&desc, world, &err))
        return -1;
    em_world_default_options(*world, options);
    options->renderer.width = WIDTH;
    options->renderer.height = HEIGHT;
    options->renderer.bit_depth = bit_depth;
    return em_world_prepare(*world, options, &err);
}

/* Renders the frame placed last with or without keeping the HDR image; the output into
 * pixels. Returns whether the lighting pass resolved. */
static bool render(em_renderer *renderer, em_world *world, const em_frame_params *params,
                   bool need_hdr, void *pixels)
{
    em_pass_inputs inputs = {&world->scene, &world->assets, &world->state, params, false,
                             false, need_hdr};
    em_pipeline_render(&renderer->pipeline, &inputs, NULL);
    em_pipeline_read_output(&renderer->pipeline, pixels);
    return renderer->pipeline.lighting_resolved;
}

static size_t differing_bytes(const unsigned char *a, const unsigned char *b, size_t bytes)
{
    size_t count = 0;
    for (size_t i = 0; i < bytes; i++)
        count += a[i] != b[i];
    return count;
}

static void compare_looks(em_device *device, int bit_depth)
{
    em_world *world;
    em_render_options options;
    em_renderer *renderer = NULL;
    em_error err = {0};
    TAP_OK(load(&world, &options, bit_depth) == 0 &&
               em_renderer_create(device, world, &options.renderer, &renderer, &err) == 0,
           "the demo loads, %d bits (%s)", bit_depth, err.message);
    if (!renderer)
        return;
    size_t bytes = (size_t)WIDTH * HEIGHT * 4 * (bit_depth == 16 ? 2 : 1);
    unsigned char *separate = malloc(bytes), *fused = malloc(bytes);
    for (size_t l = 0; l < sizeof LOOKS / sizeof LOOKS[0]; l++) {
        em_frame_params params = options.frame;
        LOOKS[l].change(&params);
        for (long frame = 0; frame <= 30; frame += 30) { /* markers near and far */
            em_world_evaluate(world, frame, NULL);
            bool kept = !render(renderer, world, &params, true, separate);
            bool resolved = render(renderer, world, &params, false, fused);
            size_t differing = differing_bytes(separate, fused, bytes);
            TAP_OK(kept && resolved && differing == 0,
                   "%d bits, %s, frame %ld: the lighting pass resolving gives the resolve "
                   "pass's bytes (lighting resolved: %d then %d; %zu of %zu bytes differ)",
                   bit_depth, LOOKS[l].name, frame, !kept, resolved, differing, bytes);
        }
    }
    free(separate);
    free(fused);
    em_renderer_destroy(renderer);
    em_world_destroy(world);
}

int main(void)
{
    em_device *device = NULL;
    em_device_desc device_desc = {0};
    em_error err = {0};
    /* a renderer's test: no GL context is a failure here, not a skip */
    TAP_OK(em_device_create(&device_desc, &device, &err) == 0, "a GL context (%s)", err.message);
    if (device) {
        compare_looks(device, 8);
        compare_looks(device, 16);
        em_device_destroy(device);
    }
    return tap_done();
}
