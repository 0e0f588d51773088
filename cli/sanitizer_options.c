/* sanitizer_options: what the SAN=1 build and the fuzz targets tell LeakSanitizer.
 *
 * Owns: the leak suppressions compiled into sanitized binaries. Assimp leaks on some of
 * its error paths (its STL importer, given a damaged file, never frees what it had read).
 * That is Assimp's leak, not emerald's, and Debian's libassimp is not ours to fix; without
 * this, every such model would end in a LeakSanitizer report instead of exit 3. The
 * allocations come through C++ operator new, which emerald (C) never calls, and the
 * unwinder usually stops at libstdc++ because libassimp has no frame pointers, so the
 * suppressions name both libraries. Besides, one allocation of glibc's dynamic loader is
 * suppressed (below). Nothing else is suppressed, and nothing at all in the normal
 * build. */
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define EM_ADDRESS_SANITIZER 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define EM_ADDRESS_SANITIZER 1
#endif

#ifdef EM_ADDRESS_SANITIZER
/* Called by the sanitizer runtime at start-up; the names are its interface. */
const char *__lsan_default_suppressions(void);
const char *__lsan_default_suppressions(void)
{
    return "leak:libassimp.so\n"
           "leak:libstdc++.so\n"
           /* the dynamic loader's own scope array, grown when the GL driver is loaded */
           "leak:add_to_global_resize\n";
}

/* The table of suppressions used, printed at exit, would only add noise to stderr,
 * which the CLI tests read. Thread-local storage is not scanned (use_tls=0): GCC 12's
 * LeakSanitizer crashes ("Tracer caught signal 11") walking the dynamic TLS blocks
 * that Mesa's llvmpipe leaves behind on some runs; skipping them can only add false
 * reports (of memory held from TLS alone), never hide one of emerald's leaks. */
const char *__lsan_default_options(void);
const char *__lsan_default_options(void)
{
    return "print_suppressions=0:use_tls=0";
}
#else
typedef int em_no_sanitizer_options; /* ISO C wants at least one declaration */
#endif
