// main() of the map tests under xvfb-run: VTK's OpenGL surface format for every widget and
// contexts shared between the 2D and 3D views, set before the QApplication exists.

#define CATCH_CONFIG_RUNNER
#include <QApplication>
#include <QSurfaceFormat>
#include <catch2/catch.hpp>

#include "vtk/VtkOpenGLWidget.hpp"

int main(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(auvmag::widgets::VtkOpenGLWidget::vtkSurfaceFormat());
  QApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
  QApplication app(argc, argv);
  return Catch::Session().run(argc, argv);
}
