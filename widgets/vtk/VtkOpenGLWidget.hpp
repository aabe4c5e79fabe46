#pragma once
// A QOpenGLWidget hosting a VTK render window. Debian's VTK 9.1 builds its Qt widget for Qt5
// only, so this bridge renders a vtkGenericOpenGLRenderWindow inside the widget's own context
// and framebuffer and forwards Qt input to a vtkGenericRenderWindowInteractor.

#include <vtkNew.h>

#include <QHash>
#include <QOpenGLWidget>

class QTimer;
class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkRenderer;
class vtkRenderWindowInteractor;

namespace auvmag::widgets {

class VtkOpenGLWidget : public QOpenGLWidget {
  Q_OBJECT

 public:
  explicit VtkOpenGLWidget(QWidget* parent = nullptr);
  ~VtkOpenGLWidget() override;

  /// The format VTK needs (OpenGL 3.2 core, double buffer, no multisampling). Pass it to
  /// QSurfaceFormat::setDefaultFormat() before the QApplication is created.
  static QSurfaceFormat vtkSurfaceFormat();

  /// Why VTK cannot render on this platform (no OpenGL context, or one older than 3.2), empty
  /// when it can. Call it once the QApplication exists and before any VtkOpenGLWidget is made:
  /// VTK crashes on a context that failed to be created.
  static QString openGlProblem();

  vtkGenericOpenGLRenderWindow* renderWindow() const;
  vtkRenderWindowInteractor* interactor() const;
  /// The one renderer filling the widget.
  vtkRenderer* renderer() const;

 public slots:
  /// Schedules a repaint; VTK renders only inside paintGL, where the context is current.
  void requestRender();

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;

  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void keyReleaseEvent(QKeyEvent* event) override;
  void enterEvent(QEnterEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  void onMakeCurrent();
  void onIsCurrent(void* call_data);
  void onCreateTimer();
  void onDestroyTimer();
  void releaseGraphics();
  /// Device pixels: VTK works in framebuffer pixels, Qt events in device-independent ones.
  int toDevice(double logical) const;
  void setPointerInfo(const QPointF& position, Qt::KeyboardModifiers modifiers, int repeat = 0);
  void pressButton(QMouseEvent* event, int repeat);
  void setKeyInfo(QKeyEvent* event);

  vtkNew<vtkGenericOpenGLRenderWindow> render_window_;
  vtkNew<vtkGenericRenderWindowInteractor> interactor_;
  vtkNew<vtkRenderer> renderer_;
  QHash<int, QTimer*> timers_;  ///< platform timer id -> its QTimer
  int next_timer_id_ = 1;
  double wheel_remainder_deg_ = 0;
  bool gl_initialized_ = false;
};

}  // namespace auvmag::widgets
