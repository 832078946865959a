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
  OpenImageIO::OpenImageIO OpenColorIO::OpenColorIO
  OpenEXR::OpenEXR Imath::Imath CLI11::CLI11 Threads::Threads)
target_link_libraries(texkit PRIVATE tinyobjloader::tinyobjloader nlohmann_json::nlohmann_json
  PkgConfig::TIFF PkgConfig::DEFLATE PkgConfig::ZLIB PkgConfig::SPNG)
texkit_target_settings(texkit)
install(TARGETS texkit ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/texkit DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/texkit/version.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/texkit)
# exrwrite.cpp writes OpenEXR chunks through OpenEXR's C core.
target_link_libraries(texkit PRIVATE OpenEXR::OpenEXRCore)
