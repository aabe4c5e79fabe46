# The Debian package: `cpack -G DEB` in the build folder (or `cmake --build build --target
# package_deb`) writes auvmag_<version>_<arch>.deb with the CLI, the workstation, the resources,
# the French translation, the desktop entry, icon, AppStream metainfo and man page.

install(FILES auvmag-workstation.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES auvmag.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES org.auvmag.workstation.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
# The Slurm job array of a campaign's dives and its merge (docs/campaign.md).
install(PROGRAMS slurm/submit-campaign.sh slurm/auvmag-dive.sbatch slurm/auvmag-merge.sbatch
  DESTINATION ${CMAKE_INSTALL_DATADIR}/auvmag/slurm)

# Debian policy wants man pages compressed with gzip -9n (no name, no time stamp: reproducible).
set(man_pages "")
foreach(page auvmag.1 auvmag-workstation.1)
  set(gz "${CMAKE_CURRENT_BINARY_DIR}/${page}.gz")
  add_custom_command(OUTPUT "${gz}"
    COMMAND sh -c "gzip -9n -c \"$0\" > \"$1\"" "${CMAKE_CURRENT_SOURCE_DIR}/${page}" "${gz}"
    DEPENDS ${page}
    VERBATIM)
  list(APPEND man_pages "${gz}")
endforeach()
add_custom_target(auvmag_man_page ALL DEPENDS ${man_pages})
install(FILES ${man_pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

find_program(AUVMAG_DPKG dpkg)
if(AUVMAG_DPKG)
  execute_process(COMMAND ${AUVMAG_DPKG} --print-architecture
    OUTPUT_VARIABLE auvmag_deb_arch OUTPUT_STRIP_TRAILING_WHITESPACE)
else()
  set(auvmag_deb_arch amd64)
endif()

set(CPACK_GENERATOR DEB)
set(CPACK_SOURCE_GENERATOR "")
set(CPACK_PACKAGE_NAME auvmag)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "auvmag")
# Debian's Maintainer field: set the real contact when publishing (-DAUVMAG_PACKAGE_CONTACT=...).
set(AUVMAG_PACKAGE_CONTACT "auvmag developers <auvmag@example.org>" CACHE STRING
  "Maintainer of the Debian package: Name <email>")
set(CPACK_PACKAGE_CONTACT "${AUVMAG_PACKAGE_CONTACT}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME "auvmag_${PROJECT_VERSION}_${auvmag_deb_arch}.deb")
set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE ${auvmag_deb_arch})
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
  "AUV magnetometer calibration and magnetic anomaly mapping
 Turns raw AUV magnetometer dive logs into magnetic anomaly maps: the 9-parameter
 scalar calibration on figures of merit, IGRF-14, zero-phase low-pass filtering,
 profile levelling, crossover statistics, natural-neighbour grids to GeoTIFF and
 GeoPackage, and FFT upward continuation. Command line (auvmag) and Qt desktop
 workstation (auvmag-workstation).")
# dpkg-shlibdeps (dpkg-dev) finds the library packages of both binaries; Qt loads its xcb
# platform plugin from libqt6gui6 (a library dependency already) and its own French strings
# from qt6-translations-l10n.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "qt6-translations-l10n")
include(CPack)

add_custom_target(package_deb
  COMMAND ${CMAKE_CPACK_COMMAND} -G DEB --config "${CMAKE_BINARY_DIR}/CPackConfig.cmake"
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
  COMMENT "Writing auvmag_${PROJECT_VERSION}_${auvmag_deb_arch}.deb"
  VERBATIM)
add_dependencies(package_deb auvmag auvmag-workstation auvmag_man_page)

# packaging/deb_install: the package is built into a fresh folder, unpacked with dpkg-deb -x (no root) and run.
add_test(NAME packaging/deb_install
  COMMAND ${CMAKE_COMMAND}
    -DCPACK=${CMAKE_CPACK_COMMAND}
    -DCPACK_CONFIG=${CMAKE_BINARY_DIR}/CPackConfig.cmake
    -DWORK_DIR=${CMAKE_BINARY_DIR}/test-output/deb_install
    -DDEB_NAME=${CPACK_DEBIAN_FILE_NAME}
    -DVERSION=${PROJECT_VERSION}
    -DBUILD_CLI=$<TARGET_FILE:auvmag>
    -P ${CMAKE_CURRENT_SOURCE_DIR}/deb_install.cmake)
set_tests_properties(packaging/deb_install PROPERTIES TIMEOUT 600 LABELS packaging)

add_test(NAME packaging/man_page
  COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:auvmag> -DMAN=${CMAKE_CURRENT_SOURCE_DIR}/auvmag.1
    -P ${CMAKE_CURRENT_SOURCE_DIR}/man_page.cmake)
set_tests_properties(packaging/man_page PROPERTIES TIMEOUT 60 LABELS packaging)
