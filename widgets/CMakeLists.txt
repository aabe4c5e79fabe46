# auvmag::widgets: the Qt6 views over auvmag::core, one static library per concern folder (as in
# core/), so that each view builds and is tested on its own:
#   render (Qt GUI only, no widget) <- plots <- calibration; vtk (the QOpenGLWidget bridge) <- map;
#   jobs; summary; crossovers; processing; targets; campaign. auvmag::widgets is all of them, which is what the
#   workstation links; the CLI links auvmag::render alone.

# auvmag_widgets_library(<concern> SOURCES ... [LIBS ...])
function(auvmag_widgets_library concern)
  cmake_parse_arguments(L "" "" "SOURCES;LIBS" ${ARGN})
  set(target auvmag_widgets_${concern})
  add_library(${target} STATIC ${L_SOURCES})
  add_library(auvmag::widgets_${concern} ALIAS ${target})
  set_target_properties(${target} PROPERTIES AUTOMOC ON)
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR}/widgets)
  target_link_libraries(${target} PRIVATE auvmag_warnings)
  target_link_libraries(${target} PUBLIC auvmag::core Qt6::Core Qt6::Gui Qt6::Widgets ${L_LIBS})
endfunction()

add_library(auvmag_widgets INTERFACE)
add_library(auvmag::widgets ALIAS auvmag_widgets)
add_subdirectory(render)
target_link_libraries(auvmag_widgets INTERFACE auvmag::render)
foreach(concern vtk map plots jobs summary calibration crossovers processing targets campaign)
  add_subdirectory(${concern})
  target_link_libraries(auvmag_widgets INTERFACE auvmag::widgets_${concern})
endforeach()
