# `auvmag report` on a fresh project: --out in an out/ that does not exist yet (the chain creates
# it), every file written listed on stdout, and the report in French with --lang fr and, without
# --lang, with a French LC_ALL; --lang en overrides a French locale.   -DAUVMAG=path -DOUT=dir
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
include(${CMAKE_CURRENT_LIST_DIR}/../cmake/run_command.cmake)
find_program(pdftotext_path pdftotext REQUIRED)

run(0 ${AUVMAG} -q simulate --preset nemosens --seed 5 --out ${OUT}/dive)
file(READ "${OUT}/dive/truth.json" truth)
string(JSON start GET "${truth}" foms 0 start)
string(JSON end GET "${truth}" foms 0 end)
file(WRITE "${OUT}/project.json" "{\"logs\": [\"dive/log.csv\"],
  \"calibration\": {\"foms\": [\"${start}/${end}\"]}}\n")

function(report_text pdf)
  run(0 ${pdftotext_path} ${pdf} ${pdf}.txt)
  file(READ "${pdf}.txt" text)
  set(text "${text}" PARENT_SCOPE)
endfunction()

run(0 ${AUVMAG} -q report ${OUT}/project.json --out ${OUT}/out/rapport.pdf --lang fr)
set(expected params.json processed.csv crossovers.csv crossovers_summary.json anomaly.tif
             survey.gpkg run.json rapport.pdf)
foreach(file IN LISTS expected)
  if(NOT stdout MATCHES "wrote [^\n]*/out/${file}\n" OR NOT EXISTS "${OUT}/out/${file}")
    message(FATAL_ERROR "no \"wrote .../out/${file}\" or no file:\n${stdout}")
  endif()
endforeach()
string(REGEX MATCHALL "wrote " lines "${stdout}")
list(LENGTH lines n)
if(NOT n EQUAL 8)
  message(FATAL_ERROR "${n} files listed, expected 8:\n${stdout}")
endif()
report_text(${OUT}/out/rapport.pdf)
if(NOT text MATCHES "Synthèse" OR NOT text MATCHES "Manœuvres d'étalonnage" OR
   text MATCHES "Calibration manoeuvres")
  message(FATAL_ERROR "--lang fr: the report is not in French:\n${text}")
endif()

run(0 ${CMAKE_COMMAND} -E env LC_ALL=fr_FR.UTF-8 ${AUVMAG} -q report ${OUT}/project.json
    --out ${OUT}/locale.pdf)
report_text(${OUT}/locale.pdf)
if(NOT text MATCHES "Synthèse")
  message(FATAL_ERROR "LC_ALL=fr_FR.UTF-8: the report is not in French:\n${text}")
endif()

run(0 ${CMAKE_COMMAND} -E env LC_ALL=fr_FR.UTF-8 ${AUVMAG} -q report ${OUT}/project.json
    --out ${OUT}/english.pdf --lang en)
report_text(${OUT}/english.pdf)
if(NOT text MATCHES "Calibration manoeuvres" OR text MATCHES "Synthèse")
  message(FATAL_ERROR "--lang en: the report is not in English:\n${text}")
endif()
run(2 ${AUVMAG} report ${OUT}/project.json --out ${OUT}/x.pdf --lang de)
message(STATUS "report: fresh out/ created, 8 files listed, French and English as asked")
