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

static inline int read_png_rgb(const char *path, test_image *image)
{
    png_image png;
    memset(&png, 0, sizeof png);
    png.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&png, path))
        return -1;
    png.format = PNG_FORMAT_RGB;
    image->width = (int)png.width;
    image->height = (int)png.height;
    image->rgb = malloc(PNG_IMAGE_SIZE(png));
    if (!image->rgb || !png_image_finish_read(&png, NULL, image->rgb, 0, NULL)) {
        free(image->rgb);
        png_image_free(&png);
        return -1;
    }
    return 0;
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

#endif
