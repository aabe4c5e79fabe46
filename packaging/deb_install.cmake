# packaging/deb_install: builds the Debian package with CPack into WORK_DIR, unpacks it with
# dpkg-deb -x into a fresh root (no root rights, no chroot), checks its files and control
# fields, validates the desktop entry (desktop-file-validate), the metainfo (appstreamcli) and
# the man page (groff), and runs the unpacked binaries: the CLI's version and IGRF total field
# must be the build tree's, the front must find its verb programs in libexec, the workstation's
# --help must come out in French from the packaged .qm.
# Inputs: CPACK, CPACK_CONFIG, WORK_DIR, DEB_NAME, VERSION, BUILD_CLI.

function(run_checked out_var)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(${out_var} "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
run_checked(cpack_log ${CPACK} -G DEB --config "${CPACK_CONFIG}" -B "${WORK_DIR}/out")
set(deb "${WORK_DIR}/out/${DEB_NAME}")
if(NOT EXISTS "${deb}")
  message(FATAL_ERROR "cpack did not write ${deb}:\n${cpack_log}")
endif()

run_checked(info dpkg-deb -I "${deb}")
if(NOT info MATCHES "\n Package: auvmag\n")
  message(FATAL_ERROR "no 'Package: auvmag' in the control file:\n${info}")
endif()
if(NOT info MATCHES "\n Version: ${VERSION}\n")
  message(FATAL_ERROR "no 'Version: ${VERSION}' in the control file:\n${info}")
endif()
if(NOT info MATCHES "\n Depends: ([^\n]+)\n")
  message(FATAL_ERROR "no Depends line in the control file:\n${info}")
endif()
set(depends "${CMAKE_MATCH_1}")
# The libraries both binaries link must come from their Debian packages (Ceres is static in
# Debian 12: its dependencies, not libceres3, show up).
foreach(dep libqt6widgets6 libqt6core6 libvtk9.1 libgdal32 libfftw3-double3 libgeographiclib23
    libgoogle-glog0v6 libc6)
  if(NOT depends MATCHES "(^|, )${dep}( |,|$)")
    message(FATAL_ERROR "Depends lacks ${dep}: ${depends}")
  endif()
endforeach()

set(root "${WORK_DIR}/root")
run_checked(unused dpkg-deb -x "${deb}" "${root}")
foreach(f
    usr/bin/auvmag
    usr/libexec/auvmag/auvmag-core
    usr/libexec/auvmag/auvmag-maps
    usr/libexec/auvmag/auvmag-report
    usr/bin/auvmag-workstation
    usr/share/applications/auvmag-workstation.desktop
    usr/share/icons/hicolor/scalable/apps/auvmag.svg
    usr/share/metainfo/org.auvmag.workstation.metainfo.xml
    usr/share/man/man1/auvmag.1.gz
    usr/share/man/man1/auvmag-workstation.1.gz
    usr/share/auvmag/igrf14coeffs.txt
    usr/share/auvmag/sample/mag.csv
    usr/share/auvmag/sample/nav.csv
    usr/share/auvmag/translations/auvmag_fr.qm
    usr/share/auvmag/slurm/submit-campaign.sh
    usr/share/auvmag/slurm/auvmag-dive.sbatch
    usr/share/auvmag/slurm/auvmag-merge.sbatch)
  if(NOT EXISTS "${root}/${f}")
    message(FATAL_ERROR "the package lacks /${f}")
  endif()
endforeach()

# The desktop entry and the AppStream metainfo as installed must pass their validators.
run_checked(unused desktop-file-validate "${root}/usr/share/applications/auvmag-workstation.desktop")
run_checked(unused appstreamcli validate --no-net --pedantic
  "${root}/usr/share/metainfo/org.auvmag.workstation.metainfo.xml")
# The man pages as installed (gzip) must format without a single groff warning.
foreach(page auvmag.1 auvmag-workstation.1)
  execute_process(COMMAND gzip -dc "${root}/usr/share/man/man1/${page}.gz"
                  COMMAND groff -man -Tutf8 -ww -z
                  RESULTS_VARIABLE man_rcs ERROR_VARIABLE man_warnings)
  if(NOT man_rcs STREQUAL "0;0" OR NOT man_warnings STREQUAL "")
    message(FATAL_ERROR "${page}.gz does not format cleanly (${man_rcs}):\n${man_warnings}")
  endif()
endforeach()

run_checked(version "${root}/usr/bin/auvmag" --version)
if(NOT version STREQUAL "auvmag ${VERSION}\n")
  message(FATAL_ERROR "auvmag --version printed '${version}', expected 'auvmag ${VERSION}'")
endif()
run_checked(gui_version "${root}/usr/bin/auvmag-workstation" --version)
if(NOT gui_version MATCHES "^auvmag-workstation ${VERSION}\n")
  message(FATAL_ERROR "auvmag-workstation --version printed '${gui_version}'")
endif()

# The packaged translation is found next to the binary (<prefix>/share/auvmag/translations):
# with the language setting at "fr", --help (no display needed) describes the program in French.
set(config "${WORK_DIR}/config")
file(WRITE "${config}/auvmag/auvmag-workstation.conf" "[General]\nlanguage=fr\n")
run_checked(help_fr ${CMAKE_COMMAND} -E env "XDG_CONFIG_HOME=${config}"
  "${root}/usr/bin/auvmag-workstation" --help)
if(NOT help_fr MATCHES "Étalonner les magnétomètres des journaux de plongée"
   OR NOT help_fr MATCHES "--format <FICHIER> +Fichier de format décrivant la structure du CSV")
  message(FATAL_ERROR "auvmag-workstation --help with language=fr is not French:\n${help_fr}")
endif()

# The front finds each program behind it in /usr/libexec/auvmag (igrf below is auvmag-core's).
foreach(verb grid report)
  run_checked(verb_help "${root}/usr/bin/auvmag" ${verb} --help)
  if(NOT verb_help MATCHES "Usage: auvmag ${verb} ")
    message(FATAL_ERROR "the packaged auvmag ${verb} --help printed:\n${verb_help}")
  endif()
endforeach()

# The IGRF table is compiled in: the packaged binary must not need the build tree.
set(igrf_args igrf 43.05 5.95 -60 2024-05-01)
run_checked(packaged "${root}/usr/bin/auvmag" ${igrf_args})
run_checked(built "${BUILD_CLI}" ${igrf_args})
string(REGEX REPLACE "[ \t\n]+$" "" packaged "${packaged}")
string(REGEX REPLACE "[ \t\n]+$" "" built "${built}")
string(REGEX REPLACE "[ \t]+" ";" packaged_fields "${packaged}")
string(REGEX REPLACE "[ \t]+" ";" built_fields "${built}")
list(LENGTH packaged_fields n)
if(NOT n EQUAL 4)
  message(FATAL_ERROR "packaged auvmag igrf printed '${packaged}', expected north east down total")
endif()
list(GET packaged_fields 3 packaged_total_nT)
list(GET built_fields 3 built_total_nT)
# CMake's math() is integer-only: compare in hundredths of a nT.
foreach(v packaged_total_nT built_total_nT)
  if(NOT ${v} MATCHES "^[0-9]+\\.[0-9][0-9]$")
    message(FATAL_ERROR "${v} = '${${v}}' is not a total field with two decimals")
  endif()
  string(REPLACE "." "" ${v}_c "${${v}}")
endforeach()
math(EXPR diff_c "${packaged_total_nT_c} - ${built_total_nT_c}")
if(diff_c GREATER 100 OR diff_c LESS -100)
  message(FATAL_ERROR "packaged total ${packaged_total_nT} nT vs build tree ${built_total_nT} nT")
endif()
message(STATUS "Depends: ${depends}")
message(STATUS "igrf total: packaged ${packaged_total_nT} nT, build tree ${built_total_nT} nT")
