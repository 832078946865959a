# The fuzz targets (fuzz/README.md). Each fuzz_TARGET.cpp defines
# LLVMFuzzerTestOneInput; it is built twice:
#   texkit_replay_TARGET  with any compiler, with replay.cpp's main(), on every
#                         build with tests: ctest runs the seeds, the
#                         minimised crashes and tests/cli/corrupt/corpus/ through it;
#   texkit_fuzz_TARGET    with -DTEXKIT_FUZZ=ON (clang): libFuzzer's main,
#                         address and undefined-behaviour sanitizers.
set(TEXKIT_FUZZ_TARGETS scene obj image bake)

add_library(texkit_fuzz_common STATIC fuzz_common.cpp)
target_link_libraries(texkit_fuzz_common PUBLIC texkit::texkit)
texkit_target_settings(texkit_fuzz_common)

# Which files of the bad-file corpus (tests/cli/corrupt/corpus/) each target reads.
set(TEXKIT_NOT_IMAGES json,obj,mtl,sh,py,md,txt)
set(TEXKIT_CORRUPT_FILTER_scene --ext json)
set(TEXKIT_CORRUPT_FILTER_obj --ext obj)
set(TEXKIT_CORRUPT_FILTER_image --not-ext ${TEXKIT_NOT_IMAGES})
set(TEXKIT_CORRUPT_FILTER_bake --not-ext ${TEXKIT_NOT_IMAGES})

foreach(t ${TEXKIT_FUZZ_TARGETS})
  if(TEXKIT_BUILD_TESTS)
    add_executable(texkit_replay_${t} replay.cpp fuzz_${t}.cpp)
    target_link_libraries(texkit_replay_${t} PRIVATE texkit_fuzz_common)
    texkit_target_settings(texkit_replay_${t})
    # Folders, not files: what is added to them later is replayed without
    # configuring again. A folder that does not exist is empty.
    add_test(NAME fuzz.replay.${t}
      COMMAND texkit_replay_${t}
        ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t} ${CMAKE_CURRENT_SOURCE_DIR}/crashes/${t}
        ${TEXKIT_CORRUPT_FILTER_${t}} ${PROJECT_SOURCE_DIR}/tests/cli/corrupt/corpus)
    set_tests_properties(fuzz.replay.${t} PROPERTIES LABELS corpus TIMEOUT 600
      ENVIRONMENT "TMPDIR=${CMAKE_CURRENT_BINARY_DIR}")
  endif()
  if(TEXKIT_FUZZ)
    add_executable(texkit_fuzz_${t} fuzz_${t}.cpp)
    target_link_libraries(texkit_fuzz_${t} PRIVATE texkit_fuzz_common)
    texkit_target_settings(texkit_fuzz_${t})
    target_link_options(texkit_fuzz_${t} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
