# `auvmag run` with a target_detection key through the real binary, on the nemosens survey
# (seed 11) with its wreck as a known target: the target table printed, the wreck's row in
# targets.csv within 0.5 m and 0.5 m of depth of the truth (truth.json, through the CSV's
# lat/lon), matched to the known wreck; a project review shows in the review column; an
# out-of-range member is refused at its line.   -DAUVMAG=path -DOUT=dir
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE "${OUT}")
include(${CMAKE_CURRENT_LIST_DIR}/../cmake/run_command.cmake)

run(0 ${AUVMAG} -q simulate --preset nemosens --seed 11 --out ${OUT}/dive)
file(READ "${OUT}/dive/truth.json" truth)
string(JSON start GET "${truth}" foms 0 start)
string(JSON end GET "${truth}" foms 0 end)
string(JSON wreck_lat GET "${truth}" dipoles 0 lat_deg)
string(JSON wreck_lon GET "${truth}" dipoles 0 lon_deg)
string(JSON wreck_depth GET "${truth}" dipoles 0 depth_m)
string(JSON wreck_name GET "${truth}" dipoles 0 name)
if(NOT wreck_name STREQUAL "wreck")
  message(FATAL_ERROR "truth.json's first dipole is ${wreck_name}")
endif()
file(WRITE ${OUT}/known.csv "name,lat,lon\nwreck,${wreck_lat},${wreck_lon}\n")

# project(DETECTION): the project with that target_detection object.
function(project detection)
  file(WRITE ${OUT}/project.json "{\"logs\": [\"dive/log.csv\"], \"targets\": \"known.csv\",
  \"calibration\": {\"foms\": [\"${start}/${end}\"]},
  \"levelling\": {\"model\": \"constant\"}, \"grid\": {\"field\": \"anomaly_lev\"},
  \"target_detection\": ${detection},
  \"outputs\": {\"dir\": \"out\"}}\n")
endfunction()

project("{}")
run(0 ${AUVMAG} -q run ${OUT}/project.json)
if(NOT stdout MATCHES "Targets \\(anomaly_lev, threshold [0-9.]+ nT/m\\): [0-9]+\n"
   OR NOT stdout MATCHES "wrote [^\n]*/out/targets.csv\n")
  message(FATAL_ERROR "no target table:\n${stdout}")
endif()
if(NOT stdout MATCHES "\n +1 fitted +([0-9.]+) +([0-9.]+) +[0-9.]+ [^\n]* unreviewed wreck\n")
  message(FATAL_ERROR "no wreck in the target table:\n${stdout}")
endif()
set(east ${CMAKE_MATCH_1})
set(north ${CMAKE_MATCH_2})

# The wreck's row against the truth: horizontal distance on the WGS84 ellipsoid's local radii.
set(check [=[
import csv, math, sys
lat0, lon0, depth0 = map(float, sys.argv[2:5])
row = next(r for r in csv.DictReader(open(sys.argv[1])) if r["id"] == "1")
a, f = 6378137.0, 1 / 298.257223563
e2 = f * (2 - f)
phi = math.radians(lat0)
m = a * (1 - e2) / (1 - e2 * math.sin(phi) ** 2) ** 1.5
n = a / math.sqrt(1 - e2 * math.sin(phi) ** 2)
dn = math.radians(float(row["lat"]) - lat0) * m
de = math.radians(float(row["lon"]) - lon0) * n * math.cos(phi)
off, ddepth = math.hypot(dn, de), float(row["depth_m"]) - depth0
print("wreck %.3f m off, depth %+.3f m, review %s, known %s" % (off, ddepth, row["review"], row["known_target"]))
sys.exit(0 if off < 0.5 and abs(ddepth) < 0.5 and row["known_target"] == "wreck"
         and row["review"] == sys.argv[5] and row["comment"] == sys.argv[6] else 1)
]=])
execute_process(COMMAND python3 -c "${check}" ${OUT}/out/targets.csv ${wreck_lat} ${wreck_lon}
                        ${wreck_depth} unreviewed ""
                RESULT_VARIABLE far OUTPUT_VARIABLE said)
if(NOT far EQUAL 0)
  message(FATAL_ERROR "targets.csv: ${said}")
endif()
message(STATUS "${said}")

# The analyst accepts it in the project: the review reaches targets.csv.
project("{\"reviews\": [{\"easting_m\": ${east}, \"northing_m\": ${north}, \"review\": \"accepted\", \"comment\": \"dived on\"}]}")
run(0 ${AUVMAG} -q run ${OUT}/project.json)
if(NOT stdout MATCHES "\n +1 fitted [^\n]* accepted +wreck\n")
  message(FATAL_ERROR "review not in the table:\n${stdout}")
endif()
execute_process(COMMAND python3 -c "${check}" ${OUT}/out/targets.csv ${wreck_lat} ${wreck_lon}
                        ${wreck_depth} accepted "dived on"
                RESULT_VARIABLE far OUTPUT_VARIABLE said)
if(NOT far EQUAL 0)
  message(FATAL_ERROR "reviewed targets.csv: ${said}")
endif()

project("{\"noise_factor\": 0}")
run(1 ${AUVMAG} -q run ${OUT}/project.json)
if(NOT stderr MATCHES "project.json:4:24: key \"target_detection.noise_factor\": must be between")
  message(FATAL_ERROR "out-of-range member:\n${stderr}")
endif()
