# app/workstation: the real MainWindow under xvfb-run. Registered as widgets/<name> with the
# other GUI tests (`ctest -L gui`).
auvmag_add_test(widgets/workstation GUI OWN_MAIN
  SOURCES test_workstation.cpp
  LIBS auvmag::workstation_ui auvmag::widgets Qt6::Test)
target_compile_definitions(test_widgets_workstation PRIVATE
  AUVMAG_SAMPLE_DIR="${AUVMAG_RESOURCE_DIR}/sample")
vtk_module_autoinit(TARGETS test_widgets_workstation MODULES
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle VTK::RenderingCore)

# The analyst's path (flow) and the session (save, reopen, report, cancel), each against the CLI.
foreach(flow workstation_flow workstation_session)
  auvmag_add_test(widgets/${flow} GUI OWN_MAIN
    SOURCES test_${flow}.cpp flow_main.cpp
    LIBS auvmag::workstation_ui auvmag::widgets Qt6::Test nlohmann_json::nlohmann_json)
  target_compile_definitions(test_widgets_${flow} PRIVATE AUVMAG_CLI="$<TARGET_FILE:auvmag>"
    AUVMAG_TEST_SETTINGS="auvmag-${flow}-test")
  add_dependencies(test_widgets_${flow} auvmag)
  vtk_module_autoinit(TARGETS test_widgets_${flow} MODULES
    VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle VTK::RenderingCore)
endforeach()

auvmag_add_benchmark(workstation GUI
  SOURCES bench_workstation.cpp
  LIBS auvmag::workstation_ui auvmag::widgets Qt6::Test)
target_compile_definitions(bench_workstation PRIVATE AUVMAG_CLI="$<TARGET_FILE:auvmag>")
add_dependencies(bench_workstation auvmag)
vtk_module_autoinit(TARGETS bench_workstation MODULES
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle VTK::RenderingCore)

# The French translation loaded as the workstation loads it (translations/auvmag_fr.ts).
auvmag_add_test(widgets/translation_fr GUI OWN_MAIN
  SOURCES test_translation_fr.cpp
  LIBS auvmag::workstation_ui auvmag::widgets)
vtk_module_autoinit(TARGETS test_widgets_translation_fr MODULES
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle VTK::RenderingCore)

# Save, close, reopen: the products come back from out/ without running; stale steps named.
auvmag_add_test(widgets/session_restore GUI OWN_MAIN
  SOURCES test_session_restore.cpp
  LIBS auvmag::workstation_ui auvmag::widgets Qt6::Test)
vtk_module_autoinit(TARGETS test_widgets_session_restore MODULES
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle VTK::RenderingCore)

auvmag_add_benchmark(session_restore GUI
  SOURCES bench_session_restore.cpp
  LIBS auvmag::workstation_ui auvmag::widgets Qt6::Test)
target_compile_definitions(bench_session_restore PRIVATE AUVMAG_CLI="$<TARGET_FILE:auvmag>")
add_dependencies(bench_session_restore auvmag)
vtk_module_autoinit(TARGETS bench_session_restore MODULES
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle VTK::RenderingCore)

# FoM identities through delete, undo, redo and a saved project; overlapping FoMs refused; the
# docks and the toolbar at 1600×1000 and 1280×800 in English and French.
auvmag_add_test(widgets/fom_integrity GUI OWN_MAIN
  SOURCES test_fom_integrity.cpp
  LIBS auvmag::workstation_ui auvmag::widgets Qt6::Test)
vtk_module_autoinit(TARGETS test_widgets_fom_integrity MODULES
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle VTK::RenderingCore)

# The time series in the real window: texts, ticks, depth and the Channels menu (EN and FR).
auvmag_add_test(widgets/workstation_plots GUI OWN_MAIN
  SOURCES test_plots_window.cpp
  LIBS auvmag::workstation_ui auvmag::widgets Qt6::Test)
target_compile_definitions(test_widgets_workstation_plots PRIVATE
  AUVMAG_SAMPLE_DIR="${AUVMAG_RESOURCE_DIR}/sample")
vtk_module_autoinit(TARGETS test_widgets_workstation_plots MODULES
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle VTK::RenderingCore)

# The map legends in the real window, in English and French, at two window sizes.
auvmag_add_test(widgets/map_legends GUI OWN_MAIN
  SOURCES test_map_legends.cpp
  LIBS auvmag::workstation_ui auvmag::widgets Qt6::Test)
vtk_module_autoinit(TARGETS test_widgets_map_legends MODULES
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle VTK::RenderingCore)

# `auvmag-workstation --screenshot`, the executable itself as a script runs it.
auvmag_add_test(widgets/workstation_screenshot GUI OWN_MAIN
  SOURCES test_screenshot.cpp
  LIBS auvmag::core Qt6::Gui)
target_compile_definitions(test_widgets_workstation_screenshot PRIVATE
  AUVMAG_WORKSTATION="$<TARGET_FILE:auvmag-workstation>")
add_dependencies(test_widgets_workstation_screenshot auvmag-workstation)

# Issue 14's cleaning in the window: masks drawn, spikes toggled, undo, texts in EN/FR.
auvmag_add_test(widgets/cleaning_ui GUI OWN_MAIN
  SOURCES test_cleaning_ui.cpp
  LIBS auvmag::workstation_ui auvmag::widgets Qt6::Test GDAL::GDAL)
vtk_module_autoinit(TARGETS test_widgets_cleaning_ui MODULES
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle VTK::RenderingCore)

# Issue 14's levelling settings in the Processing dock: levelled crossovers, grid field, reopen.
auvmag_add_test(widgets/levelling_ui GUI OWN_MAIN
  SOURCES test_levelling_ui.cpp
  LIBS auvmag::workstation_ui auvmag::widgets Qt6::Test)
vtk_module_autoinit(TARGETS test_widgets_levelling_ui MODULES
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle VTK::RenderingCore)

auvmag_add_test(widgets/cleaning_ui_layout GUI OWN_MAIN
  SOURCES test_cleaning_ui_layout.cpp
  LIBS auvmag::workstation_ui auvmag::widgets Qt6::Test)
vtk_module_autoinit(TARGETS test_widgets_cleaning_ui_layout MODULES
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle VTK::RenderingCore)

# Issue 15's target review: detection, the wreck in the table, verdicts undone and reopened,
# the profile plot's model, a click on the map; the dock at 1280×800 in English and French.
auvmag_add_test(widgets/targets_ui GUI OWN_MAIN
  SOURCES test_targets_ui.cpp
  LIBS auvmag::workstation_ui auvmag::widgets Qt6::Test)
vtk_module_autoinit(TARGETS test_widgets_targets_ui MODULES
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle VTK::RenderingCore)

# Issue 16's campaign in the window: the Dives dock, every dive's track on the map, Run Campaign.
auvmag_add_test(widgets/campaign_ui GUI OWN_MAIN
  SOURCES test_campaign_ui.cpp
  LIBS auvmag::workstation_ui auvmag::widgets Qt6::Test)
vtk_module_autoinit(TARGETS test_widgets_campaign_ui MODULES
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle VTK::RenderingCore)
