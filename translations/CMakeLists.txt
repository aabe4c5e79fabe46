# The workstation's French translation: lupdate reads the tr() strings of app/workstation and
# widgets into auvmag_fr.ts (the committed, translated file), lrelease builds auvmag_fr.qm
# here, installed to share/auvmag/translations where app/workstation/Language.cpp finds it.
#
# Refresh after adding tr() strings (then translate the new entries, e.g. in linguist):
#   cmake --build build --target update_translations
# or, from the source folder, the same lupdate run the test makes:
#   /usr/lib/qt6/bin/lupdate -locations relative -no-obsolete app/workstation widgets -ts translations/auvmag_fr.ts

set(AUVMAG_TRANSLATED_DIRS "${PROJECT_SOURCE_DIR}/app/workstation" "${PROJECT_SOURCE_DIR}/widgets")
file(GLOB_RECURSE auvmag_translated_sources CONFIGURE_DEPENDS
  "${PROJECT_SOURCE_DIR}/app/workstation/*.cpp" "${PROJECT_SOURCE_DIR}/app/workstation/*.hpp"
  "${PROJECT_SOURCE_DIR}/widgets/*.cpp" "${PROJECT_SOURCE_DIR}/widgets/*.hpp")

qt_add_translations(auvmag_workstation_ui
  TS_FILES "${CMAKE_CURRENT_SOURCE_DIR}/auvmag_fr.ts"
  SOURCES ${auvmag_translated_sources}
  LUPDATE_OPTIONS -locations relative -no-obsolete
  QM_FILES_OUTPUT_VARIABLE auvmag_qm_files)
# `auvmag report --lang fr` loads the same file from the build tree when run uninstalled.
add_dependencies(auvmag auvmag_workstation_ui_lrelease)
install(FILES ${auvmag_qm_files} DESTINATION ${AUVMAG_INSTALL_DATADIR}/translations)

# translations/fr_complete: lupdate on today's sources into a copy of auvmag_fr.ts must find
# every message translated, none vanished, and nothing the committed file lacks.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME translations/fr_complete
  COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/check_translations.py"
    --lupdate $<TARGET_FILE:Qt6::lupdate>
    --ts "${CMAKE_CURRENT_SOURCE_DIR}/auvmag_fr.ts"
    --work "${CMAKE_BINARY_DIR}/test-output/translations"
    ${AUVMAG_TRANSLATED_DIRS})
set_tests_properties(translations/fr_complete PROPERTIES TIMEOUT 120)
