/* context: the one GL context of a process, made through EGL with no window.
 *
 * Owns: choosing the EGL platform (the EGL device platform, EGL_EXT_platform_device, when a
 * hardware device is present or asked for; Mesa's surfaceless platform otherwise),
 * creating an OpenGL 4.5 core context, making it current (on the thread that made it, or
 * handed to another), and tearing it down. */
#ifndef EM_CONTEXT_H
#define EM_CONTEXT_H

#include "error.h"

typedef struct {
    int gpu_index;  /* -1: automatic; otherwise the EGL device to use */
    int debug;      /* nonzero: request a debug context */
} em_context_options;

typedef struct {
    void *display; /* EGLDisplay */
    void *context; /* EGLContext */
    char platform[64]; /* "EGL device 0", "EGL device 0 (software)" or "EGL surfaceless" */
    char renderer[256];
    char version[256];
} em_context;

/* Creates and makes current a context. On failure fills err with exit code
 * EM_EXIT_CONTEXT and a message listing what was tried. */
int em_context_create(const em_context_options *options, em_context *context, em_error *err);
void em_context_destroy(em_context *context);
/* Hands the context over: release on the thread it is current on, then acquire on the
 * one that goes on with it (EM_EXIT_CONTEXT when EGL refuses). */
void em_context_release(const em_context *context);
int em_context_acquire(const em_context *context, em_error *err);

#endif
