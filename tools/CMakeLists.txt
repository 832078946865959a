texkit_add_tool(mipgen)
texkit_add_tool(bumpnormal)
texkit_add_tool(spheremap)
texkit_add_tool(cubemap2sphere)
texkit_add_tool(texrender)
texkit_add_tool(shadowbake)

# texkit-batch (scripts/texkit-batch, bash): the version configured in, then
# beside the tools in the build (where the tests find it on PATH) and in bin.
configure_file(${PROJECT_SOURCE_DIR}/scripts/texkit-batch ${CMAKE_BINARY_DIR}/tools/texkit-batch @ONLY
  FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
install(PROGRAMS ${CMAKE_BINARY_DIR}/tools/texkit-batch DESTINATION ${CMAKE_INSTALL_BINDIR})
