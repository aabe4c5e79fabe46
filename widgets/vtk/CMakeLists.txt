auvmag_widgets_library(vtk
  SOURCES VtkOpenGLWidget.cpp VtkOpenGLWidget.hpp
  LIBS Qt6::OpenGL Qt6::OpenGLWidgets
       VTK::CommonCore VTK::CommonDataModel VTK::CommonColor VTK::RenderingCore
       VTK::RenderingOpenGL2 VTK::RenderingAnnotation VTK::RenderingFreeType
       VTK::InteractionStyle)
# The object factories (OpenGL2 render window, FreeType text) register through autoinit; every
# executable linking a VTK view needs vtk_module_autoinit for the same modules.
vtk_module_autoinit(TARGETS auvmag_widgets_vtk MODULES
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle VTK::RenderingCore)
