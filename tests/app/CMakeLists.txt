# Command-line tests in the manner of GeographicLib's tools tests: the real `auvmag` binary on
# published values and on bad input, checking the exit status (SPEC §2: 1 bad data, 2 usage).
set(RUN_CLI ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake)
set(DATA ${AUVMAG_TEST_DATA_DIR})
set(SAMPLE ${CMAKE_SOURCE_DIR}/resources/sample)

# auvmag_cli_test(<name> EXIT n ARGS ... [STDOUT re] [STDERR re] [NOT_STDOUT re]
#                 [NUMBERS n1 n2 ...] [TOLERANCE t])
function(auvmag_cli_test name)
  cmake_parse_arguments(C "" "EXIT;STDOUT;STDERR;NOT_STDOUT;TOLERANCE" "ARGS;NUMBERS" ${ARGN})
  set(defs -DEXIT=${C_EXIT})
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
  string(REPLACE ";" "\\;" cmd "$<TARGET_FILE:auvmag>;${C_ARGS}")
  add_test(NAME cli/${name} COMMAND ${CMAKE_COMMAND} "-DCMD=${cmd}" ${defs} -P ${RUN_CLI})
  set_tests_properties(cli/${name} PROPERTIES TIMEOUT 180)
endfunction()

auvmag_cli_test(version EXIT 0 ARGS --version STDOUT "^auvmag ${PROJECT_VERSION}\n$")
# Only working verbs are listed.
auvmag_cli_test(help EXIT 0 ARGS --help STDOUT "info.*igrf" NOT_STDOUT "calibrate|process|grid")
auvmag_cli_test(no_verb EXIT 2 ARGS "" STDERR "subcommand")
auvmag_cli_test(unknown_verb EXIT 2 ARGS frobnicate)
auvmag_cli_test(igrf_help EXIT 0 ARGS igrf --help STDOUT "LAT.*LON.*HEIGHT_M.*TIME")

# IGRF values: NOAA NCEI calculator, São Paulo 2024-01-01, 700 m (tests/data/igrf/
# reference_values.csv row noaa-sao-paulo-2024-01-01; F = |(X, Y, Z)|), printed to 0.1 nT.
auvmag_cli_test(igrf_noaa_sao_paulo EXIT 0 ARGS igrf -23.5 -43.7 700 2024-01-01
  NUMBERS 15700.20 -6573.20 -15568.50 23067.72 TOLERANCE 0.15)
# igrf14syn, geodetic test file line 4: 2012.2, 77.18 km, colatitude 4.81, longitude 190.69.
auvmag_cli_test(igrf_igrf14syn_decimal_year EXIT 0 ARGS igrf 85.19 190.69 77180 2012.2
  NUMBERS 750.04 394.68 55395.17 55401.65 TOLERANCE 0.10)
auvmag_cli_test(igrf_iso_time EXIT 0 ARGS igrf 43.05 5.95 -30 2024-05-01T09:00:00Z
  STDOUT "^-?[0-9]+\\.[0-9][0-9] -?[0-9]+\\.[0-9][0-9] -?[0-9]+\\.[0-9][0-9] [0-9]+\\.[0-9][0-9]\n$")
auvmag_cli_test(igrf_before_1900 EXIT 1 ARGS igrf 0 0 0 1899-12-31 STDERR "1900.*2030")
auvmag_cli_test(igrf_after_2030 EXIT 1 ARGS igrf 0 0 0 2030-06-01 STDERR "1900.*2030")
auvmag_cli_test(igrf_bad_time EXIT 1 ARGS igrf 0 0 0 yesterday STDERR "ISO 8601")
auvmag_cli_test(igrf_latitude_out_of_range EXIT 2 ARGS igrf 95 0 0 2024-01-01)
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
