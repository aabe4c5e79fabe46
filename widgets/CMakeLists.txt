# auvmag::widgets: the Qt6 views over auvmag::core (VTK map view, job runner, summary panel).
add_library(auvmag_widgets STATIC
  vtk/VtkOpenGLWidget.cpp vtk/VtkOpenGLWidget.hpp
  map/LocalProjection.cpp map/LocalProjection.hpp
  map/LogChannels.cpp map/LogChannels.hpp
  map/TrackMapView.cpp map/TrackMapView.hpp
  jobs/Job.cpp jobs/Job.hpp
  summary/LogSummaryWidget.cpp summary/LogSummaryWidget.hpp)
add_library(auvmag::widgets ALIAS auvmag_widgets)
set_target_properties(auvmag_widgets PROPERTIES AUTOMOC ON)
target_include_directories(auvmag_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(auvmag_widgets PRIVATE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic>)
target_link_libraries(auvmag_widgets
  PUBLIC auvmag::core Qt6::Core Qt6::Gui Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets
         VTK::CommonCore VTK::CommonDataModel VTK::CommonColor VTK::RenderingCore
         VTK::RenderingOpenGL2 VTK::RenderingAnnotation VTK::RenderingFreeType
         VTK::InteractionStyle)
# The object factories (OpenGL2 render window, FreeType text) register through autoinit; every
# executable linking auvmag::widgets inherits the definitions.
vtk_module_autoinit(TARGETS auvmag_widgets MODULES
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle VTK::RenderingCore)
