/* sanitizer_options: AddressSanitizer's defaults for the SAN=1 build and the fuzz targets.
 *
 * Owns: allocator_may_return_null=1. Bad input can make a library ask for an impossible
 * amount of memory (a PLY header announcing 4e9 vertices makes Assimp reserve 48 GB).
 * Without the sanitizer the allocation fails, Assimp throws std::bad_alloc and emerald
 * reports the model (exit 3); ASan by default aborts instead. With this, a SAN=1 build
 * fails the same way as the normal one. ASAN_OPTIONS still overrides it. Nothing in the
 * normal build. */
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define EM_ADDRESS_SANITIZER 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define EM_ADDRESS_SANITIZER 1
#endif

#ifdef EM_ADDRESS_SANITIZER
/* Called by the ASan runtime before main; the name is its interface. */
const char *__asan_default_options(void);
const char *__asan_default_options(void)
{
    return "allocator_may_return_null=1";
}
#else
typedef int em_no_sanitizer_options; /* ISO C wants at least one declaration */
#endif
