# The verbs one after the other on the real binary, as a user would chain them:
# simulate -> calibrate -> process -> crossovers -> grid (+ GeoPackage) -> continue,
# checking each product (gdalinfo reads the GeoTIFFs).   -DAUVMAG=path -DOUT=dir
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE "${OUT}")
include(${CMAKE_CURRENT_LIST_DIR}/../cmake/run_command.cmake)

simulate_and_process(${OUT})

# 10 survey lines x 3 tie lines cross 30 times; raw differences are far larger than filtered.
foreach(field tmi_raw tmi_filt)
  run(0 ${AUVMAG} -q crossovers ${OUT}/processed.csv --field ${field}
      --summary ${OUT}/summary_${field}.json --out ${OUT}/crossovers_${field}.csv)
  file(READ "${OUT}/summary_${field}.json" summary)
  string(JSON count_${field} GET "${summary}" count)
  string(JSON std_${field} GET "${summary}" std_nT)
  string(JSON f GET "${summary}" field)
  string(JSON max_abs GET "${summary}" max_abs_nT)
  string(JSON mean GET "${summary}" mean_nT)
  if(NOT f STREQUAL field OR NOT count_${field} EQUAL 30)
    message(FATAL_ERROR "summary ${summary}")
  endif()
endforeach()
if(NOT std_tmi_filt LESS 3 OR NOT std_tmi_raw GREATER 6)
  message(FATAL_ERROR "crossover STD raw ${std_tmi_raw}, filtered ${std_tmi_filt}")
endif()
file(STRINGS "${OUT}/crossovers_tmi_filt.csv" rows)
list(GET rows 0 header)
list(LENGTH rows n)
if(NOT header STREQUAL "time_a,time_b,line_a,line_b,lat,lon,value_a,value_b,difference" OR
   NOT n EQUAL 31)
  message(FATAL_ERROR "crossovers.csv: '${header}', ${n} lines")
endif()

# --per-profile and its older spelling --per-line write the same table: 10 lines and 3 tie lines.
foreach(spelling per-profile per-line)
  run(0 ${AUVMAG} -q crossovers ${OUT}/processed.csv --${spelling} ${OUT}/${spelling}.csv
      --out ${OUT}/crossovers_${spelling}.csv)
  file(STRINGS "${OUT}/${spelling}.csv" rows_${spelling})
endforeach()
list(GET rows_per-profile 0 header)
list(LENGTH rows_per-profile n)
if(NOT rows_per-profile STREQUAL rows_per-line OR NOT header STREQUAL "line,n,mean_nT,std_nT,rms_nT"
   OR NOT n EQUAL 14)
  message(FATAL_ERROR "per-profile table: '${header}', ${n} lines")
endif()

# The grid: WGS 84 / UTM 31N (5.95 E), 1.5 m cells, as gdalinfo reads it.
run(0 ${AUVMAG} -q grid ${OUT}/processed.csv --cell 1.5 --out ${OUT}/anomaly.tif
    --gpkg ${OUT}/survey.gpkg --crossovers ${OUT}/crossovers_tmi_filt.csv)
foreach(tif anomaly anomaly_up10)
  if(tif STREQUAL "anomaly_up10")
    run(0 ${AUVMAG} -q continue ${OUT}/anomaly.tif --height 10 --out ${OUT}/anomaly_up10.tif)
  endif()
  run(0 gdalinfo -json -stats ${OUT}/${tif}.tif)
  string(JSON srs GET "${stdout}" coordinateSystem wkt)
  string(JSON dx GET "${stdout}" geoTransform 1)
  string(JSON dy GET "${stdout}" geoTransform 5)
  string(JSON type GET "${stdout}" bands 0 type)
  string(JSON nodata GET "${stdout}" bands 0 noDataValue)
  if(NOT srs MATCHES "UTM zone 31N" OR NOT srs MATCHES "ID\\[\"EPSG\",32631\\]\\]$" OR
     NOT dx EQUAL 1.5 OR NOT dy EQUAL -1.5 OR NOT type STREQUAL "Float32" OR
     NOT nodata EQUAL -99999)
    message(FATAL_ERROR "${tif}.tif: ${dx} ${dy} ${type} ${nodata}\n${srs}")
  endif()
  string(JSON max GET "${stdout}" bands 0 maximum)
  set(max_${tif} ${max})
endforeach()
# The wreck's hundreds of nT, smaller 10 m higher up.
if(NOT max_anomaly GREATER 100 OR NOT max_anomaly_up10 LESS max_anomaly)
  message(FATAL_ERROR "grid maxima ${max_anomaly} and ${max_anomaly_up10} nT")
endif()
# --gpkg-sample-step and its older spelling --gpkg-samples add the samples layer.
foreach(spelling gpkg-sample-step gpkg-samples)
  run(0 ${AUVMAG} -q grid ${OUT}/processed.csv --cell 6 --out ${OUT}/coarse_${spelling}.tif
      --gpkg ${OUT}/${spelling}.gpkg --${spelling} 100)
  run(0 ogrinfo -so ${OUT}/${spelling}.gpkg samples)
  if(NOT stdout MATCHES "Layer name: samples")
    message(FATAL_ERROR "--${spelling}: no samples layer\n${stdout}")
  endif()
endforeach()
run(0 ogrinfo -so -al ${OUT}/survey.gpkg)
if(NOT stdout MATCHES "Layer name: tracks" OR NOT stdout MATCHES "Layer name: crossovers\n.*Feature Count: 30")
  message(FATAL_ERROR "GeoPackage:\n${stdout}")
endif()
