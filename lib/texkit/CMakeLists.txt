# The library in layers (docs/architecture.md draws them from this file).
# Each layer is a folder, include/texkit/LAYER/ and src/LAYER/, and a static
# library texkit_LAYER that links only the layers it names below it. An
# include of a header from a layer not below (cmake/check_layers.cmake) is a
# build error, and a test. texkit::texkit is every layer, for the tools, the
# tests and the benchmarks.
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/version.h.in
  ${CMAKE_CURRENT_BINARY_DIR}/include/texkit/version.h @ONLY)

set(TEXKIT_LAYERS "" CACHE INTERNAL "")

# texkit_layer(NAME "what it holds" [DEPENDS layer...] [PUBLIC lib...] [PRIVATE lib...])
function(texkit_layer name what)
  cmake_parse_arguments(L "" "" "DEPENDS;PUBLIC;PRIVATE" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${name}/*.cpp)
  list(FILTER sources EXCLUDE REGEX "/src/io/oiio/plugin\\.cpp$")
  add_library(texkit_${name} STATIC ${sources})
  target_include_directories(texkit_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  set(deps "")
  foreach(d ${L_DEPENDS})
    list(APPEND deps texkit_${d})
  endforeach()
  target_link_libraries(texkit_${name} PUBLIC ${deps} ${L_PUBLIC})
  target_link_libraries(texkit_${name} PRIVATE ${L_PRIVATE})
  texkit_target_settings(texkit_${name})
  add_dependencies(texkit_${name} texkit_layer_check)
  install(TARGETS texkit_${name} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  # Below: the layers this one may include, its own and every one under it.
  set(below ${L_DEPENDS})
  foreach(d ${L_DEPENDS})
    list(APPEND below ${TEXKIT_LAYER_${d}_BELOW})
  endforeach()
  list(REMOVE_DUPLICATES below)
  set(TEXKIT_LAYER_${name}_BELOW ${below} CACHE INTERNAL "")
  set(TEXKIT_LAYER_${name}_DEPENDS "${L_DEPENDS}" CACHE INTERNAL "")
  set(TEXKIT_LAYER_${name}_WHAT "${what}" CACHE INTERNAL "")
  set(TEXKIT_LAYERS ${TEXKIT_LAYERS} ${name} CACHE INTERNAL "")
endfunction()

# The layers' graph, for the check and the picture (cmake/check_layers.cmake).
set(TEXKIT_LAYER_GRAPH ${CMAKE_CURRENT_BINARY_DIR}/layers.cmake)
add_custom_target(texkit_layer_check
  COMMAND ${CMAKE_COMMAND} -DGRAPH=${TEXKIT_LAYER_GRAPH} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}
          -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake
  COMMENT "Checking that every include runs down the layers"
  VERBATIM)

texkit_layer(core "errors, images and rows, specs and words, limits, options, hashes, threads, SIMD"
  PUBLIC Imath::Imath Threads::Threads ${CMAKE_DL_LIBS})
texkit_layer(sys "files, atomic outputs, pipes, depfiles, progress and log lines"
  DEPENDS core)
texkit_layer(imaging "colour (OpenColorIO), filters, wraps, pyramids and cascades, samplers, bump, noise"
  DEPENDS core PUBLIC OpenColorIO::OpenColorIO)
texkit_layer(gpu "GPU block formats: BC1-BC5, BC6H and BC7 (texkit's own), ASTC (libastcenc), level by level"
  DEPENDS core PRIVATE astcenc::astcenc)
texkit_layer(io "sniffing, reading and writing images: png, tiff, exr, hdr, jpeg, ktx2, dds, OpenImageIO's plugin, provenance"
  DEPENDS imaging sys gpu
  PRIVATE PkgConfig::ZSTD PkgConfig::TIFF PkgConfig::DEFLATE PkgConfig::ZLIB PkgConfig::ISAL PkgConfig::SPNG PkgConfig::JPEG
          OpenEXR::OpenEXR OpenEXR::OpenEXRCore)
texkit_layer(env "environment mappings, lookups, conversions, inputs and prefiltering (GGX, irradiance, SH, DFG)"
  DEPENDS io PRIVATE OpenEXR::OpenEXR nlohmann_json::nlohmann_json)
texkit_layer(scene "scenes (JSON) and OBJ meshes with their materials"
  DEPENDS env PRIVATE tinyobjloader::tinyobjloader nlohmann_json::nlohmann_json)
texkit_layer(shadow "shadow maps: their file convention (a point light's a cube), moments and filtered lookups"
  DEPENDS env)
texkit_layer(render "assets, geometry, the rasteriser, shading and resolve"
  DEPENDS scene shadow)
texkit_layer(bake "the scene seen from a light: its cameras and maps, area lights, the shadow-texture bake"
  DEPENDS render)
texkit_layer(ops "the tools' operations: run_mipgen, run_bumpnormal, run_spheremap, run_shadowbake, run_texrender"
  DEPENDS bake)
texkit_layer(cli "the command line (CLI11): validators, common options, messages, completion, run_tool"
  DEPENDS ops PUBLIC CLI11::CLI11)

set(graph "set(TEXKIT_LAYERS ${TEXKIT_LAYERS})\n")
foreach(l ${TEXKIT_LAYERS})
  string(APPEND graph "set(TEXKIT_LAYER_${l}_BELOW ${TEXKIT_LAYER_${l}_BELOW})\n"
    "set(TEXKIT_LAYER_${l}_DEPENDS ${TEXKIT_LAYER_${l}_DEPENDS})\n"
    "set(TEXKIT_LAYER_${l}_WHAT \"${TEXKIT_LAYER_${l}_WHAT}\")\n")
endforeach()
file(GENERATE OUTPUT ${TEXKIT_LAYER_GRAPH} CONTENT "${graph}")

add_library(texkit INTERFACE)
add_library(texkit::texkit ALIAS texkit)
foreach(l ${TEXKIT_LAYERS})
  target_link_libraries(texkit INTERFACE texkit_${l})
endforeach()
install(DIRECTORY include/texkit DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/texkit/version.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/texkit)

# OpenImageIO as a plugin (io/oiioplugin.h): texkit-oiio.so, the one binary
# that links libOpenImageIO, loaded by the tools only when a file needs it.
# It lives at the same path relative to the executables in the build tree
# as in the install (bin/../LIBDIR/texkit), which the loader is told.
file(RELATIVE_PATH TEXKIT_PLUGIN_RELDIR ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR}/texkit)
set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/src/io/oiio/oiioplugin.cpp APPEND PROPERTY
  COMPILE_DEFINITIONS TEXKIT_PLUGIN_RELDIR="${TEXKIT_PLUGIN_RELDIR}")
set(TEXKIT_PLUGIN_DIR ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/texkit CACHE INTERNAL "")
add_library(texkit_oiio MODULE src/io/oiio/plugin.cpp src/core/spec.cpp)
set_target_properties(texkit_oiio PROPERTIES PREFIX "" OUTPUT_NAME texkit-oiio
  LIBRARY_OUTPUT_DIRECTORY ${TEXKIT_PLUGIN_DIR}
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(texkit_oiio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(texkit_oiio PRIVATE OpenImageIO::OpenImageIO Imath::Imath)
texkit_target_settings(texkit_oiio)
add_dependencies(texkit_io texkit_oiio)
install(TARGETS texkit_oiio LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/texkit)
