# `auvmag level` and the levelling key of `auvmag run` on the real binary:
#   - level on the nemosens survey: anomaly_lev added, corrections per profile, the crossover
#     STD after at most 0.6 x before (the day-long dive's structure, smaller), and the same
#     STD from `auvmag crossovers --field anomaly_lev`;
#   - run with "levelling": anomaly_lev in processed.csv and crossovers_summary.json,
#     corrections.csv, and the median warning: absent on nemosens, present on the Sentry-like
#     dive (60 m altitude over a 1,600 nT wreck, a 120 x 80 m box).   -DAUVMAG=path -DOUT=dir
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE "${OUT}")
include(${CMAKE_CURRENT_LIST_DIR}/../cmake/run_command.cmake)

simulate_and_process(${OUT}/nemosens)
set(P ${OUT}/nemosens)

foreach(model constant drift)
  run(0 ${AUVMAG} -q level ${P}/processed.csv --model ${model} --out ${P}/levelled_${model}.csv
      --corrections ${P}/corrections_${model}.csv)
  if(NOT stdout MATCHES "before [^\n]* 30 crossings  STD ([0-9.]+) nT")
    message(FATAL_ERROR "${model}: no before line\n${stdout}")
  endif()
  set(before ${CMAKE_MATCH_1})
  if(NOT stdout MATCHES "after  \\(anomaly_lev\\) +30 crossings  STD ([0-9.]+) nT")
    message(FATAL_ERROR "${model}: no after line\n${stdout}")
  endif()
  set(after ${CMAKE_MATCH_1})
  execute_process(COMMAND python3 -c "import sys; sys.exit(0 if ${after} <= 0.6 * ${before} else 1)"
                  RESULT_VARIABLE better)
  if(NOT better EQUAL 0)
    message(FATAL_ERROR "${model}: crossover STD ${before} -> ${after} nT")
  endif()
  file(STRINGS "${P}/levelled_${model}.csv" head LIMIT_COUNT 1)
  if(NOT head MATCHES ",anomaly_lev$")
    message(FATAL_ERROR "levelled.csv header: ${head}")
  endif()
  file(STRINGS "${P}/corrections_${model}.csv" rows)
  list(LENGTH rows n)
  list(GET rows 0 header)
  if(NOT header STREQUAL "line,offset_nT,drift_nT_per_s,t0,crossings" OR NOT n EQUAL 14)
    message(FATAL_ERROR "corrections: '${header}', ${n} lines")
  endif()
  run(0 ${AUVMAG} -q crossovers ${P}/levelled_${model}.csv --field anomaly_lev
      --summary ${P}/summary_${model}.json --out ${P}/crossovers_${model}.csv)
  file(READ "${P}/summary_${model}.json" summary)
  string(JSON std GET "${summary}" std_nT)
  execute_process(COMMAND python3 -c "import sys; sys.exit(0 if abs(${std} - ${after}) < 1e-3 else 1)"
                  RESULT_VARIABLE same)
  if(NOT same EQUAL 0)
    message(FATAL_ERROR "${model}: crossovers of anomaly_lev STD ${std}, level printed ${after}")
  endif()
endforeach()

run(1 ${AUVMAG} -q level ${P}/processed.csv --hold-profile nowhere --out ${P}/never.csv)
if(NOT stderr MATCHES "hold_profile \"nowhere\" is not a profile" OR EXISTS ${P}/never.csv)
  message(FATAL_ERROR "unknown --hold-profile:\n${stderr}")
endif()

# run_with_levelling(NAME SIMULATE_ARGS...): simulate, then `auvmag run` with levelling on.
function(run_with_levelling name)
  run(0 ${AUVMAG} -q simulate ${ARGN} --out ${OUT}/${name})
  file(READ "${OUT}/${name}/truth.json" truth)
  string(JSON start GET "${truth}" foms 0 start)
  string(JSON end GET "${truth}" foms 0 end)
  file(WRITE ${OUT}/${name}.json "{\"logs\": [\"${name}/log.csv\"],
  \"calibration\": {\"foms\": [\"${start}/${end}\"], \"accept_failed\": true},
  \"crossovers\": {\"fields\": [\"tmi_filt\", \"anomaly\"]},
  \"levelling\": {\"model\": \"constant\"},
  \"outputs\": {\"dir\": \"out-${name}\", \"grid\": \"\", \"geopackage\": \"\"}}\n")
  run(0 ${AUVMAG} -q run ${OUT}/${name}.json)
  set(stderr "${stderr}" PARENT_SCOPE)
  file(READ "${OUT}/out-${name}/crossovers_summary.json" summary)
  string(JSON field GET "${summary}" 2 field)
  string(JSON lev_std GET "${summary}" 2 std_nT)
  string(JSON filt_std GET "${summary}" 0 std_nT)
  string(JSON anomaly_std GET "${summary}" 1 std_nT)
  if(NOT field STREQUAL "anomaly_lev" OR NOT EXISTS ${OUT}/out-${name}/corrections.csv)
    message(FATAL_ERROR "${name}: ${summary}")
  endif()
  file(STRINGS "${OUT}/out-${name}/processed.csv" head LIMIT_COUNT 1)
  if(NOT head MATCHES ",anomaly_lev$")
    message(FATAL_ERROR "${name}: processed.csv header ${head}")
  endif()
  message(STATUS "${name}: crossover STD tmi_filt ${filt_std}, anomaly ${anomaly_std}, anomaly_lev ${lev_std} nT")
endfunction()

run_with_levelling(nemosens_run --preset nemosens --seed 1)
if(stderr MATCHES "levelling raised")
  message(FATAL_ERROR "nemosens: a levelling warning\n${stderr}")
endif()
run_with_levelling(sentry_like --preset sentry --seed 1 --altitude 60 --wreck-nT 1600
                   --line-length 120 --lines 9 --line-spacing 10)
if(NOT stderr MATCHES "warning: per-profile median levelling raised the crossover STD from [0-9.]+ to [0-9.]+ nT \\(tmi_filt → anomaly\\): the anomaly is wider than the profiles; grid anomaly_lev \\(STD [0-9.]+ nT\\) or tmi_filt")
  message(FATAL_ERROR "sentry-like: no median warning\n${stderr}")
endif()
