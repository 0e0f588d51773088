/* target_limits: GL size limits and proxy-texture checks of the render targets. */
#include "target_limits.h"

#include <epoxy/gl.h>
#include <stdbool.h>

/* The formats of pipeline.c's create_targets, in its order; keep the two together. */
typedef struct {
    GLenum format, base, type;
    const char *name;
    int bytes;
} target_format;

static const target_format TARGETS[] = {
    {GL_RG32F, GL_RG, GL_FLOAT, "GL_RG32F (view depth)", 8},
    {GL_RG16_SNORM, GL_RG, GL_SHORT, "GL_RG16_SNORM (normal)", 4},
    {GL_RGBA16F, GL_RGBA, GL_FLOAT, "GL_RGBA16F (HDR)", 8},
    {GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, "GL_RGBA8 (albedo)", 4},
    {GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, GL_FLOAT, "GL_DEPTH_COMPONENT32F (depth)", 4},
    {GL_R16F, GL_RED, GL_FLOAT, "GL_R16F (SSAO)", 2},
    {GL_RGBA32F, GL_RGBA, GL_FLOAT, "GL_RGBA32F (AOV)", 16},
};
#define TARGET_COUNT (int)(sizeof TARGETS / sizeof TARGETS[0])

size_t em_target_bytes_per_pixel(int bit_depth, bool gtao_full)
{
    /* view depth, normal, albedo, depth, two SSAO, HDR, output, AOV */
    size_t bytes = 8 + 4 + 4 + 4 + 2 + 2 + 8 + (bit_depth == 16 ? 8 : 4) + 16;
    /* the AO pass's half-size targets, always made: three RG32F, the RG32UI texels and a
     * DEPTH16 at a quarter of the pixels (8.5 bytes) */
    bytes += 9;
    /* GTAO at full size, made on its first use: the back faces' R32F and DEPTH32F, its
     * texels (RG32UI), its term and the denoise's middle target (RG32F) */
    return gtao_full ? bytes + 4 + 4 + 8 + 8 + 8 : bytes;
}

/* Whether the driver would make a width x height texture of the format (a proxy
 * texture: nothing is allocated). */
static bool proxy_accepts(const target_format *t, int width, int height)
{
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, (GLint)t->format, width, height, 0, t->base, t->type, NULL);
    GLint got = 0;
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &got);
    while (glGetError() != GL_NO_ERROR) {
    }
    return got == width;
}

/* The tallest texture of this width the driver takes (0 if none), by bisection. */
static int tallest_accepted(const target_format *t, int width, int height)
{
    int low = 0, high = height; /* low accepted (or 0), high refused */
    while (high - low > 1) {
        int middle = low + (high - low) / 2;
        if (proxy_accepts(t, width, middle))
            low = middle;
        else
            high = middle;
    }
    return low;
}

static int check_gl_limits(const char *option, int width, int height, em_error *err)
{
    GLint texture = 0, renderbuffer = 0, viewport[2] = {0, 0};
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &texture);
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &renderbuffer);
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, viewport);
    const struct {
        int limit, side;
        const char *name;
    } limits[] = {
        {texture, width > height ? width : height, "GL_MAX_TEXTURE_SIZE"},
        {renderbuffer, width > height ? width : height, "GL_MAX_RENDERBUFFER_SIZE"},
        {viewport[0], width, "GL_MAX_VIEWPORT_DIMS (width)"},
        {viewport[1], height, "GL_MAX_VIEWPORT_DIMS (height)"},
    };
    for (int i = 0; i < 4; i++)
        if (limits[i].limit > 0 && limits[i].side > limits[i].limit)
            return em_error_set(err, EM_EXIT_USAGE, NULL, 0, 0,
                                "%s %dx%d: a side of %d pixels is over this OpenGL's "
                                "limit of %d (%s)", option, width, height, limits[i].side,
                                limits[i].limit, limits[i].name);
    return 0;
}

int em_target_check_size(const char *option, int width, int height, int bit_depth,
                         em_error *err)
{
    (void)bit_depth; /* the 16-bit output target is smaller than the RGBA32F ones */
    if (check_gl_limits(option, width, height, err))
        return -1;
    for (int i = 0; i < TARGET_COUNT; i++) {
        const target_format *t = &TARGETS[i];
        if (proxy_accepts(t, width, height))
            continue;
        double gib = (double)width * height * t->bytes / (1024.0 * 1024.0 * 1024.0);
        return em_error_set(err, EM_EXIT_USAGE, NULL, 0, 0,
                            "%s %dx%d: the driver refuses a %dx%d %s target (%.2f GiB); at "
                            "this width it takes at most %dx%d", option, width, height,
                            width, height, t->name, gib, width,
                            tallest_accepted(t, width, height));
    }
    return 0;
}
