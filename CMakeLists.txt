cmake_minimum_required(VERSION 3.20)
project(texkit VERSION 0.1.0 LANGUAGES CXX)

option(TEXKIT_BUILD_TESTS "Build the unit and CLI tests" ON)
option(TEXKIT_BUILD_BENCH "Build the benchmark helpers of bench/ (the sanitizer build leaves them out)" ON)
option(TEXKIT_SIMD "Shade fragments with the compiler's vector extensions (OFF: simd.h's scalar path)" ON)
option(TEXKIT_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
set(TEXKIT_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")
option(TEXKIT_FUZZ "Build the libFuzzer targets of fuzz/ (clang; implies TEXKIT_SANITIZE=address,undefined)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

if(TEXKIT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TEXKIT_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  if(NOT TEXKIT_SANITIZE)
    set(TEXKIT_SANITIZE "address,undefined" CACHE STRING "" FORCE)
  endif()
endif()

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(TexkitHelpers)

find_package(OpenImageIO CONFIG REQUIRED)
# Debian 12's OpenImageIO target names /usr/include/opencv4, which exists only
# when OpenCV's headers are installed; texkit does not use OpenCV.
foreach(prop INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
  get_target_property(dirs OpenImageIO::OpenImageIO ${prop})
  if(dirs)
    list(FILTER dirs EXCLUDE REGEX "opencv")
    set_target_properties(OpenImageIO::OpenImageIO PROPERTIES ${prop} "${dirs}")
  endif()
endforeach()
# Debian 12's OpenColorIOConfig.cmake computes a wrong prefix; pkg-config is right.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OCIO REQUIRED IMPORTED_TARGET OpenColorIO)
add_library(OpenColorIO::OpenColorIO ALIAS PkgConfig::OCIO)
# The parallel encoders (issue 10): tiles and bands are compressed on texkit's
# threads and written through the format libraries themselves.
pkg_check_modules(TIFF REQUIRED IMPORTED_TARGET libtiff-4)
pkg_check_modules(DEFLATE REQUIRED IMPORTED_TARGET libdeflate)
pkg_check_modules(ZLIB REQUIRED IMPORTED_TARGET zlib)
# Intel ISA-L: PNG's inflate (io/png/pngfast.cpp), 1.75x zlib's speed.
pkg_check_modules(ISAL REQUIRED IMPORTED_TARGET libisal)
# PNG decoding through libspng where it beats libpng through OpenImageIO
# (bench/pngdecode.cpp; pngread.h).
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET spng)
# JPEG decoding through libjpeg-turbo (jpegread.cpp; issue 20).
pkg_check_modules(JPEG REQUIRED IMPORTED_TARGET libjpeg)
# The gpu layer (issue 24): KTX2's Zstandard supercompression, and ASTC
# blocks through ARM's libastcenc.
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
find_package(astcenc CONFIG REQUIRED)
find_package(OpenEXR CONFIG REQUIRED)
find_package(Imath CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(tinyobjloader CONFIG REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(lib/texkit)
add_subdirectory(tools)
add_subdirectory(man)
add_subdirectory(completion)
if(TEXKIT_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(TEXKIT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# The fuzz targets, and their replay tests (after enable_testing()).
add_subdirectory(fuzz)
