# Benchmark helpers (the comparisons themselves are shell scripts beside this).
add_executable(texkit_bench_floor floor.cpp)
target_link_libraries(texkit_bench_floor PRIVATE OpenImageIO::OpenImageIO)
texkit_target_settings(texkit_bench_floor)
set_target_properties(texkit_bench_floor PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
add_executable(texkit_bench_envfloor envfloor.cpp)
target_link_libraries(texkit_bench_envfloor PRIVATE OpenImageIO::OpenImageIO)
texkit_target_settings(texkit_bench_envfloor)
set_target_properties(texkit_bench_envfloor PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
