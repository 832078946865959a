find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB TEXKIT_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(texkit_unit_tests ${TEXKIT_UNIT_TESTS})
target_link_libraries(texkit_unit_tests PRIVATE texkit::texkit OpenImageIO::OpenImageIO GTest::gtest GTest::gtest_main
  PkgConfig::ZLIB)  # test_pngwrite inflates the IDAT streams itself
texkit_target_settings(texkit_unit_tests)
gtest_discover_tests(texkit_unit_tests DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "TEXKIT_TEST_TMP=${CMAKE_CURRENT_BINARY_DIR}/tmp" LABELS unit)
target_compile_definitions(texkit_unit_tests PRIVATE TEXKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
