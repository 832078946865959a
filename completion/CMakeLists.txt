# Bash completion: each tool writes its own script from its CLI11 definitions
# (`TOOL --completion bash`), so the scripts cannot drift from the options.
# Every folder of tools/ is a tool.
file(GLOB tool_dirs LIST_DIRECTORIES true ${CMAKE_SOURCE_DIR}/tools/*)
set(scripts)
foreach(dir ${tool_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/main.cpp)
    get_filename_component(tool ${dir} NAME)
    set(script ${CMAKE_CURRENT_BINARY_DIR}/${tool})
    add_custom_command(OUTPUT ${script}
      COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:${tool}> -DOUT=${script}
              -P ${CMAKE_CURRENT_SOURCE_DIR}/write_completion.cmake
      DEPENDS ${tool} ${CMAKE_CURRENT_SOURCE_DIR}/write_completion.cmake
      COMMENT "Bash completion of ${tool}" VERBATIM)
    list(APPEND scripts ${script})
  endif()
endforeach()
add_custom_target(texkit_completion ALL DEPENDS ${scripts})
install(FILES ${scripts} DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)
