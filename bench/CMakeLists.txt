# Benchmark helpers (the comparisons themselves are shell scripts beside this).
add_executable(texkit_bench_floor floor.cpp)
target_link_libraries(texkit_bench_floor PRIVATE texkit::texkit)
texkit_target_settings(texkit_bench_floor)
set_target_properties(texkit_bench_floor PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
add_executable(texkit_bench_makebig makebig.cpp)
target_link_libraries(texkit_bench_makebig PRIVATE OpenImageIO::OpenImageIO)
texkit_target_settings(texkit_bench_makebig)
set_target_properties(texkit_bench_makebig PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
add_executable(texkit_bench_envfloor envfloor.cpp)
target_link_libraries(texkit_bench_envfloor PRIVATE texkit::texkit)
texkit_target_settings(texkit_bench_envfloor)
set_target_properties(texkit_bench_envfloor PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
# shadowbake's GL side: a depth-only shadow map on llvmpipe (OSMesa), as
# tests/reference's texkit_glref finds and links it.
pkg_check_modules(OSMESA_BENCH REQUIRED IMPORTED_TARGET osmesa)
add_executable(texkit_bench_gldepth gldepth.cpp)
target_link_libraries(texkit_bench_gldepth PRIVATE texkit::texkit PkgConfig::OSMESA_BENCH)
texkit_target_settings(texkit_bench_gldepth)
set_target_properties(texkit_bench_gldepth PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
# The PNG encoding floor: OpenImageIO's writer against texkit's parallel one,
# and what zlib and libdeflate cost on the bands.
add_executable(texkit_bench_pngfloor pngfloor.cpp)
target_link_libraries(texkit_bench_pngfloor PRIVATE texkit::texkit PkgConfig::ZLIB PkgConfig::DEFLATE)
texkit_target_settings(texkit_bench_pngfloor)
set_target_properties(texkit_bench_pngfloor PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
# PNG decoding: OpenImageIO's reader (libpng) against libspng.
add_executable(texkit_bench_pngdecode pngdecode.cpp)
target_link_libraries(texkit_bench_pngdecode PRIVATE OpenImageIO::OpenImageIO PkgConfig::SPNG)
texkit_target_settings(texkit_bench_pngdecode)
set_target_properties(texkit_bench_pngdecode PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
# OpenEXR written through OpenImageIO (bands, whole levels) or exrwrite.h.
add_executable(texkit_bench_exrwrite exrwrite_options.cpp)
target_link_libraries(texkit_bench_exrwrite PRIVATE texkit::texkit)
texkit_target_settings(texkit_bench_exrwrite)
set_target_properties(texkit_bench_exrwrite PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
