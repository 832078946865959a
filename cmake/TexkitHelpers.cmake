# Shared compile settings and the one-line tool helper.

# Warnings, optional -Werror, optional sanitizers. Never -ffast-math: it breaks
# the NaN checks and the bit-for-bit determinism the tools promise. No
# contraction into fused multiply-adds either (GCC's default where the target
# has FMA): simd.h's lanes and their scalar path must round alike.
function(texkit_target_settings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -ffp-contract=off)
  if(NOT TEXKIT_SIMD)
    target_compile_definitions(${target} PRIVATE TEXKIT_SIMD=0)
  endif()
  if(TEXKIT_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(TEXKIT_SANITIZE)
    # A report stops the program (UBSan would go on), so no test passes over one.
    target_compile_options(${target} PRIVATE -fsanitize=${TEXKIT_SANITIZE} -fno-omit-frame-pointer
      -fno-sanitize-recover=all)
    target_link_options(${target} PRIVATE -fsanitize=${TEXKIT_SANITIZE})
    get_target_property(type ${target} TYPE)
    if(type STREQUAL "EXECUTABLE")
      # The sanitizers' defaults and leak suppressions, built in (so that
      # gtest's discovery at build time and every tool a test runs have them).
      target_sources(${target} PRIVATE ${PROJECT_SOURCE_DIR}/cmake/sanitizer_defaults.cpp)
    endif()
  endif()
  if(TEXKIT_FUZZ)
    # libFuzzer's coverage instrumentation everywhere; the fuzz targets link
    # its runtime (fuzz/CMakeLists.txt).
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
endfunction()

# texkit_add_tool(NAME): builds tools/NAME/main.cpp against the library and
# installs it.
function(texkit_add_tool name)
  add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}/main.cpp)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools)
  target_link_libraries(${name} PRIVATE texkit::texkit)
  texkit_target_settings(${name})
  install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()
