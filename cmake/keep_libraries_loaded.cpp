// Linked into the executables of the sanitizer build (ARCBENCH_SANITIZE) only: a dlclose that
// unloads nothing.  The Vulkan loader unloads the driver (lavapipe) when an instance is
// destroyed; LeakSanitizer, which looks at exit, then finds the driver's one-time allocations,
// held by the driver's own statics that are gone with it, unreachable and reports them as leaks,
// with "<unknown module>" frames that no suppression can name (the sanitizers' maintainers'
// advice is not to dlclose under them).  With every library
// kept loaded, their statics still hold what they allocated, and a leak of arcbench's own is
// still reported.  The executable's definition takes the place of libc's for the libraries it
// links (the dynamic linker looks in the executable first).
extern "C" int dlclose(void* handle);
extern "C" int dlclose(void*) { return 0; }
