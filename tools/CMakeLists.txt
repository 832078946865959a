texkit_add_tool(mipgen)
texkit_add_tool(bumpnormal)
texkit_add_tool(spheremap)
texkit_add_tool(cubemap2sphere)
