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
} em_aov_info;

const em_aov_info *em_aov_describe(em_aov aov);


#endif
