# Command-line tests in the manner of GeographicLib's tools tests: the real `auvmag` binary on
# published values and on bad input, checking the exit status (docs/spec.md §13).
set(RUN_CLI ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake)
set(DATA ${AUVMAG_TEST_DATA_DIR})
set(SAMPLE ${CMAKE_SOURCE_DIR}/resources/sample)

# auvmag_cli_test(<name> EXIT n ARGS ... [STDOUT re] [STDERR re] [NOT_STDOUT re]
#                 [NUMBERS n1 n2 ...] [TOLERANCE t] [ABSENT file])
function(auvmag_cli_test name)
  cmake_parse_arguments(C "" "EXIT;STDOUT;STDERR;NOT_STDOUT;TOLERANCE;ABSENT" "ARGS;NUMBERS" ${ARGN})
  set(defs -DEXIT=${C_EXIT})
  if(DEFINED C_ABSENT)
    list(APPEND defs "-DABSENT=${C_ABSENT}")
  endif()
  if(DEFINED C_STDOUT)
    list(APPEND defs "-DSTDOUT_REGEX=${C_STDOUT}")
  endif()
  if(DEFINED C_STDERR)
    list(APPEND defs "-DSTDERR_REGEX=${C_STDERR}")
  endif()
  if(DEFINED C_NOT_STDOUT)
    list(APPEND defs "-DSTDOUT_NOT_REGEX=${C_NOT_STDOUT}")
  endif()
  if(DEFINED C_NUMBERS)
    string(REPLACE ";" "\\;" numbers "${C_NUMBERS}")
    list(APPEND defs "-DNUMBERS=${numbers}" "-DTOLERANCE=${C_TOLERANCE}")
  endif()
  set(cmd "$<TARGET_FILE:auvmag>;${C_ARGS}")
  add_test(NAME cli/${name} COMMAND ${CMAKE_COMMAND} "-DCMD=${cmd}" ${defs} -P ${RUN_CLI})
  set_tests_properties(cli/${name} PROPERTIES TIMEOUT 180)
endfunction()

auvmag_cli_test(version EXIT 0 ARGS --version STDOUT "^auvmag ${PROJECT_VERSION}\n$")
# Only working verbs are listed.
auvmag_cli_test(help EXIT 0 ARGS --help
  STDOUT "info.*igrf.*simulate.*fom.*calibrate.*process.*crossovers.*grid.*continue.*transform.*run.*report")
auvmag_cli_test(no_verb EXIT 2 ARGS "" STDERR "subcommand")
auvmag_cli_test(unknown_verb EXIT 2 ARGS frobnicate)
auvmag_cli_test(igrf_help EXIT 0 ARGS igrf --help STDOUT "LAT.*LON.*HEIGHT_M.*TIME")

# IGRF values: NOAA NCEI calculator, São Paulo 2024-01-01, 700 m (tests/data/igrf/
# reference_values.csv row noaa-sao-paulo-2024-01-01; F = |(X, Y, Z)|), printed to 0.1 nT.
auvmag_cli_test(igrf_noaa_sao_paulo EXIT 0 ARGS igrf -23.5 -43.7 700 2024-01-01
  NUMBERS 15700.20 -6573.20 -15568.50 23066.89 TOLERANCE 0.15)
# igrf14syn, geodetic test file line 4: 2012.2, 77.18 km, colatitude 4.81, longitude 190.69.
auvmag_cli_test(igrf_igrf14syn_decimal_year EXIT 0 ARGS igrf 85.19 190.69 77180 2012.2
  NUMBERS 750.04 394.68 55395.17 55401.65 TOLERANCE 0.10)
auvmag_cli_test(igrf_iso_time EXIT 0 ARGS igrf 43.05 5.95 -30 2024-05-01T09:00:00Z
  STDOUT "^-?[0-9]+\\.[0-9][0-9] -?[0-9]+\\.[0-9][0-9] -?[0-9]+\\.[0-9][0-9] [0-9]+\\.[0-9][0-9]\n$")
auvmag_cli_test(igrf_before_1900 EXIT 1 ARGS igrf 0 0 0 1899-12-31 STDERR "1900.*2030")
auvmag_cli_test(igrf_after_2030 EXIT 1 ARGS igrf 0 0 0 2030-06-01 STDERR "1900.*2030")
auvmag_cli_test(igrf_bad_time EXIT 1 ARGS igrf 0 0 0 yesterday STDERR "ISO 8601")
auvmag_cli_test(igrf_latitude_out_of_range EXIT 2 ARGS igrf 95 0 0 2024-01-01)
auvmag_cli_test(igrf_height_out_of_range EXIT 2 ARGS igrf 43 5 -7000000 2024-01-01
  STDERR "HEIGHT_M.*not in range")
auvmag_cli_test(igrf_missing_argument EXIT 2 ARGS igrf 43 6 0)

# `auvmag info` on the bundled two-stream sample (mag 10 Hz, nav 5 Hz; resources/sample).
auvmag_cli_test(info_sample EXIT 0 ARGS info ${SAMPLE}/mag.csv ${SAMPLE}/nav.csv
  STDOUT "samples +12675\n.*rate +10\\.000 Hz.*2024-05-01T09:00:00\\.000Z.*lat.*lon.*depth.*line.*gaps +none.*lat +43\\.0498[0-9]+ to 43\\.0512[0-9]+ deg")
# The real MagNav record: no position, 1000 samples at 10 Hz with f_ref.
auvmag_cli_test(info_magnav EXIT 0 ARGS info ${DATA}/magnav/sgl_flux_a.csv
  STDOUT "samples +1000\n.*rate +10\\.000 Hz.*f_ref.*position +none")
auvmag_cli_test(info_missing_file EXIT 1 ARGS info ${DATA}/does_not_exist.csv
  STDERR "does_not_exist\\.csv")
auvmag_cli_test(info_no_file EXIT 2 ARGS info)

# simulate: a known preset writes the three files; an unknown preset is a usage error.
auvmag_cli_test(simulate_help EXIT 0 ARGS simulate --help STDOUT "--preset.*--seed.*--out.*--lines")
auvmag_cli_test(simulate_unknown_preset EXIT 2 ARGS simulate --preset remus --out ${CMAKE_BINARY_DIR}/test-output/cli-simulate-bad
  STDERR "remus")
auvmag_cli_test(simulate_sentry EXIT 0
  ARGS -q simulate --preset sentry --seed 3 --out ${CMAKE_BINARY_DIR}/test-output/cli-simulate
  STDOUT "wrote .*: [0-9]+ samples at 10 Hz, 2024-05-01T09:00:00.000Z to .*manoeuvre   spins ")
auvmag_cli_test(simulate_bad_start EXIT 2 ARGS simulate --preset sentry --start yesterday --out ${CMAKE_BINARY_DIR}/test-output/cli-simulate-bad
  STDERR "ISO 8601")

# `auvmag calibrate` and `auvmag fom detect` (core/calibration). MagNav's record has f_ref but
# no position; its straight flight cannot determine a full calibration, and the report says so.
set(MAGNAV ${DATA}/magnav/sgl_flux_a.csv)
set(MAGNAV_FOM 2020-06-29T16:00:00Z/2020-06-29T16:01:39.9Z)
set(CAL_OUT ${CMAKE_BINARY_DIR}/test-output)
auvmag_cli_test(calibrate_help EXIT 0 ARGS calibrate --help
  STDOUT "--fom.*--reference.*--strategy.*joint.*best.*--out")
auvmag_cli_test(calibrate_magnav_column EXIT 0
  ARGS -q calibrate ${MAGNAV} --fom ${MAGNAV_FOM} --reference column --out ${CAL_OUT}/cli_magnav_params.json
  STDOUT "reference +column.*1000 +252\\.3[0-9] -> +[0-9.]+.*not determined by.*held at their prior.*quality: poor.*wrote")
# An output named like an input, or two outputs with one name, are refused before any reading
# (exit 2, both named); the input is left as it was (issue 12 cases 1 and 2).
set(GUARD ${CAL_OUT}/cli_path_guard)
file(MAKE_DIRECTORY ${GUARD})
configure_file(${MAGNAV} ${GUARD}/v.csv COPYONLY)
auvmag_cli_test(process_out_over_log EXIT 2
  ARGS -q process ${GUARD}/v.csv --params ${GUARD}/none.json --out ${GUARD}/./v.csv
  STDERR "--out '[^']*/\\./v\\.csv' is the same file as the input LOG '[^']*/v\\.csv': writing it would destroy the input")
auvmag_cli_test(calibrate_out_over_log EXIT 2
  ARGS -q calibrate ${GUARD}/v.csv --fom ${MAGNAV_FOM} --reference column --out ${GUARD}/sub/../v.csv
  STDERR "is the same file as the input LOG")
auvmag_cli_test(fom_detect_json_over_log EXIT 2
  ARGS -q fom detect ${GUARD}/v.csv --json ${GUARD}/v.csv STDERR "--json '.*' is the same file as the input LOG")
auvmag_cli_test(grid_out_is_gpkg EXIT 2
  ARGS -q grid ${GUARD}/p.csv --cell 1.5 --out ${GUARD}/g.tif --gpkg ${GUARD}/./g.tif
  STDERR "--out '[^']*g\\.tif' and --gpkg '[^']*g\\.tif' name the same file: one product would replace the other")
auvmag_cli_test(crossovers_summary_is_out EXIT 2
  ARGS -q crossovers ${GUARD}/p.csv --out ${GUARD}/x.dat --summary ${GUARD}/x.dat
  STDERR "--out .* and --summary .* name the same file")
# A project whose products name its own log or the project file itself.
file(WRITE ${GUARD}/over_log.json
  "{\"logs\": [\"v.csv\"], \"calibration\": {\"foms\": \"detect\"},\n"
  " \"outputs\": {\"dir\": \".\", \"processed\": \"v.csv\"}}\n")
file(WRITE ${GUARD}/over_project.json
  "{\"logs\": [\"v.csv\"], \"calibration\": {\"foms\": \"detect\"},\n"
  " \"outputs\": {\"dir\": \".\", \"params\": \"over_project.json\"}}\n")
auvmag_cli_test(run_processed_over_log EXIT 2 ARGS -q run ${GUARD}/over_log.json
  STDERR "outputs.processed '[^']*v\\.csv' is the same file as the input logs\\[0\\]")
auvmag_cli_test(run_params_over_project EXIT 2 ARGS -q run ${GUARD}/over_project.json
  STDERR "outputs.params '[^']*over_project\\.json' is the same file as the input the project file")
auvmag_cli_test(path_guard_left_the_log EXIT 0 ARGS -q info ${GUARD}/v.csv
  STDOUT "samples +1000")
set_tests_properties(cli/path_guard_left_the_log PROPERTIES
  DEPENDS "cli/process_out_over_log;cli/calibrate_out_over_log;cli/fom_detect_json_over_log;cli/run_processed_over_log")

# The verdict (docs/spec.md §3.7) on the CK-Explorer rotation: good with the default offset
# limit; with a limit of half the field the fit cannot reach the 39 uT offset, does worse than
# offsets alone, and nothing is written unless --accept-failed.
set(CK ${DATA}/real/ck_explorer_rotation/ck_acc_mag.csv)
set(CK_FOM 2000-01-01T00:00:00Z/2000-01-01T00:01:59.99Z)
auvmag_cli_test(calibrate_ck_good EXIT 0
  ARGS -q calibrate ${CK} --fom ${CK_FOM} --reference column --out ${CAL_OUT}/cli_ck_params.json
  STDOUT "quality: good[\n]+wrote")
auvmag_cli_test(calibrate_ck_failed EXIT 1
  ARGS -q calibrate ${CK} --fom ${CK_FOM} --reference column --offset-limit-factor 0.5
       --out ${CAL_OUT}/cli_ck_failed.json
  STDOUT "quality: failed\n  - the calibrated residual \\(RMS [0-9.]+ nT\\) is no better than fitting the offsets alone \\(RMS 818\\.4 nT\\)"
  NOT_STDOUT "wrote"
  STDERR "the calibration failed: .*pass --accept-failed to write it anyway"
  ABSENT ${CAL_OUT}/cli_ck_failed.json)
auvmag_cli_test(calibrate_ck_accept_failed EXIT 0
  ARGS -q calibrate ${CK} --fom ${CK_FOM} --reference column --offset-limit-factor 0.5
       --accept-failed --out ${CAL_OUT}/cli_ck_accepted.json
  STDOUT "quality: failed.*wrote")
auvmag_cli_test(calibrate_magnav_igrf_needs_position EXIT 1
  ARGS -q calibrate ${MAGNAV} --fom ${MAGNAV_FOM} --out ${CAL_OUT}/cli_unused.json
  STDERR "the log has no lat/lon/depth: use --reference column with an f_ref column")
auvmag_cli_test(calibrate_fom_outside_log EXIT 1
  ARGS -q calibrate ${MAGNAV} --fom 2020-06-29T17:00:00Z/2020-06-29T17:05:00Z --reference column
       --out ${CAL_OUT}/cli_unused.json
  STDERR "outside the log, which spans 2020-06-29T16:00:00.000Z to 2020-06-29T16:01:39.900Z")
auvmag_cli_test(calibrate_too_few_samples EXIT 1
  ARGS -q calibrate ${MAGNAV} --fom 2020-06-29T16:00:00Z/2020-06-29T16:00:02Z --reference column
       --out ${CAL_OUT}/cli_unused.json
  STDERR "holds only 21 usable samples.*at least 50")
auvmag_cli_test(calibrate_bad_interval EXIT 1
  ARGS -q calibrate ${MAGNAV} --fom 2020-06-29T16:00:00Z --reference column --out ${CAL_OUT}/cli_unused.json
  STDERR "START/END")
auvmag_cli_test(calibrate_bad_reference EXIT 2
  ARGS calibrate ${MAGNAV} --fom ${MAGNAV_FOM} --reference wmm --out ${CAL_OUT}/cli_unused.json)
auvmag_cli_test(calibrate_missing_fom EXIT 2 ARGS calibrate ${MAGNAV} --out ${CAL_OUT}/cli_unused.json)
auvmag_cli_test(fom_detect_magnav EXIT 0 ARGS -q fom detect ${MAGNAV} --json ${CAL_OUT}/cli_fom.json
  STDOUT "^0 candidate manoeuvres\n")
auvmag_cli_test(fom_needs_detect EXIT 2 ARGS fom)
add_test(NAME cli/fom_detect_kind_json
  COMMAND ${CMAKE_COMMAND} -DAUVMAG=$<TARGET_FILE:auvmag>
          -DCK=${DATA}/real/ck_explorer_rotation/ck_acc_mag.csv
          -DOUT=${CMAKE_BINARY_DIR}/test-output/cli-fom-detect -P ${CMAKE_CURRENT_SOURCE_DIR}/fom_detect_json.cmake)

# Bad dive logs (tests/data/io/bad): refused with exit status 1 and a message naming
# file:line:column, never a crash or a hang.
set(BAD ${DATA}/io/bad)
foreach(case_and_regex
    "empty|empty\\.csv:1:1: empty file"
    "header_only|header_only\\.csv:1: header only"
    "missing_column|missing_column\\.csv:1: missing required column mag_z"
    "binary_garbage|binary_garbage\\.bin:1:1: binary content"
    "nul_in_data|nul_in_data\\.csv:3:28: binary content"
    "all_rows_skipped|all_rows_skipped\\.csv:2:5: nothing usable"
    "semicolon_decimal_comma|semicolon_decimal_comma\\.csv:2:2: .*--format layout\\.json")
  string(REPLACE "|" ";" parts "${case_and_regex}")
  list(GET parts 0 case)
  list(GET parts 1 regex)
  set(file ${BAD}/${case}.csv)
  if(case STREQUAL "binary_garbage")
    set(file ${BAD}/${case}.bin)
  endif()
  auvmag_cli_test(info_refuses_${case} EXIT 1 ARGS -q info ${file} STDERR "${regex}")
endforeach()

# Row-level problems (docs/spec.md §1): the row is skipped, counted and reported with its place;
# with --strict the same problem refuses the log.
foreach(case_and_place
    "non_numeric|3:5 \\(non-numeric value"
    "wrong_field_count|3:7 \\(wrong number of fields"
    "truncated_last_line|4:4 \\(truncated last line"
    "duplicate_time|4:1 \\(duplicated timestamp"
    "backwards_time|4:1 \\(timestamp goes backwards"
    "latitude_out_of_range|3:2 \\(lat 95 deg is outside the plausible -90 to 90"
    "nan_value|3:6 \\(value \"nan\" for mag_y")
  string(REPLACE "|" ";" parts "${case_and_place}")
  list(GET parts 0 case)
  list(GET parts 1 place)
  # One bad row in a few is far beyond the 1 % a log may lose: refused unless allowed.
  auvmag_cli_test(info_skips_${case} EXIT 0 ARGS -q info --max-skipped 100 ${BAD}/${case}.csv
    STDOUT "skipped: first at [^\n]*${case}\\.csv:${place}")
  auvmag_cli_test(info_refuses_${case} EXIT 1 ARGS -q info ${BAD}/${case}.csv
    STDERR "${case}\\.csv:[0-9]+:[0-9]+: [0-9]+ of [0-9]+ data rows \\([0-9.]+ %\\) were skipped, more than the 1 % allowed")
  string(REGEX REPLACE " \\\\\\(.*" "" line_col "${place}")
  auvmag_cli_test(info_strict_${case} EXIT 1 ARGS -q info --strict ${BAD}/${case}.csv
    STDERR "${case}\\.csv:${line_col}: .*strict mode")
endforeach()

# A semicolon-separated file with decimal points is read, saying the delimiter was detected.
auvmag_cli_test(info_detects_semicolon EXIT 0 ARGS -q info ${BAD}/semicolon.csv
  STDOUT "samples +2\n.*delimiter ';' detected")

# A 5 MB line: generated at test time (not committed), refused naming the line, no hang.
add_test(NAME cli/make_long_line_log
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_BINARY_DIR}/test-output/long_line.csv
          -P ${CMAKE_CURRENT_SOURCE_DIR}/make_long_line.cmake)
set_tests_properties(cli/make_long_line_log PROPERTIES FIXTURES_SETUP long_line)
auvmag_cli_test(info_refuses_5MB_line EXIT 1 ARGS -q info ${CMAKE_BINARY_DIR}/test-output/long_line.csv
  STDERR "long_line\\.csv:3:1048577: line is longer than the 1048576 bytes allowed")
set_tests_properties(cli/info_refuses_5MB_line PROPERTIES FIXTURES_REQUIRED long_line)

# The paper's reductions through the command line (Oehler et al. 2024, Table 1): each preset
# simulated, calibrated on its FoM against the IGRF, params.json checked key by key.
foreach(spec "nemosens|30|50|2" "sentry|75|125|6" "hugin|90|150|6")
  string(REPLACE "|" ";" spec "${spec}")
  list(GET spec 0 preset)
  list(GET spec 1 raw_min)
  list(GET spec 2 raw_max)
  list(GET spec 3 cal_max)
  set(extra "")
  if(preset STREQUAL "sentry")
    set(extra "-DWARNING_REGEX=S3 and O3 \\(vertical sensitivity and offset\\) are not determined")
  endif()
  add_test(NAME cli/calibrate_preset_${preset}
    COMMAND ${CMAKE_COMMAND} -DAUVMAG=$<TARGET_FILE:auvmag> -DPRESET=${preset}
            -DOUT=${CMAKE_BINARY_DIR}/test-output/cli-preset-${preset}
            -DRAW_MIN=${raw_min} -DRAW_MAX=${raw_max} -DCAL_MAX=${cal_max} ${extra}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/preset_chain.cmake)
  set_tests_properties(cli/calibrate_preset_${preset} PROPERTIES TIMEOUT 300)
endforeach()

# auvmag run (the whole chain is tested in tests/core/project): bad project files.
auvmag_cli_test(run_unknown_key EXIT 1 ARGS run ${DATA}/project/unknown_key.json
  STDERR "unknown_key\\.json:3:3: key \"gird\": unknown key")
auvmag_cli_test(run_missing_project EXIT 1 ARGS run ${DATA}/project/nope.json STDERR "nope\\.json")
auvmag_cli_test(run_no_project EXIT 2 ARGS run)

# Products with no value are refused (docs/spec.md §6.1), naming what to change; a grid mostly
# of holes is written with a warning (of the samples where they are: --thinning none, as the
# block medians of the cells lie nearer their centres).
set(PROCESSED ${DATA}/processing)
set(GRID_OUT ${CMAKE_BINARY_DIR}/test-output)
auvmag_cli_test(grid_refuses_one_profile EXIT 1
  ARGS -q grid ${PROCESSED}/one_profile.csv --cell 1.5 --out ${GRID_OUT}/cli_one_profile.tif
  STDERR "auvmag: error: all samples lie within a strip 0\\.041 m wide, narrower than the 1\\.5 m cell \\(a single straight profile\\?\\): a natural-neighbour grid needs samples spread in two directions; grid several profiles together\n$"
  ABSENT ${GRID_OUT}/cli_one_profile.tif)
auvmag_cli_test(grid_refuses_tiny_max_distance EXIT 1
  ARGS -q grid ${PROCESSED}/four_lines.csv --cell 1.5 --max-distance 0.01 --out ${GRID_OUT}/cli_tiny.tif
  STDERR "auvmag: error: no cell of the grid has a value: the maximum distance 0\\.010 m \\(--max-distance, project key grid\\.max_distance_m\\) is too small for the 1\\.5 m cell, no cell centre lies within it of a sample; raise it \\(the default is 3 x the cell, 4\\.5 m\\)\n$"
  ABSENT ${GRID_OUT}/cli_tiny.tif)
auvmag_cli_test(grid_warns_sparse EXIT 0
  ARGS -q grid ${PROCESSED}/four_lines.csv --cell 1.5 --max-distance 0.3 --thinning none --out ${GRID_OUT}/cli_sparse.tif
  STDOUT "filled      26 of 902 cells \\(2\\.9 %\\)\nwrote "
  STDERR "^warning: only 2\\.9 % of the grid's 902 cells have a value \\(the rest lie outside the samples' hull or farther than 0\\.300 m from every sample\\): check --max-distance \\(grid\\.max_distance_m\\) and --cell\n$")

# Messages with their place: a latitude in processed.csv, a log beyond the IGRF's range.
auvmag_cli_test(crossovers_refuses_latitude_91 EXIT 1
  ARGS -q crossovers ${PROCESSED}/latitude_91.csv --out ${GRID_OUT}/cli_lat91.csv
  STDERR "latitude_91\\.csv:4:2: lat \"91\\.00000000\" is outside ±90°\n$")
auvmag_cli_test(calibrate_fom_after_igrf EXIT 1
  ARGS -q calibrate ${DATA}/io/after_igrf.csv --fom 2031-01-01T00:00:00Z/2031-01-01T00:00:59Z
       --out ${GRID_OUT}/cli_after_igrf.json
  STDERR "the FoM 2031-01-01T00:00:00\\.000Z/2031-01-01T00:00:59\\.000Z \\(IGRF reference; --reference column takes f_ref instead\\): 2031-01-01T00:00:00\\.000Z is outside the range of IGRF-14, valid from 1900-01-01T00:00:00\\.000Z to 2030-01-01T00:00:00\\.000Z \\(decimal years 1900\\.0 to 2030\\.0\\)\n$")
auvmag_cli_test(process_sample_after_igrf EXIT 1
  ARGS -q process ${DATA}/io/after_igrf.csv --params ${DATA}/project/params_identity.json
       --out ${GRID_OUT}/cli_after_igrf.csv
  STDERR "after_igrf\\.csv:2: the log's sample 1 of 60 \\(IGRF reference\\): 2031-01-01T00:00:00\\.000Z is outside the range of IGRF-14"
  ABSENT ${GRID_OUT}/cli_after_igrf.csv)
auvmag_cli_test(igrf_exact_time_after_2030 EXIT 1 ARGS igrf 0 0 0 2030-01-01T00:00:01Z
  STDERR "^auvmag: error: 2030-01-01T00:00:01\\.000Z is outside the range of IGRF-14")

# The workstation without OpenGL widgets (Qt's offscreen platform) says so and exits 1, never
# crashing; --quit-after-start makes a start that works return at once.
add_test(NAME cli/workstation_without_opengl
  COMMAND ${CMAKE_COMMAND}
          "-DCMD=${CMAKE_COMMAND};-E;env;--unset=DISPLAY;--unset=WAYLAND_DISPLAY;QT_QPA_PLATFORM=offscreen;$<TARGET_FILE:auvmag-workstation>;--quit-after-start"
          -DEXIT=1
          "-DSTDERR_REGEX=auvmag-workstation: error: the 3-D and map views need OpenGL 3\\.2: the \"offscreen\" display platform cannot show OpenGL widgets; start it on a desktop with OpenGL"
          -P ${RUN_CLI})
# Under xvfb-run, as every GUI test: CI has no display of its own.
add_test(NAME cli/workstation_quit_after_start
  COMMAND xvfb-run -a -s "-screen 0 1600x1000x24" ${CMAKE_COMMAND}
          "-DCMD=$<TARGET_FILE:auvmag-workstation>;--quit-after-start" -DEXIT=0 -P ${RUN_CLI})
set_tests_properties(cli/workstation_quit_after_start PROPERTIES LABELS gui)

# simulate -> calibrate -> process -> crossovers -> grid -> continue through the real binary.
add_test(NAME cli/chain_of_verbs
  COMMAND ${CMAKE_COMMAND} -DAUVMAG=$<TARGET_FILE:auvmag>
          -DOUT=${CMAKE_BINARY_DIR}/test-output/cli-chain -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_chain.cmake)
set_tests_properties(cli/chain_of_verbs PROPERTIES TIMEOUT 300)

# The cleaning key replayed by `auvmag run` as `auvmag process --cleaning` applies it.
add_test(NAME cli/cleaning_run_process
  COMMAND ${CMAKE_COMMAND} -DAUVMAG=$<TARGET_FILE:auvmag>
          -DOUT=${CMAKE_BINARY_DIR}/test-output/cli-cleaning -P ${CMAKE_CURRENT_SOURCE_DIR}/cleaning_run_process.cmake)
set_tests_properties(cli/cleaning_run_process PROPERTIES TIMEOUT 300)

# auvmag run with target_detection: targets.csv against the simulator's truth, reviews.
add_test(NAME cli/run_targets
  COMMAND ${CMAKE_COMMAND} -DAUVMAG=$<TARGET_FILE:auvmag>
          -DOUT=${CMAKE_BINARY_DIR}/test-output/cli-run-targets -P ${CMAKE_CURRENT_SOURCE_DIR}/run_targets.cmake)
set_tests_properties(cli/run_targets PROPERTIES TIMEOUT 300)

# auvmag report: the client QA report of a simulated survey, read back with poppler-utils.
add_test(NAME cli/level
  COMMAND ${CMAKE_COMMAND} -DAUVMAG=$<TARGET_FILE:auvmag>
          -DOUT=${CMAKE_BINARY_DIR}/test-output/cli-level -P ${CMAKE_CURRENT_SOURCE_DIR}/level_cli.cmake)
set_tests_properties(cli/level PROPERTIES TIMEOUT 300)
add_test(NAME cli/report_pdf
  COMMAND ${CMAKE_COMMAND} -E env LC_ALL=C ${CMAKE_COMMAND} -DAUVMAG=$<TARGET_FILE:auvmag> -DVERSION=${PROJECT_VERSION}
          -DOUT=${CMAKE_BINARY_DIR}/test-output/report -P ${CMAKE_CURRENT_SOURCE_DIR}/report_pdf.cmake)
set_tests_properties(cli/report_pdf PROPERTIES TIMEOUT 300)
auvmag_cli_test(report_help EXIT 0 ARGS report --help STDOUT "PROJECT.*--out")
auvmag_cli_test(report_unknown_key EXIT 1
  ARGS report ${DATA}/project/unknown_key.json --out ${CMAKE_BINARY_DIR}/test-output/unused.pdf
  STDERR "unknown_key\\.json:3:3: key \"gird\": unknown key")
auvmag_cli_test(report_no_out EXIT 2 ARGS report ${DATA}/project/unknown_key.json)
auvmag_cli_test(report_threads_project EXIT 2
  ARGS report ${DATA}/project/unknown_key.json --threads 2 --out ${CMAKE_BINARY_DIR}/test-output/unused.pdf
  STDERR "--threads is for a campaign file .*unknown_key\\.json is a project")
# A fresh project: out/ is made, every file written is listed, the report in French or English.
add_test(NAME cli/report_fresh_fr
  COMMAND ${CMAKE_COMMAND} -DAUVMAG=$<TARGET_FILE:auvmag>
          -DOUT=${CMAKE_BINARY_DIR}/test-output/report-fresh -P ${CMAKE_CURRENT_SOURCE_DIR}/report_fresh_fr.cmake)
set_tests_properties(cli/report_fresh_fr PROPERTIES TIMEOUT 300)

# auvmag report campaign.json: the campaign's report of three simulated dives, in French too.
add_test(NAME cli/report_campaign
  COMMAND ${CMAKE_COMMAND} -E env LC_ALL=C ${CMAKE_COMMAND} -DAUVMAG=$<TARGET_FILE:auvmag>
          -DOUT=${CMAKE_BINARY_DIR}/test-output/report-campaign -P ${CMAKE_CURRENT_SOURCE_DIR}/report_campaign.cmake)
set_tests_properties(cli/report_campaign PROPERTIES TIMEOUT 300)

# The front and the programs it execs: what each loads, every verb through the front, the
# installed layout.
add_test(NAME cli/verb_programs
  COMMAND ${CMAKE_COMMAND} -DFRONT=$<TARGET_FILE:auvmag> -DCORE=$<TARGET_FILE:auvmag-core>
          -DMAPS=$<TARGET_FILE:auvmag-maps> -DREPORT=$<TARGET_FILE:auvmag-report>
          -DVERB_DIR=${AUVMAG_INSTALL_VERBDIR} -DOUT=${CMAKE_BINARY_DIR}/test-output/cli-verb-programs
          -P ${CMAKE_CURRENT_SOURCE_DIR}/verb_programs.cmake)

# `cmake --build build --target run_bench_startup` (part of `bench`): start-up of the front and
# its programs, and `auvmag calibrate` against the scipy script, whole commands.
add_custom_target(run_bench_startup
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench_startup.sh ${CMAKE_BINARY_DIR}
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR} VERBATIM)
add_dependencies(run_bench_startup auvmag)
add_dependencies(bench run_bench_startup)

# `cmake --build build --target run_bench_large` (not part of `bench`: about 10 minutes and 8 GB of
# disk): the 11.0 M-sample dive through every verb and a 12-dive campaign, beside the issue's targets.
add_custom_target(run_bench_large
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench_large.sh ${CMAKE_BINARY_DIR}
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR} VERBATIM USES_TERMINAL)
add_dependencies(run_bench_large auvmag auvmag-core auvmag-maps auvmag-report)

# The report's program links Qt GUI and never Qt Widgets (widgets/render is QtGui only).
if(CMAKE_GENERATOR STREQUAL "Ninja")
  set(link_rules "${CMAKE_BINARY_DIR}/build.ninja")
else()
  set(link_rules "${CMAKE_BINARY_DIR}/app/cli/CMakeFiles/auvmag-report.dir/link.txt")
endif()
add_test(NAME cli/links_no_qt_widgets
  COMMAND ${CMAKE_COMMAND} -DBINARY=$<TARGET_FILE:auvmag-report> -DBUILD_DIR=${CMAKE_BINARY_DIR}
          -DLINK_RULES=${link_rules} -P ${CMAKE_CURRENT_SOURCE_DIR}/links_no_qt_widgets.cmake)

# SIGINT, SIGTERM, SIGHUP and kill -9 during `auvmag run`: exit status and what stays.
add_test(NAME cli/signals
  COMMAND ${CMAKE_COMMAND} -DAUVMAG=$<TARGET_FILE:auvmag>
          -DOUT=${CMAKE_BINARY_DIR}/test-output/cli-signals -P ${CMAKE_CURRENT_SOURCE_DIR}/signals.cmake)
set_tests_properties(cli/signals PROPERTIES TIMEOUT 300)

# auvmag transform: each op's GeoTIFF against the core, the direction from --date, bad requests.
auvmag_add_test(cli/transform SOURCES test_transform_cli.cpp
  LIBS auvmag::core nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli_transform PRIVATE AUVMAG_CLI="$<TARGET_FILE:auvmag>")
add_dependencies(test_cli_transform auvmag)
auvmag_cli_test(transform_help EXIT 0 ARGS transform --help
  STDOUT "MAP.*--op.*--inclination-deg.*--declination-deg.*--date.*--pad-m.*--out")
auvmag_cli_test(transform_missing_map EXIT 1
  ARGS transform ${CMAKE_BINARY_DIR}/test-output/no_such_map.tif --op dz
       --out ${CMAKE_BINARY_DIR}/test-output/unused_dz.tif
  STDERR "no_such_map\\.tif")
auvmag_cli_test(transform_bad_op EXIT 2
  ARGS transform ${CMAKE_BINARY_DIR}/test-output/no_such_map.tif --op rpt
       --out ${CMAKE_BINARY_DIR}/test-output/unused_dz.tif
  STDERR "unknown transform \"rpt\"")
add_test(NAME cli/targets
  COMMAND ${CMAKE_COMMAND} -DAUVMAG=$<TARGET_FILE:auvmag>
          -DOUT=${CMAKE_BINARY_DIR}/test-output/cli-targets -P ${CMAKE_CURRENT_SOURCE_DIR}/targets_cli.cmake)
set_tests_properties(cli/targets PROPERTIES TIMEOUT 300)

# Campaigns: --list-dives, --dive, --merge and the pool of threads (docs/campaign.md).
add_test(NAME cli/campaign
  COMMAND ${CMAKE_COMMAND} -DAUVMAG=$<TARGET_FILE:auvmag>
          -DOUT=${CMAKE_BINARY_DIR}/test-output/cli-campaign -P ${CMAKE_CURRENT_SOURCE_DIR}/campaign_cli.cmake)
set_tests_properties(cli/campaign PROPERTIES TIMEOUT 300)
