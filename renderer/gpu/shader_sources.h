/* shader_sources: the GLSL files of shaders/, embedded at build time
 * (tools/embed_shaders), looked up by file name. */
#ifndef EM_SHADER_SOURCES_H
#define EM_SHADER_SOURCES_H

typedef struct {
    const char *name;   /* file name in shaders/, e.g. "geometry.vert.glsl" */
    const char *source; /* its text */
} em_shader_source;

/* Terminated by an entry with name NULL. */
extern const em_shader_source em_embedded_shaders[];

/* The source of a shader file, or NULL when no such file was embedded. */
const char *em_shader_source_find(const char *name);

#endif
