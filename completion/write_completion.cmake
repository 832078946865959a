# cmake -DTOOL=path -DOUT=file -P write_completion.cmake: OUT = `TOOL --completion bash`.
execute_process(COMMAND ${TOOL} --completion bash OUTPUT_FILE ${OUT}.tmp RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  file(REMOVE ${OUT}.tmp)
  message(FATAL_ERROR "${TOOL} --completion bash failed: ${rc}")
endif()
file(RENAME ${OUT}.tmp ${OUT})
