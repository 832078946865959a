# Benchmark helpers (the comparisons themselves are shell scripts beside this).
# texkit_bench(NAME SOURCE LIBS...): build/bench/texkit_bench_NAME.
function(texkit_bench name source)
  add_executable(texkit_bench_${name} ${source})
  target_link_libraries(texkit_bench_${name} PRIVATE ${ARGN})
  texkit_target_settings(texkit_bench_${name})
  set_target_properties(texkit_bench_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endfunction()

# mipgen's floor, through OpenImageIO's writer or texkit's parallel one.
texkit_bench(floor floor.cpp texkit::texkit OpenImageIO::OpenImageIO)
# Big PNGs made a row at a time, for mipgen's memory against the size.
texkit_bench(makebig makebig.cpp OpenImageIO::OpenImageIO)
texkit_bench(envfloor envfloor.cpp texkit::texkit OpenImageIO::OpenImageIO)
# shadowbake's GL side: a depth-only shadow map on llvmpipe (OSMesa), as
# tests/reference's texkit_glref finds and links it.
pkg_check_modules(OSMESA_BENCH REQUIRED IMPORTED_TARGET osmesa)
texkit_bench(gldepth gldepth.cpp texkit::texkit OpenImageIO::OpenImageIO PkgConfig::OSMESA_BENCH)
# The PNG encoding floor: OpenImageIO's writer against texkit's parallel one,
# and what zlib and libdeflate cost on the bands.
texkit_bench(pngfloor pngfloor.cpp texkit::texkit OpenImageIO::OpenImageIO PkgConfig::ZLIB PkgConfig::DEFLATE)
# PNG decoding: OpenImageIO's reader (libpng) against libspng.
texkit_bench(pngdecode pngdecode.cpp OpenImageIO::OpenImageIO PkgConfig::SPNG)
# OpenEXR written through OpenImageIO (bands, whole levels) or exrwrite.h.
texkit_bench(exrwrite exrwrite_options.cpp texkit::texkit OpenImageIO::OpenImageIO)
# Many textures in one process against one process a texture (batch mode;
# bench/cluster_scaling.sh, docs/scaling.md).
texkit_bench(batch batch.cpp texkit::texkit OpenImageIO::OpenImageIO)
# The PNG decoder's serial inflate: zlib against Intel ISA-L (issue 20).
pkg_check_modules(ISAL_BENCH IMPORTED_TARGET libisal)
if(ISAL_BENCH_FOUND)
  texkit_bench(inflate inflate.cpp PkgConfig::ISAL_BENCH PkgConfig::ZLIB)
endif()
# TIFF decoding: texkit's reader (tiffread.h) against OpenImageIO's.
texkit_bench(tiffdecode tiffdecode.cpp texkit::texkit OpenImageIO::OpenImageIO)
# OpenEXR decoding: OpenImageIO's reader against texkit's (exrread.h).
texkit_bench(exrdecode exrdecode.cpp texkit::texkit OpenImageIO::OpenImageIO)
# Ear clipping of one face of N corners (the default face-vertices limit).
texkit_bench(earclip earclip.cpp texkit::texkit)
# Issue 20's peers as a user would write them, with nothing of texkit's or
# OpenImageIO's in the process: the checker plane (a C program: libpng,
# OSMesa) and a directional depth map of an OBJ (tinyobjloader, OSMesa,
# OpenEXR). bench/plain_peers.sh runs them beside texrender and shadowbake.
enable_language(C)
pkg_check_modules(PNG_BENCH REQUIRED IMPORTED_TARGET libpng)
add_executable(texkit_bench_plain_glplane plain_glplane.c)
target_link_libraries(texkit_bench_plain_glplane PRIVATE PkgConfig::OSMESA_BENCH PkgConfig::PNG_BENCH m)
target_compile_options(texkit_bench_plain_glplane PRIVATE -O2 -Wall -Wextra)
set_target_properties(texkit_bench_plain_glplane PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
texkit_bench(plain_gldepth plain_gldepth.cpp tinyobjloader::tinyobjloader OpenEXR::OpenEXR PkgConfig::OSMESA_BENCH)
# The quality figures of bench/gpu_vs_peers.sh (issue 24): PSNR, a normal
# map's mean angle, tonemapped PSNR, all through OpenImageIO's readers.
texkit_bench(gpu_quality gpu_quality.cpp OpenImageIO::OpenImageIO)
# texkit's lookups on testtex's own mapping (bench/filtering_study.sh).
texkit_bench(texwarp texwarp.cpp texkit::texkit OpenImageIO::OpenImageIO)
