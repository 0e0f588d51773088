/* shader_sources: lookup of the shaders embedded at build time. */
#include "shader_sources.h"

#include <string.h>

const char *em_shader_source_find(const char *name)
{
    for (const em_shader_source *s = em_embedded_shaders; s->name; s++)
        if (strcmp(s->name, name) == 0)
            return s->source;
    return NULL;
}
