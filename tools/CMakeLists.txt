texkit_add_tool(mipgen)
