/* aov: the G-buffer quantities a frame can write beside its beauty image (arbitrary
 * output values): their names on the command line, their EXR channel names, and which
 * of them --mode can show as the frame. The codes, EM_AOV_*, are in gpu/shader_shared.h;
 * parsing a list is declared in emerald.h. */
#ifndef EM_AOV_H
#define EM_AOV_H

#include <stdbool.h>
#include <stddef.h>

#include "emerald.h"
#include "exr.h"


typedef struct {
    const char *name;         /* on the command line and in PNG file names */
    const char *channels[3];  /* EXR channel names, NULL-padded */
    int channel_count;
    bool is_colour;           /* gets the file's transfer function in PNG visualisations */
    em_exr_sample sample;     /* its EXR channels' kind: colour (half), data (float), ids */
    bool on_request;          /* in the contact sheet only when --aov names it */
    bool needs_ids;           /* read from the id and motion targets */
} em_aov_info;

/* What "all" means: every AOV but cryptomatte (EXR layers, not a G-buffer quantity). */
#define EM_AOV_ALL (((1u << EM_AOV_COUNT) - 1) & ~(1u << EM_AOV_CRYPTOMATTE))

const em_aov_info *em_aov_describe(em_aov aov);


#endif
