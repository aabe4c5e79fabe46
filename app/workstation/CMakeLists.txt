# auvmag-workstation: the GUI. The window lives in a library so the GUI tests drive the same
# MainWindow the executable shows.
add_library(auvmag_workstation_ui STATIC
  MainWindow.cpp MainWindow.hpp
  MainWindowActions.cpp MainWindowActions.hpp
  MainWindowCampaign.cpp
  MainWindowCleaning.cpp
  MainWindowDisplay.cpp
  MainWindowExports.cpp
  MainWindowJobs.cpp
  MainWindowProject.cpp
  MainWindowTargets.cpp
  MainWindowShared.hpp
  MainWindowViews.cpp
  Language.cpp Language.hpp
  ProjectSession.cpp ProjectSession.hpp
  ScriptedRun.cpp ScriptedRun.hpp
  SessionRestore.cpp SessionRestore.hpp
  SurveyDocument.cpp SurveyDocumentCleaning.cpp SurveyDocumentTargets.cpp SurveyDocument.hpp
  SurveyProducts.cpp SurveyProducts.hpp)
add_library(auvmag::workstation_ui ALIAS auvmag_workstation_ui)
set_target_properties(auvmag_workstation_ui PROPERTIES AUTOMOC ON)
target_include_directories(auvmag_workstation_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(auvmag_workstation_ui PUBLIC auvmag::widgets Qt6::Widgets
                      PRIVATE auvmag_warnings)

add_executable(auvmag-workstation main.cpp)
set_target_properties(auvmag-workstation PROPERTIES AUTOMOC ON)
target_link_libraries(auvmag-workstation PRIVATE auvmag::workstation_ui auvmag_warnings)
vtk_module_autoinit(TARGETS auvmag-workstation MODULES
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle VTK::RenderingCore)
install(TARGETS auvmag-workstation RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
