# End-to-end and contract tests: one shell script per case, each registered
# with CTest on its own. Scripts get the tool folder and a scratch folder.
# Under the sanitizers every process starts in about 1.2 s instead of 0.4 s
# (the shadow memory, and a full stack for each allocation so that the leak
# suppressions match), and the corpus cases start hundreds: three times the
# time before a case counts as hung.
if(TEXKIT_SANITIZE)
  set(TEXKIT_CLI_TIMEOUT 900)
else()
  set(TEXKIT_CLI_TIMEOUT 300)
endif()
file(GLOB TEXKIT_CLI_CASES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.sh)
foreach(script ${TEXKIT_CLI_CASES})
  get_filename_component(case ${script} NAME_WE)
  get_filename_component(dir ${script} DIRECTORY)
  get_filename_component(tool ${dir} NAME)
  # Exit 77 is a skip (a case that cannot run here: no Slurm, pngcheck,
  # script(1) or make), which ctest reports as skipped, not as passed; the
  # cluster cases fail instead under CI (cluster/slurm.bash).
  add_test(NAME cli.${tool}.${case}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_case.sh ${script})
  set_tests_properties(cli.${tool}.${case} PROPERTIES
    ENVIRONMENT "TEXKIT_BIN=${CMAKE_BINARY_DIR}/tools;TEXKIT_GLREF=${CMAKE_BINARY_DIR}/tests/reference/texkit_glref;TEXKIT_SRC=${CMAKE_SOURCE_DIR};TEXKIT_SCRATCH=${CMAKE_CURRENT_BINARY_DIR}/scratch/${tool}.${case};TEXKIT_SANITIZED=${TEXKIT_SANITIZE}"
    TIMEOUT ${TEXKIT_CLI_TIMEOUT}
    SKIP_RETURN_CODE 77)
  # Labels for ctest -L (make test-sanitize runs unit|contract|corpus):
  # contract*.sh hold every tool to the command-line contract, corrupt/*.sh
  # run the bad-file corpus.
  if(case MATCHES "^contract")
    set_property(TEST cli.${tool}.${case} APPEND PROPERTY LABELS contract)
  endif()
  if(tool STREQUAL "corrupt")
    set_property(TEST cli.${tool}.${case} APPEND PROPERTY LABELS corpus)
  endif()
endforeach()
# The samples build runs make -j2 itself, twice from clean: two processors,
# and the time of two builds on a loaded machine.
if(TEST cli.samples.build)
  set_tests_properties(cli.samples.build PROPERTIES PROCESSORS 2 TIMEOUT 900)
endif()
# The fault cases run a tool a hundred times or more (concurrent writers,
# kills at random moments): two processors, and time for a loaded machine,
# where starting a tool alone can take seconds.
foreach(case concurrent_writers sigkill_random)
  if(TEST cli.faults.${case})
    set_tests_properties(cli.faults.${case} PROPERTIES PROCESSORS 2 TIMEOUT 900)
  endif()
endforeach()
# The cluster cases (and texkit-batch(1)'s examples) start a one-node Slurm
# cluster of two CPUs (one at a time: RESOURCE_LOCK slurm) and wait for its
# job arrays, on a loaded machine.
get_property(texkit_tests DIRECTORY PROPERTY TESTS)
foreach(test ${texkit_tests})
  if(test MATCHES "^cli\\.cluster\\." OR test STREQUAL "cli.common.man_examples_texkit-batch")
    set_tests_properties(${test} PROPERTIES RESOURCE_LOCK slurm PROCESSORS 2 TIMEOUT 900)
  endif()
endforeach()
