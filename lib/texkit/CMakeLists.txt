file(GLOB TEXKIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(texkit STATIC ${TEXKIT_SOURCES})
add_library(texkit::texkit ALIAS texkit)
target_include_directories(texkit PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/version.h.in
  ${CMAKE_CURRENT_BINARY_DIR}/include/texkit/version.h @ONLY)
target_link_libraries(texkit PUBLIC
  OpenColorIO::OpenColorIO OpenEXR::OpenEXR Imath::Imath CLI11::CLI11 Threads::Threads ${CMAKE_DL_LIBS})
target_link_libraries(texkit PRIVATE tinyobjloader::tinyobjloader nlohmann_json::nlohmann_json
  PkgConfig::TIFF PkgConfig::DEFLATE PkgConfig::ZLIB PkgConfig::SPNG PkgConfig::JPEG)
texkit_target_settings(texkit)
install(TARGETS texkit ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/texkit DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/texkit/version.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/texkit)
# exrwrite.cpp writes OpenEXR chunks through OpenEXR's C core.
target_link_libraries(texkit PRIVATE OpenEXR::OpenEXRCore)

# OpenImageIO as a plugin (oiioplugin.h): texkit-oiio.so, the one binary
# that links libOpenImageIO, loaded by the tools only when a file needs it.
# It lives at the same path relative to the executables in the build tree
# as in the install (bin/../LIBDIR/texkit), which the loader is told.
file(RELATIVE_PATH TEXKIT_PLUGIN_RELDIR ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR}/texkit)
set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/src/oiioplugin.cpp APPEND PROPERTY
  COMPILE_DEFINITIONS TEXKIT_PLUGIN_RELDIR="${TEXKIT_PLUGIN_RELDIR}")
set(TEXKIT_PLUGIN_DIR ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/texkit CACHE INTERNAL "")
add_library(texkit_oiio MODULE plugin/oiio.cpp src/spec.cpp)
set_target_properties(texkit_oiio PROPERTIES PREFIX "" OUTPUT_NAME texkit-oiio
  LIBRARY_OUTPUT_DIRECTORY ${TEXKIT_PLUGIN_DIR}
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(texkit_oiio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(texkit_oiio PRIVATE OpenImageIO::OpenImageIO Imath::Imath)
texkit_target_settings(texkit_oiio)
add_dependencies(texkit texkit_oiio)
install(TARGETS texkit_oiio LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/texkit)
