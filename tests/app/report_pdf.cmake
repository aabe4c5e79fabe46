# `auvmag report` on a simulated nemosens survey through the real binary, read back with
# poppler-utils: the PDF shows the numbers of params.json and crossovers_summary.json (as the
# report prints them), every page has text and ink, two pages are the maps, the figures carry
# their units, and Ctrl-C cancels. The sample PDF and 60 dpi PNGs of its pages stay in OUT for
# a look.   -DAUVMAG=path -DOUT=dir
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
include(${CMAKE_CURRENT_LIST_DIR}/../cmake/run_command.cmake)

foreach(tool pdftotext pdftoppm pdfinfo)
  find_program(${tool}_path ${tool} REQUIRED)
endforeach()

include(${CMAKE_CURRENT_LIST_DIR}/../cmake/fixed.cmake)

# The rounding itself, on values whose printf output is known.
foreach(case "1.0012345|6|1.001235" "-0.25|1|-0.3" "3.2e-05|4|0.0000" "1.5E+02|2|150.00"
             "99.995|2|100.00" "12|2|12.00" "-5.6e-3|2|-0.01")
  string(REPLACE "|" ";" case "${case}")
  list(GET case 0 v)
  list(GET case 1 d)
  list(GET case 2 want)
  fixed(${v} ${d} got)
  if(NOT got STREQUAL want)
    message(FATAL_ERROR "fixed(${v} ${d}) = ${got}, expected ${want}")
  endif()
endforeach()

# A survey with known truth, its wreck and two objects as targets.
run(0 ${AUVMAG} -q simulate --preset nemosens --seed 5 --out ${OUT}/dive)
file(READ "${OUT}/dive/truth.json" truth)
string(JSON start GET "${truth}" foms 0 start)
string(JSON end GET "${truth}" foms 0 end)
set(targets "name,lat,lon\n")
foreach(i 0 1 2)
  string(JSON name GET "${truth}" dipoles ${i} name)
  string(JSON lat GET "${truth}" dipoles ${i} lat_deg)
  string(JSON lon GET "${truth}" dipoles ${i} lon_deg)
  string(APPEND targets "${name},${lat},${lon}\n")
endforeach()
file(WRITE "${OUT}/targets.csv" "${targets}")
file(WRITE "${OUT}/project.json" "{\"logs\": [\"dive/log.csv\"], \"targets\": \"targets.csv\",
  \"calibration\": {\"foms\": [\"${start}/${end}\"]}, \"outputs\": {\"dir\": \"out\"}}\n")

# Ctrl-C one second into the chain of a 680,000-sample survey (about five seconds; the preset's
# own runs in under half a second): cancelled, exit 130 (128 + SIGINT), no report.
find_program(timeout_path timeout REQUIRED)
run(0 ${AUVMAG} -q simulate --preset nemosens --seed 5 --lines 60 --line-length 1500 --out ${OUT}/long)
file(WRITE "${OUT}/long.json" "{\"logs\": [\"long/log.csv\"],
  \"calibration\": {\"foms\": [\"${start}/${end}\"]}, \"outputs\": {\"dir\": \"long_out\"}}\n")
run(130 ${timeout_path} --preserve-status -s INT 1 ${AUVMAG} report ${OUT}/long.json
    --out ${OUT}/report.pdf)
if(NOT stderr MATCHES "cancelled" OR EXISTS "${OUT}/report.pdf")
  message(FATAL_ERROR "Ctrl-C did not cancel the report:\n${stderr}")
endif()

run(0 ${AUVMAG} report ${OUT}/project.json --out ${OUT}/report.pdf)
if(NOT stdout MATCHES "wrote [^\n]*report\\.pdf\n$" OR NOT stdout MATCHES "wrote [^\n]*params\\.json")
  message(FATAL_ERROR "report stdout:\n${stdout}")
endif()
run(0 ${pdfinfo_path} ${OUT}/report.pdf)
string(REGEX MATCH "Pages: +([0-9]+)" ignored "${stdout}")
set(pages ${CMAKE_MATCH_1})
# Title (summary and files, then the settings), 1 manoeuvre, parameters, stability, tables,
# 2 maps, chain and warnings.
if(NOT pages EQUAL 9)
  message(FATAL_ERROR "${pages} pages:\n${stdout}")
endif()
if(NOT stdout MATCHES "Page size: +59[45](\\.[0-9]*)? x 84[12](\\.[0-9]*)? pts \\(A4\\)")
  message(FATAL_ERROR "not A4:\n${stdout}")
endif()

run(0 ${pdftotext_path} -layout ${OUT}/report.pdf ${OUT}/report.txt)
file(READ "${OUT}/report.txt" text)

# The final parameters of params.json, with the report's decimals (S 6, u 4 in degrees, O 2).
file(READ "${OUT}/out/params.json" params)
foreach(spec "S|6" "u_deg|4" "O_nT|2")
  string(REPLACE "|" ";" spec "${spec}")
  list(GET spec 0 key)
  list(GET spec 1 decimals)
  foreach(i 0 1 2)
    string(JSON v GET "${params}" ${key} ${i})
    fixed(${v} ${decimals} shown)
    string(JSON s GET "${params}" sigma ${key} ${i})
    fixed(${s} ${decimals} sigma_shown)
    string(REPLACE "." "\\." shown_re "${shown}")
    string(REPLACE "." "\\." sigma_re "${sigma_shown}")
    if(NOT text MATCHES "[^0-9.]${shown_re} +${sigma_re}[^0-9]")
      message(FATAL_ERROR "params.json ${key}[${i}] = ${v} (sigma ${s}) is not in the report as "
                          "'${shown} ${sigma_shown}'")
    endif()
  endforeach()
endforeach()
# Table 1: STD raw -> calibrated of the FoM.
string(JSON std_raw GET "${params}" foms 0 std_raw_nT)
string(JSON std_cal GET "${params}" foms 0 std_cal_nT)
fixed(${std_raw} 2 std_raw)
fixed(${std_cal} 2 std_cal)
if(NOT text MATCHES "${std_raw} → ${std_cal}")
  message(FATAL_ERROR "Table 1 STD ${std_raw} → ${std_cal} is not in the report")
endif()

# The verdict of params.json (docs/spec.md §3.7), and its calibrated residual RMS.
string(JSON verdict GET "${params}" quality verdict)
string(JSON cal_rms GET "${params}" quality calibrated_rms_nT)
fixed(${cal_rms} 2 cal_rms)
if(NOT text MATCHES "Quality verdict: ${verdict}" OR NOT text MATCHES "${cal_rms} nT")
  message(FATAL_ERROR "the verdict '${verdict}' (${cal_rms} nT) is not in the report")
endif()

# Table 2: every row of crossovers_summary.json.
file(READ "${OUT}/out/crossovers_summary.json" summary)
string(JSON fields LENGTH "${summary}")
if(NOT fields EQUAL 4)
  message(FATAL_ERROR "crossovers_summary.json: ${summary}")
endif()
foreach(i 0 1 2 3)
  string(JSON field GET "${summary}" ${i} field)
  string(JSON count GET "${summary}" ${i} count)
  set(row "${field} +${count}")
  foreach(key std_nT max_abs_nT mean_nT)
    string(JSON v GET "${summary}" ${i} ${key})
    fixed(${v} 2 shown)
    string(REPLACE "." "\\." shown "${shown}")
    string(APPEND row " +${shown}")
  endforeach()
  if(NOT count EQUAL 30 OR NOT text MATCHES "${row}")
    message(FATAL_ERROR "Table 2 row '${row}' is not in the report")
  endif()
endforeach()

# The files by name and SHA-256 (as run.json lists them), never by the analyst's paths.
file(SHA256 "${OUT}/dive/log.csv" log_sha256)
file(SHA256 "${OUT}/out/params.json" params_sha256)
foreach(sha ${log_sha256} ${params_sha256})
  if(NOT text MATCHES "${sha}")
    message(FATAL_ERROR "the SHA-256 ${sha} is not in the report")
  endif()
endforeach()
string(FIND "${text}" "${OUT}" absolute_at)
if(NOT absolute_at EQUAL -1 OR NOT text MATCHES "log\\.csv")
  message(FATAL_ERROR "the report names ${OUT}/... or not log.csv:\n${text}")
endif()

# Units on the figures' axes, the targets on the maps, the software version.
foreach(label "East \\(m\\)" "North \\(m\\)" "Heading \\(°\\)" "Pitch \\(°\\)" "Roll \\(°\\)"
              "Time since start \\(s\\)" "F − F_ref, raw \\(nT\\)" "F − F_ref, calibrated \\(nT\\)"
              "Crossover difference \\(nT\\)" "Easting \\(m\\), UTM zone 31N" "Northing \\(m\\)"
              "u1 \\(°\\)" "O1 \\(nT\\)" "wreck" "object-1" "auvmag ${VERSION}"
              "Raw anomaly map" "Calibrated anomaly map" "Processing chain" "Every warning raised")
  if(NOT text MATCHES "${label}")
    message(FATAL_ERROR "'${label}' is not in the report")
  endif()
endforeach()

# Every page has text and ink (pdftoppm at 20 dpi); two of them are the maps.
math(EXPR last "${pages}")
set(map_pages "")
foreach(page RANGE 1 ${last})
  run(0 ${pdftotext_path} -f ${page} -l ${page} -layout ${OUT}/report.pdf -)
  string(STRIP "${stdout}" page_text)
  string(LENGTH "${page_text}" chars)
  if(chars LESS 100)
    message(FATAL_ERROR "page ${page} has only ${chars} characters of text")
  endif()
  if(page_text MATCHES "anomaly map")
    list(APPEND map_pages ${page})
  endif()
  run(0 ${pdftoppm_path} -gray -r 20 -f ${page} -l ${page} ${OUT}/report.pdf ${OUT}/ink)
  file(GLOB pgm "${OUT}/ink*.pgm")
  file(READ "${pgm}" hex HEX)
  file(REMOVE ${pgm})
  string(LENGTH "${hex}" n)
  math(EXPR pixels "${n} / 2")
  string(REGEX REPLACE "([0-9a-f][0-9a-f])" "\\1;" bytes "${hex}")
  list(FILTER bytes EXCLUDE REGEX "^f")
  list(LENGTH bytes ink)
  math(EXPR ink_per_mille "1000 * ${ink} / ${pixels}")
  if(ink_per_mille LESS 10)
    message(FATAL_ERROR "page ${page} is blank: ${ink_per_mille} per mille of its pixels are inked")
  endif()
endforeach()
list(LENGTH map_pages maps)
if(NOT maps EQUAL 2)
  message(FATAL_ERROR "map pages: ${map_pages}")
endif()

run(0 ${pdftoppm_path} -r 60 -png ${OUT}/report.pdf ${OUT}/page)
