add_subdirectory(unit)
add_subdirectory(reference)
add_subdirectory(cli)
