add_subdirectory(unit)
add_subdirectory(reference)
add_subdirectory(cli)

# Test programs sit one folder deeper than the tools (tests/unit/, ...):
# the plugin's relative path from them (../lib/texkit) leads here.
file(CREATE_LINK ${CMAKE_BINARY_DIR}/lib ${CMAKE_BINARY_DIR}/tests/lib SYMBOLIC)
