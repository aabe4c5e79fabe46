# `auvmag run` on a project with a cleaning key and `auvmag process --cleaning` with the same
# object give the same processed.csv, flag column included, and process prints the counts.
#   -DAUVMAG=path -DOUT=dir
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE "${OUT}")
include(${CMAKE_CURRENT_LIST_DIR}/../cmake/run_command.cmake)

simulate_and_process(${OUT})
file(READ "${OUT}/truth.json" truth)
string(JSON fom_start GET "${truth}" foms 0 start)
string(JSON fom_end GET "${truth}" foms 0 end)
string(JSON line_start GET "${truth}" lines 0 start time)
# The descent from the manoeuvre to the survey altitude, as Unix seconds.
run(0 date -u -d "${fom_end}" +%s.%N)
string(STRIP "${stdout}" descent_start)
run(0 date -u -d "${line_start}" +%s.%N)
string(STRIP "${stdout}" descent_end)
set(cleaning "{\"despike\": [{\"channel\": \"tmi_cal\", \"threshold_nT\": 8, \"width_samples\": 3}],
  \"masks\": [{\"kind\": \"time\", \"reason\": \"descent\", \"start_s\": ${descent_start}, \"end_s\": ${descent_end}}],
  \"lag\": {\"mode\": \"fixed\", \"lag_s\": 0.2}}")
file(WRITE "${OUT}/cleaning.json" "${cleaning}")
file(WRITE "${OUT}/project.json" "{\"logs\": [\"log.csv\"],
  \"calibration\": {\"foms\": [\"${fom_start}/${fom_end}\"]},
  \"cleaning\": ${cleaning},
  \"outputs\": {\"dir\": \"run\"}}")

run(0 ${AUVMAG} process ${OUT}/log.csv --params ${OUT}/params.json --cleaning ${OUT}/cleaning.json
    --out ${OUT}/cleaned.csv)
if(NOT stdout MATCHES "cleaning    despike tmi_cal: [0-9]+ spikes" OR
   NOT stdout MATCHES "mask time \"descent\": ([0-9]+) samples" OR
   NOT stdout MATCHES "lag 0.200 s \\(fixed\\)")
  message(FATAL_ERROR "process did not print the cleaning:\n${stdout}")
endif()
string(REGEX MATCH "mask time \"descent\": ([0-9]+) samples" _ "${stdout}")
if(CMAKE_MATCH_1 LESS 1000)
  message(FATAL_ERROR "the descent mask holds ${CMAKE_MATCH_1} samples")
endif()
run(0 ${AUVMAG} -q run ${OUT}/project.json)
if(NOT stdout MATCHES "cleaning: mask time \"descent\"")
  message(FATAL_ERROR "run did not print the cleaning:\n${stdout}")
endif()

file(STRINGS "${OUT}/cleaned.csv" by_process)
file(STRINGS "${OUT}/run/processed.csv" by_run)
list(GET by_process 0 header)
if(NOT header MATCHES ",anomaly,flag,altitude$")
  message(FATAL_ERROR "processed.csv header: ${header}")
endif()
if(NOT by_process STREQUAL by_run)
  message(FATAL_ERROR "auvmag run and auvmag process --cleaning wrote different processed.csv")
endif()
# Masked rows: flag 2, empty tmi_filt and anomaly, then the altitude.
list(FILTER by_process INCLUDE REGEX ",,[0-9.-]+,,2,[0-9.]+$")
list(LENGTH by_process masked)
if(masked LESS 1000)
  message(FATAL_ERROR "${masked} masked rows with empty tmi_filt and anomaly")
endif()

# A bad cleaning file is refused at its line and column.
file(WRITE "${OUT}/bad.json" "{\n  \"lag\": {\"mode\": \"sometimes\"}\n}")
run(1 ${AUVMAG} process ${OUT}/log.csv --params ${OUT}/params.json --cleaning ${OUT}/bad.json
    --out ${OUT}/unused.csv)
if(NOT stderr MATCHES "bad.json:2:11: key \"lag.mode\": expected \"none\"")
  message(FATAL_ERROR "${stderr}")
endif()
run(2 ${AUVMAG} process ${OUT}/log.csv --params ${OUT}/params.json --lag soon --out ${OUT}/unused.csv)
