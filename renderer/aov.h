/* aov: the G-buffer quantities a frame can write beside its beauty image (arbitrary
 * output values): their names on the command line, their EXR channel names, and which
 * of them --mode can show as the frame. Codes match shaders/buffer.frag.glsl. */
#ifndef EM_AOV_H
#define EM_AOV_H

#include <stdbool.h>
#include <stddef.h>

typedef enum {
    EM_AOV_POSITION,
    EM_AOV_NORMAL,
    EM_AOV_ALBEDO,
    EM_AOV_SPECULAR,
    EM_AOV_SHININESS,
    EM_AOV_DEPTH,
    EM_AOV_SSAO,     /* blurred */
    EM_AOV_SSAO_RAW, /* before the blur */
    EM_AOV_EMISSION, /* the material's emission, added unlit */
    EM_AOV_COUNT
} em_aov;

typedef struct {
    const char *name;         /* on the command line and in PNG file names */
    const char *channels[3];  /* EXR channel names, NULL-padded */
    int channel_count;
    bool is_colour;           /* gets the file's transfer function in PNG visualisations */
} em_aov_info;

const em_aov_info *em_aov_describe(em_aov aov);

/* Parses "normal,depth" or "all" into a set (bits by em_aov). Returns -1 with a message
 * naming the unknown entry. */
int em_aov_parse_list(const char *text, unsigned *set, char *message, size_t size);

/* The AOV a view mode shows ("position", "normal", "albedo", "specular", "ssao"), or -1. */
int em_aov_for_mode_name(const char *name);

#endif
