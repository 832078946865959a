// Built into every executable of a TEXKIT_SANITIZE build
// (cmake/TexkitHelpers.cmake): the sanitizers' defaults, which ASAN_OPTIONS,
// UBSAN_OPTIONS and LSAN_OPTIONS in the environment still override.
//
// Leaks: texkit's own are reported. What the libraries below keep for the
// life of the process (OpenImageIO's plugin and attribute caches, its thread
// pool, OpenColorIO's processor cache, OpenEXR's and libtiff's globals) is
// allocated once, never freed by design, and is no leak of texkit's: it is
// suppressed by library, not by turning leak detection off.

extern "C" {

// Full stacks for every allocation: libstdc++ has no frame pointers, so the
// fast unwinder stops there, and a leak inside OpenImageIO (a std::string
// that libpng's longjmp skips on a truncated PNG) would match no
// suppression below.
// No new-delete-type-mismatch: OpenImageIO 2.4's TextureSystem::destroy()
// deletes its TextureSystemImpl through the base class with the base's size
// (a sized delete of the wrong size, inside libOpenImageIO; clang's runtime,
// linked statically, sees every operator delete). ASan cannot suppress that
// report by library, so the check is off.
__attribute__((used, visibility("default"))) const char* __asan_default_options() {
    return "fast_unwind_on_malloc=0:new_delete_type_mismatch=0";
}

__attribute__((used, visibility("default"))) const char* __ubsan_default_options() {
    return "halt_on_error=1:print_stacktrace=1";
}

// Quiet about the suppressions it used: a tool's stderr stays its one line.
__attribute__((used, visibility("default"))) const char* __lsan_default_options() {
    return "print_suppressions=0";
}

__attribute__((used, visibility("default"))) const char* __lsan_default_suppressions() {
    return "leak:libOpenImageIO\n"
           "leak:libOpenImageIO_Util\n"
           "leak:libOpenColorIO\n"
           "leak:libOpenEXR\n"
           "leak:libIex\n"
           "leak:libtiff\n"
           "leak:libyaml-cpp\n"
           "leak:libfontconfig\n";
}

}  // extern "C"
