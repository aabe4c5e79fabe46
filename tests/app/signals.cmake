# Signals through the real binary (docs/spec.md §13–§15): SIGINT, SIGTERM and SIGHUP sent one
# second into `auvmag run` on a survey that takes several seconds cancel it with exit status
# 128 + the signal; what stays is run.json saying "cancelled" and the products it lists, intact
# (their SHA-256), never a product it does not list nor a temporary file. After kill -9 and a
# run to the end, nothing hidden stays either.   -DAUVMAG=path -DOUT=dir
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
include(${CMAKE_CURRENT_LIST_DIR}/../cmake/run_command.cmake)
find_program(timeout_path timeout REQUIRED)

# 680,000 samples: the run takes about five seconds on two idle cores.
run(0 ${AUVMAG} -q simulate --preset nemosens --seed 7 --lines 60 --line-length 1500
    --tie-lines 3 --out ${OUT}/dive)
file(READ "${OUT}/dive/truth.json" truth)
string(JSON start GET "${truth}" foms 0 start)
string(JSON end GET "${truth}" foms 0 end)
file(WRITE "${OUT}/project.json" "{\"logs\": [\"dive/log.csv\"],
  \"calibration\": {\"foms\": [\"${start}/${end}\"]}, \"outputs\": {\"dir\": \"out\"}}\n")

# check_outputs(STATUS): run.json has STATUS; every other file in out/ is a product it lists,
# with its size and SHA-256; no hidden file.
function(check_outputs status)
  file(READ "${OUT}/out/run.json" manifest)
  string(JSON got GET "${manifest}" status)
  if(NOT got STREQUAL status)
    message(FATAL_ERROR "run.json says ${got}, expected ${status}:\n${manifest}")
  endif()
  set(listed run.json)
  string(JSON n LENGTH "${manifest}" products)
  if(n GREATER 0)
    math(EXPR last "${n} - 1")
    foreach(i RANGE ${last})
      string(JSON name GET "${manifest}" products ${i} file)
      string(JSON sha GET "${manifest}" products ${i} sha256)
      file(SHA256 "${OUT}/out/${name}" actual)
      if(NOT actual STREQUAL sha)
        message(FATAL_ERROR "${name}: SHA-256 ${actual}, run.json says ${sha}")
      endif()
      list(APPEND listed ${name})
    endforeach()
  endif()
  file(GLOB present RELATIVE "${OUT}/out" "${OUT}/out/*" "${OUT}/out/.*")
  foreach(name ${present})
    if(NOT name IN_LIST listed)
      message(FATAL_ERROR "out/${name} is left and run.json does not list it (${listed})")
    endif()
  endforeach()
  set(products_listed ${n} PARENT_SCOPE)
endfunction()

foreach(signal_and_status "INT|130" "TERM|143" "HUP|129")
  string(REPLACE "|" ";" pair "${signal_and_status}")
  list(GET pair 0 signal)
  list(GET pair 1 status)
  file(REMOVE_RECURSE "${OUT}/out")
  run(${status} ${timeout_path} --preserve-status -s ${signal} 1 ${AUVMAG} -q run
      ${OUT}/project.json)
  if(NOT stderr MATCHES "auvmag: cancelled")
    message(FATAL_ERROR "SIG${signal}: ${stderr}")
  endif()
  check_outputs(cancelled)
  # The grid comes last: a run cancelled in its first second has not written it.
  if(EXISTS "${OUT}/out/anomaly.tif" OR EXISTS "${OUT}/out/survey.gpkg")
    message(FATAL_ERROR "SIG${signal} one second in left the grid products")
  endif()
  message(STATUS "SIG${signal}: exit ${status}, ${products_listed} products listed as written")
endforeach()

# kill -9 gives no chance to clean up. A GeoTIFF temporary of a writer that cannot be running
# (a pid above Linux's PID_MAX_LIMIT, 2^22) stands for what GDAL leaves then.
file(REMOVE_RECURSE "${OUT}/out")
execute_process(COMMAND ${timeout_path} -s KILL 1 ${AUVMAG} -q run ${OUT}/project.json
                RESULT_VARIABLE killed OUTPUT_QUIET ERROR_QUIET)
# timeout dies by the same signal, which CMake reports in words.
if(NOT killed STREQUAL "Subprocess killed")
  message(FATAL_ERROR "kill -9 one second in: exit ${killed}, expected death by SIGKILL")
endif()
file(WRITE "${OUT}/out/.anomaly.tif.tmp-4194305.tif" "half a GeoTIFF")
file(WRITE "${OUT}/out/.anomaly.tif.tmp-4194305.tif.aux.xml" "<PAMDataset>")
run(0 ${AUVMAG} -q run ${OUT}/project.json)
check_outputs(complete)
if(NOT products_listed EQUAL 6)
  message(FATAL_ERROR "a complete run lists ${products_listed} products, expected 6")
endif()
