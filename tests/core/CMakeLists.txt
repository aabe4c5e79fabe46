add_subdirectory(common)
add_subdirectory(io)
add_subdirectory(geomag)
add_subdirectory(geodesy)
add_subdirectory(display)
add_subdirectory(calibration)
add_subdirectory(simulation)
add_subdirectory(cleaning)
add_subdirectory(processing)
add_subdirectory(crossovers)
add_subdirectory(levelling)
add_subdirectory(gridding)
add_subdirectory(export)
add_subdirectory(continuation)
add_subdirectory(transforms)

# core/ must stay GUI-free: no Qt Widgets, no VTK (after QGIS's forbidden-include test).
add_test(NAME core/no_gui_in_core
  COMMAND ${CMAKE_COMMAND} -DCORE_DIR=${CMAKE_SOURCE_DIR}/core
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_gui.cmake)
add_subdirectory(pipeline)
add_subdirectory(project)
add_subdirectory(report)
add_subdirectory(targets)
