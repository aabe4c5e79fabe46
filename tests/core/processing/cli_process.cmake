# `auvmag process` on the real binary: simulate nemosens -> calibrate on the simulated FoM ->
# process -> processed.csv with the docs/spec.md §4 header, the flag and altitude columns, one row per
# sample, the 13 simulated profiles; bad input exits 1, bad usage 2.   -DAUVMAG=path -DOUT=dir -DIAGA=file
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE "${OUT}")
include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/run_command.cmake)

simulate_and_process(${OUT})
if(NOT stdout MATCHES "samples +36534 at 10.00 Hz" OR NOT stdout MATCHES "profiles +13 \\(from the log")
  message(FATAL_ERROR "summary:\n${stdout}")
endif()
file(STRINGS "${OUT}/processed.csv" rows)
list(LENGTH rows n)
list(GET rows 0 header)
if(NOT header STREQUAL "time,lat,lon,depth,line,tmi_raw,tmi_cal,tmi_filt,igrf_f,anomaly,flag,altitude" OR
   NOT n EQUAL 36535)
  message(FATAL_ERROR "header '${header}', ${n} lines")
endif()
run(0 ${AUVMAG} -q process ${OUT}/log.csv --params ${OUT}/params.json --detect-profiles
    --base-station ${IAGA} --out ${OUT}/processed_base.csv)
if(NOT stdout MATCHES "found from the track" OR NOT stdout MATCHES "outside the base station TST")
  message(FATAL_ERROR "summary:\n${stdout}")
endif()
run(1 ${AUVMAG} -q process ${OUT}/log.csv --params ${OUT}/missing.json --out ${OUT}/x.csv)
run(1 ${AUVMAG} -q process ${OUT}/log.csv --params ${OUT}/params.json --lowpass 7 --out ${OUT}/x.csv)
if(NOT stderr MATCHES "Nyquist" OR EXISTS "${OUT}/x.csv")
  message(FATAL_ERROR "stderr: ${stderr}")
endif()
run(2 ${AUVMAG} -q process ${OUT}/log.csv --params ${OUT}/params.json --order 0 --out ${OUT}/x.csv)
