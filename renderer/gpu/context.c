/* context: EGL display selection and GL context creation without a window. */
#include "context.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>
#include <stdio.h>
#include <string.h>

#define EM_MAX_EGL_DEVICES 16

typedef struct {
    char text[768];
    size_t used;
} attempt_log;

static void log_attempt(attempt_log *log, const char *what, const char *why)
{
    int n = snprintf(log->text + log->used, sizeof log->text - log->used, "%s%s: %s",
                     log->used ? "; " : "", what, why);
    if (n > 0 && log->used + (size_t)n < sizeof log->text)
        log->used += (size_t)n;
}

static const char *egl_error_name(void)
{
    switch (eglGetError()) {
    case EGL_SUCCESS: return "no EGL error";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    default: return "EGL error";
    }
}

static int has_client_extension(const char *name)
{
    return epoxy_has_egl_extension(EGL_NO_DISPLAY, name);
}

/* Mesa lists its software rasteriser as a device too; it marks it with this extension. */
static int device_is_software(EGLDeviceEXT device)
{
    const char *extensions = eglQueryDeviceStringEXT(device, EGL_EXTENSIONS);
    return extensions && strstr(extensions, "EGL_MESA_device_software") != NULL;
}

static int query_devices(EGLDeviceEXT *devices, EGLint *count)
{
    *count = 0;
    if (!has_client_extension("EGL_EXT_device_enumeration") &&
        !has_client_extension("EGL_EXT_device_base"))
        return -1;
    return eglQueryDevicesEXT(EM_MAX_EGL_DEVICES, devices, count) ? 0 : -1;
}

static int create_current_context(EGLDisplay display, EGLConfig config,
                                  const em_context_options *options, em_context *context)
{
    static const EGLint versions[][2] = {{4, 6}, {4, 5}};
    for (size_t i = 0; i < sizeof versions / sizeof versions[0]; i++) {
        EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION, versions[i][0],
                               EGL_CONTEXT_MINOR_VERSION, versions[i][1],
                               EGL_CONTEXT_OPENGL_PROFILE_MASK,
                               EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                               EGL_CONTEXT_OPENGL_DEBUG, options->debug ? EGL_TRUE : EGL_FALSE,
                               EGL_NONE};
        EGLContext egl_context = eglCreateContext(display, config, EGL_NO_CONTEXT, attributes);
        if (egl_context == EGL_NO_CONTEXT)
            continue;
        if (eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, egl_context)) {
            context->display = display;
            context->context = egl_context;
            return 0;
        }
        eglDestroyContext(display, egl_context);
    }
    return -1;
}

/* Initialises the display and creates a current core context on it. */
static int make_context(EGLDisplay display, const em_context_options *options,
                        em_context *context, attempt_log *log, const char *what)
{
    EGLint major, minor;
    if (display == EGL_NO_DISPLAY || !eglInitialize(display, &major, &minor)) {
        log_attempt(log, what, egl_error_name());
        return -1;
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
        log_attempt(log, what, "no desktop OpenGL API");
        eglTerminate(display);
        return -1;
    }
    /* EGL_KHR_no_config_context where the driver has it; else any OpenGL config */
    EGLConfig configs[2] = {EGL_NO_CONFIG_KHR, NULL};
    EGLint config_count = 0;
    static const EGLint wanted[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    if (eglChooseConfig(display, wanted, &configs[1], 1, &config_count) && config_count == 1)
        config_count = 2;
    else
        config_count = 1;
    for (EGLint c = 0; c < config_count; c++)
        if (create_current_context(display, configs[c], options, context) == 0)
            return 0;
    log_attempt(log, what, "no OpenGL 4.5 core context without a surface");
    eglTerminate(display);
    return -1;
}

static int try_device(int index, EGLDeviceEXT *devices, EGLint count,
                      const em_context_options *options, em_context *context, attempt_log *log)
{
    char what[64];
    snprintf(what, sizeof what, "EGL device %d", index);
    if (index >= count) {
        log_attempt(log, what, count ? "no such device" : "no EGL devices listed");
        return -1;
    }
    EGLDisplay display = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[index], NULL);
    if (make_context(display, options, context, log, what))
        return -1;
    snprintf(context->platform, sizeof context->platform, "EGL device %d%s", index,
             device_is_software(devices[index]) ? " (software)" : "");
    return 0;
}

static int try_surfaceless(const em_context_options *options, em_context *context,
                           attempt_log *log)
{
    const char *what = "Mesa surfaceless platform";
    if (!has_client_extension("EGL_MESA_platform_surfaceless")) {
        log_attempt(log, what, "EGL_MESA_platform_surfaceless not supported");
        return -1;
    }
    EGLDisplay display =
        eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
    if (make_context(display, options, context, log, what))
        return -1;
    snprintf(context->platform, sizeof context->platform, "EGL surfaceless");
    return 0;
}

static int first_hardware_device(EGLDeviceEXT *devices, EGLint count)
{
    for (EGLint i = 0; i < count; i++)
        if (!device_is_software(devices[i]))
            return (int)i;
    return -1;
}

static void read_gl_strings(em_context *context)
{
    snprintf(context->renderer, sizeof context->renderer, "%s",
             (const char *)glGetString(GL_RENDERER));
    snprintf(context->version, sizeof context->version, "%s",
             (const char *)glGetString(GL_VERSION));
}

int em_context_create(const em_context_options *options, em_context *context, em_error *err)
{
    memset(context, 0, sizeof *context);
    attempt_log log = {{0}, 0};
    EGLDeviceEXT devices[EM_MAX_EGL_DEVICES];
    EGLint device_count = 0;
    if (query_devices(devices, &device_count))
        log_attempt(&log, "EGL device enumeration", "not supported");

    int created;
    if (options->gpu_index >= 0) {
        created = try_device(options->gpu_index, devices, device_count, options, context, &log);
    } else {
        int hardware = first_hardware_device(devices, device_count);
        created = -1;
        if (hardware >= 0)
            created = try_device(hardware, devices, device_count, options, context, &log);
        if (created)
            created = try_surfaceless(options, context, &log);
    }
    if (created)
        return em_error_set(err, EM_EXIT_CONTEXT, NULL, 0, 0,
                            "no usable OpenGL context: tried %s", log.text);
    read_gl_strings(context);
    return 0;
}

void em_context_release(const em_context *context)
{
    eglMakeCurrent(context->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglReleaseThread();
}

int em_context_acquire(const em_context *context, em_error *err)
{
    if (eglMakeCurrent(context->display, EGL_NO_SURFACE, EGL_NO_SURFACE, context->context))
        return 0;
    return em_error_set(err, EM_EXIT_CONTEXT, NULL, 0, 0,
                        "cannot make the OpenGL context current on the rendering thread: %s",
                        egl_error_name());
}

void em_context_destroy(em_context *context)
{
    if (!context->display)
        return;
    eglMakeCurrent(context->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(context->display, context->context);
    /* No eglTerminate: with Mesa 22 it unloads the driver while two of the driver's
     * allocations are still held, which LeakSanitizer then reports from an unknown
     * module. Mesa releases the display itself at process exit. */
    eglReleaseThread();
    context->display = NULL;
    context->context = NULL;
}
