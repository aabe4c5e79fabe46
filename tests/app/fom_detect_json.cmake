# fom detect --json names each candidate's kind: a simulated MEMS dive logged without attitude
# (a figure-8, found from the offset-corrected field) and the CK-Explorer hand rotation (other).
#   -DAUVMAG=path -DCK=path/to/ck_acc_mag.csv -DOUT=dir
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE "${OUT}")
include(${CMAKE_CURRENT_LIST_DIR}/../cmake/run_command.cmake)

# One candidate in the JSON list `file`, with `kind` and `heading_source` as expected.
function(expect_one file kind source)
  file(READ "${file}" json)
  string(JSON n LENGTH "${json}")
  string(JSON got_kind GET "${json}" 0 kind)
  string(JSON got_source GET "${json}" 0 heading_source)
  if(NOT n EQUAL 1 OR NOT got_kind STREQUAL "${kind}" OR NOT got_source STREQUAL "${source}")
    message(FATAL_ERROR "${file}: ${n} candidates, kind '${got_kind}', source '${got_source}';"
                        " expected 1, '${kind}', '${source}'\n${json}")
  endif()
endfunction()

run(0 ${AUVMAG} -q simulate --preset mems --no-attitude --seed 5 --out ${OUT}/mems)
file(STRINGS "${OUT}/mems/log.csv" header LIMIT_COUNT 2)
list(GET header 1 columns)
if(NOT columns STREQUAL "time,lat,lon,depth,altitude,mag_x,mag_y,mag_z,line,temp")
  message(FATAL_ERROR "--no-attitude wrote the columns ${columns}")
endif()
run(0 ${AUVMAG} -q fom detect ${OUT}/mems/log.csv --json ${OUT}/mems/fom.json)
if(NOT stdout MATCHES "1 candidate manoeuvre\n[^\n]* kind [^\n]*\n 1  [^ ]+  [^ ]+ +[0-9]+  figure8 ")
  message(FATAL_ERROR "the table lacks the kind column:\n${stdout}")
endif()
expect_one(${OUT}/mems/fom.json figure8 mag_xy)

run(0 ${AUVMAG} -q fom detect ${CK} --json ${OUT}/ck.json)
expect_one(${OUT}/ck.json other mag_xy)
file(READ "${OUT}/ck.json" ck)
string(JSON coverage GET "${ck}" 0 sphere_coverage)
if(coverage LESS 0.85)
  message(FATAL_ERROR "CK-Explorer: sphere coverage ${coverage}, expected over 0.85")
endif()
