/* render_util: what the rendering tests share: temporary folders with generated scenes,
 * running the real emerald binary ($EMERALD), and reading the PNG it wrote. */
#ifndef EM_RENDER_UTIL_H
#define EM_RENDER_UTIL_H

#include <math.h>
#include <png.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

typedef struct {
    unsigned char *rgb;
    int width, height;
} test_image;

static inline const char *emerald_binary(void)
{
    const char *path = getenv("EMERALD");
    return path && *path ? path : "./emerald";
}

static inline char *make_temp_folder(void)
{
    static char templ[64];
    snprintf(templ, sizeof templ, "/tmp/emerald-test-XXXXXX");
    return mkdtemp(templ);
}

static inline void remove_temp_folder(const char *folder)
{
    char command[256];
    snprintf(command, sizeof command, "rm -rf '%s'", folder);
    if (system(command) != 0)
        printf("# could not remove %s\n", folder);
}

static inline int write_text_file(const char *folder, const char *name, const char *text)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", folder, name);
    FILE *file = fopen(path, "w");
    if (!file)
        return -1;
    fputs(text, file);
    return fclose(file);
}

/* Runs "$EMERALD ARGS" through the shell; returns its exit status. */
static inline int run_emerald(const char *format, ...) __attribute__((format(printf, 1, 2)));
static inline int run_emerald(const char *format, ...)
{
    char arguments[3000], command[4096];
    va_list args;
    va_start(args, format);
    vsnprintf(arguments, sizeof arguments, format, args);
    va_end(args);
    snprintf(command, sizeof command, "%s %s", emerald_binary(), arguments);
    int status = system(command);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

/* Reads the file's samples as they are stored (no gamma or sRGB conversion, which
 * libpng's simplified API would apply to a linear file), as 8-bit RGB. */
static inline int read_png_rgb(const char *path, test_image *image)
{
    FILE *file = fopen(path, "rb");
    if (!file)
        return -1;
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    image->rgb = NULL;
    if (!png || !info || setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, NULL);
        fclose(file);
        free(image->rgb);
        return -1;
    }
    png_init_io(png, file);
    png_read_info(png, info);
    png_set_expand(png);
    png_set_strip_16(png);
    png_set_strip_alpha(png);
    png_set_gray_to_rgb(png);
    png_read_update_info(png, info);
    image->width = (int)png_get_image_width(png, info);
    image->height = (int)png_get_image_height(png, info);
    image->rgb = malloc((size_t)image->width * image->height * 3);
    for (int y = 0; image->rgb && y < image->height; y++)
        png_read_row(png, image->rgb + (size_t)y * image->width * 3, NULL);
    png_destroy_read_struct(&png, &info, NULL);
    fclose(file);
    return image->rgb ? 0 : -1;
}

static inline const unsigned char *pixel_at(const test_image *image, int x, int y)
{
    return image->rgb + ((size_t)y * image->width + x) * 3;
}

static inline double srgb_encode(double linear)
{
    if (linear <= 0)
        return 0;
    if (linear >= 1)
        return 1;
    return linear <= 0.0031308 ? 12.92 * linear : 1.055 * pow(linear, 1 / 2.4) - 0.055;
}

static inline double srgb_decode(double code)
{
    return code <= 0.04045 ? code / 12.92 : pow((code + 0.055) / 1.055, 2.4);
}

/* What the G-buffer's albedo target keeps of a linear albedo (shaders/gbuffer.glsl): the
 * nearest 8-bit code of its square root, squared. */
static inline double stored_albedo(double linear)
{
    double code = round(sqrt(linear) * 255.0) / 255.0;
    return code * code;
}

/* What it keeps of a specular intensity: the nearest 8-bit code. */
static inline double stored_specular(double intensity)
{
    return round(intensity * 255.0) / 255.0;
}

#endif
