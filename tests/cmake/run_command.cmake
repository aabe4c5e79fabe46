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

# simulate_and_process(OUT): the nemosens survey (seed 5) simulated into OUT, calibrated on its
# simulated FoM and processed: OUT/log.csv, truth.json, params.json, processed.csv. `stdout` is
# what `process` printed.
function(simulate_and_process out)
  run(0 ${AUVMAG} -q simulate --preset nemosens --seed 5 --out ${out})
  file(READ "${out}/truth.json" truth)
  string(JSON start GET "${truth}" foms 0 start)
  string(JSON end GET "${truth}" foms 0 end)
  run(0 ${AUVMAG} -q calibrate ${out}/log.csv --fom ${start}/${end} --out ${out}/params.json)
  run(0 ${AUVMAG} -q process ${out}/log.csv --params ${out}/params.json --out ${out}/processed.csv)
  set(stdout "${stdout}" PARENT_SCOPE)
endfunction()
