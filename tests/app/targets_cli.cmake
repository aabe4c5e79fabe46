# `auvmag targets` on the real binary (docs/spec.md §2.14): the nemosens survey simulated,
# calibrated and processed; targets.csv with the §17.1 header and the wreck first, fitted,
# matched to a known target at its true place; the GeoPackage's two layers; --grid with the
# grid `grid --cell 1.5` writes gives the same list as the built-in gridding; bad input exits
# 1 naming the file, line and column, bad usage 2.   -DAUVMAG=path -DOUT=dir
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE "${OUT}")
include(${CMAKE_CURRENT_LIST_DIR}/../cmake/run_command.cmake)

simulate_and_process(${OUT})
file(READ "${OUT}/truth.json" truth)
string(JSON wreck_lat GET "${truth}" dipoles 0 lat_deg)
string(JSON wreck_lon GET "${truth}" dipoles 0 lon_deg)
file(WRITE "${OUT}/known.csv" "name,lat,lon\nwreck,${wreck_lat},${wreck_lon}\n")

run(0 ${AUVMAG} -q targets ${OUT}/processed.csv --known ${OUT}/known.csv
    --out ${OUT}/targets.csv --gpkg ${OUT}/targets.gpkg)
if(NOT stdout MATCHES "threshold +[0-9.]+ nT/m" OR
   NOT stdout MATCHES "known +wreck: target 1 \\(0\\.[0-4][0-9] m\\)" OR
   NOT stdout MATCHES "wrote [^\n]*targets.csv\nwrote [^\n]*targets.gpkg")
  message(FATAL_ERROR "stdout:\n${stdout}")
endif()
file(STRINGS "${OUT}/targets.csv" rows)
list(GET rows 0 header)
list(GET rows 1 first)
set(expected "id,lat,lon,easting_m,northing_m,depth_m,burial_m,moment_Am2,inclination_deg,declination_deg,amplitude_nT,fit_rms_nT,sigma_h_m,sigma_depth_m,n_samples,status,explained,sigma_moment_Am2,peak_as_nT_per_m,euler_depth_m,picks,length_m,azimuth_deg,review,comment,known_target,known_distance_m")
if(NOT header STREQUAL expected)
  message(FATAL_ERROR "header: ${header}")
endif()
string(REPLACE "," ";" cells "${first}")
list(GET cells 0 id)
list(GET cells 6 burial)
list(GET cells 15 status)
list(GET cells 23 review)
list(GET cells 25 known)
if(NOT id STREQUAL "1" OR NOT status STREQUAL "fitted" OR NOT review STREQUAL "unreviewed" OR
   NOT known STREQUAL "wreck" OR NOT burial MATCHES "^-?[0-9]+\\.[0-9][0-9]$")
  message(FATAL_ERROR "first row: ${first}")
endif()
list(LENGTH rows n)
run(0 ogrinfo -ro -so -al ${OUT}/targets.gpkg)
math(EXPR targets "${n} - 1")
if(NOT stdout MATCHES "Layer name: targets\n.*Feature Count: ${targets}\n" OR
   NOT stdout MATCHES "Layer name: target_traces" OR NOT stdout MATCHES "moment_Am2: Real" OR
   NOT stdout MATCHES "status: String")
  message(FATAL_ERROR "ogrinfo (${targets} targets):\n${stdout}")
endif()

run(0 ${AUVMAG} -q grid ${OUT}/processed.csv --cell 1.5 --out ${OUT}/anomaly.tif)
run(0 ${AUVMAG} -q targets ${OUT}/processed.csv --grid ${OUT}/anomaly.tif --known ${OUT}/known.csv
    --out ${OUT}/targets_grid.csv)
file(READ "${OUT}/targets.csv" built_in)
file(READ "${OUT}/targets_grid.csv" from_grid)
if(NOT built_in STREQUAL from_grid)
  message(FATAL_ERROR "--grid anomaly.tif gave another list than the built-in gridding")
endif()

# A malformed processed.csv: its file, line and column, and no targets.csv.
file(STRINGS "${OUT}/processed.csv" lines LIMIT_COUNT 6)
list(GET lines 5 row)
string(REGEX REPLACE "^([^,]*,[^,]*,[^,]*,)[^,]*" "\\1deep" row "${row}")
list(REMOVE_AT lines 5)
list(APPEND lines "${row}")
list(JOIN lines "\n" text)
file(WRITE "${OUT}/bad.csv" "${text}\n")
run(1 ${AUVMAG} -q targets ${OUT}/bad.csv --out ${OUT}/bad_targets.csv)
if(NOT stderr MATCHES "bad.csv:6:4" OR EXISTS "${OUT}/bad_targets.csv")
  message(FATAL_ERROR "stderr: ${stderr}")
endif()
run(1 ${AUVMAG} -q targets ${OUT}/processed.csv --field anomaly_lev --out ${OUT}/x.csv)
if(NOT stderr MATCHES "anomaly_lev" OR EXISTS "${OUT}/x.csv")
  message(FATAL_ERROR "stderr: ${stderr}")
endif()
run(2 ${AUVMAG} -q targets ${OUT}/processed.csv --min-explained 2 --out ${OUT}/x.csv)
run(2 ${AUVMAG} -q targets ${OUT}/processed.csv)
run(2 ${AUVMAG} -q targets ${OUT}/processed.csv --out ${OUT}/processed.csv)
