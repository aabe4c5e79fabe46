# run(EXPECTED_EXIT COMMAND...): runs a command, fails the script unless it exits with
# EXPECTED_EXIT, and leaves its output in `stdout` and `stderr`. Included by the CLI scripts.
function(run expect)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                  TIMEOUT 300)
  if(NOT rc EQUAL expect)
    message(FATAL_ERROR "${ARGN}\nexit ${rc}, expected ${expect}\n${out}\n${err}")
  endif()
  set(stdout "${out}" PARENT_SCOPE)
  set(stderr "${err}" PARENT_SCOPE)
endfunction()
