#include "vtk/VtkOpenGLWidget.hpp"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <QGuiApplication>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QSurfaceFormat>
#include <QTimer>
#include <QWheelEvent>
#include <cmath>

namespace auvmag::widgets {
namespace {

// vtkCommand observers as member calls, so the widget needs no static trampolines per event.
template <typename Handler>
void observe(vtkObject* subject, unsigned long event, Handler handler) {
  using F = Handler;
  auto command = vtkSmartPointer<vtkCallbackCommand>::New();
  auto* stored = new F(std::move(handler));
  command->SetClientData(stored);
  command->SetCallback([](vtkObject*, unsigned long, void* client, void* call_data) {
    (*static_cast<F*>(client))(call_data);
  });
  command->SetClientDataDeleteCallback([](void* client) { delete static_cast<F*>(client); });
  subject->AddObserver(event, command);
}

}  // namespace

QSurfaceFormat VtkOpenGLWidget::vtkSurfaceFormat() {
  QSurfaceFormat format;
  format.setRenderableType(QSurfaceFormat::OpenGL);
  format.setVersion(3, 2);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
  format.setRedBufferSize(8);
  format.setGreenBufferSize(8);
  format.setBlueBufferSize(8);
  format.setAlphaBufferSize(8);
  format.setDepthBufferSize(24);
  format.setStencilBufferSize(8);
  format.setSamples(0);
  return format;
}

QString VtkOpenGLWidget::openGlProblem() {
  const QString platform = QGuiApplication::platformName();
  // Qt's raster-only platforms may still create a context (GLX on a display) but cannot
  // compose a QOpenGLWidget, and VTK crashes on its first frame there; Qt has no public
  // query for that capability, so they are named.
  if (platform == QStringLiteral("offscreen") || platform == QStringLiteral("minimal")) {
    return tr("the \"%1\" display platform cannot show OpenGL widgets").arg(platform);
  }
  QOpenGLContext context;
  context.setFormat(vtkSurfaceFormat());
  if (!context.create()) {
    return tr("no OpenGL context can be created on the \"%1\" display platform").arg(platform);
  }
  QOffscreenSurface surface;
  surface.setFormat(context.format());
  surface.create();
  if (!surface.isValid() || !context.makeCurrent(&surface)) {
    return tr("the OpenGL context of the \"%1\" display platform cannot be used").arg(platform);
  }
  const QSurfaceFormat got = context.format();
  context.doneCurrent();
  if (got.version() < qMakePair(3, 2)) {
    return tr("the display offers OpenGL %1.%2 only")
        .arg(got.majorVersion())
        .arg(got.minorVersion());
  }
  return {};
}

VtkOpenGLWidget::VtkOpenGLWidget(QWidget* parent) : QOpenGLWidget(parent) {
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(true);
  setMinimumSize(200, 150);

  // Qt owns the context and the default framebuffer; VTK renders into its own offscreen
  // framebuffer and this widget blits it after every render (FrameBlitMode NoBlit).
  render_window_->SetOwnContext(false);
  render_window_->SetReadyForRendering(false);
  render_window_->SetFrameBlitModeToNoBlit();
  render_window_->SetMultiSamples(0);
  render_window_->SetForceMaximumHardwareLineWidth(1);
  render_window_->AddRenderer(renderer_);
  // VTK's default transparent background would leave the widget's framebuffer with alpha 0,
  // which Qt composites (and grabFramebuffer returns) as black.
  renderer_->SetBackgroundAlpha(1.0);

  render_window_->SetInteractor(interactor_);
  interactor_->SetRenderWindow(render_window_);
  // The interactor must not render outside paintGL: its RenderEvent becomes a repaint request.
  interactor_->EnableRenderOff();
  interactor_->SetTimerEventResetsTimer(false);
  auto style = vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New();
  interactor_->SetInteractorStyle(style);

  observe(render_window_.Get(), vtkCommand::WindowMakeCurrentEvent,
          [this](void*) { onMakeCurrent(); });
  observe(render_window_.Get(), vtkCommand::WindowIsCurrentEvent,
          [this](void* call_data) { onIsCurrent(call_data); });
  observe(interactor_.Get(), vtkCommand::RenderEvent, [this](void*) { requestRender(); });
  observe(interactor_.Get(), vtkCommand::CreateTimerEvent, [this](void*) { onCreateTimer(); });
  observe(interactor_.Get(), vtkCommand::DestroyTimerEvent, [this](void*) { onDestroyTimer(); });
}

VtkOpenGLWidget::~VtkOpenGLWidget() {
  releaseGraphics();
  // The observers capture `this`; the VTK objects may outlive the widget through smart pointers
  // held elsewhere (pipelines), so detach them now.
  render_window_->RemoveObservers(vtkCommand::WindowMakeCurrentEvent);
  render_window_->RemoveObservers(vtkCommand::WindowIsCurrentEvent);
  interactor_->RemoveObservers(vtkCommand::RenderEvent);
  interactor_->RemoveObservers(vtkCommand::CreateTimerEvent);
  interactor_->RemoveObservers(vtkCommand::DestroyTimerEvent);
  qDeleteAll(timers_);
}

vtkGenericOpenGLRenderWindow* VtkOpenGLWidget::renderWindow() const { return render_window_; }
vtkRenderWindowInteractor* VtkOpenGLWidget::interactor() const { return interactor_; }
vtkRenderer* VtkOpenGLWidget::renderer() const { return renderer_; }

void VtkOpenGLWidget::requestRender() { update(); }

void VtkOpenGLWidget::onMakeCurrent() {
  if (context() && QOpenGLContext::currentContext() != context()) makeCurrent();
}

void VtkOpenGLWidget::onIsCurrent(void* call_data) {
  auto* is_current = static_cast<bool*>(call_data);
  *is_current = context() != nullptr && QOpenGLContext::currentContext() == context();
}

void VtkOpenGLWidget::initializeGL() {
  // A widget moved to another top-level window (e.g. a floating dock) gets a new context; VTK's
  // textures and buffers of the old one must be released while it is still current.
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &VtkOpenGLWidget::releaseGraphics,
          Qt::UniqueConnection);
  render_window_->SetReadyForRendering(true);
  render_window_->OpenGLInitContext();
  render_window_->SetReadyForRendering(false);
  gl_initialized_ = true;
  interactor_->Initialize();
  interactor_->Enable();
}

void VtkOpenGLWidget::releaseGraphics() {
  if (!gl_initialized_ || !context()) return;
  makeCurrent();
  render_window_->ReleaseGraphicsResources(render_window_);
  doneCurrent();
  gl_initialized_ = false;
}

void VtkOpenGLWidget::resizeGL(int w, int h) {
  const int width_px = toDevice(w), height_px = toDevice(h);
  render_window_->SetSize(width_px, height_px);
  interactor_->SetSize(width_px, height_px);
  interactor_->ConfigureEvent();
}

void VtkOpenGLWidget::paintGL() {
  if (!gl_initialized_) initializeGL();
  const int width_px = toDevice(width()), height_px = toDevice(height());
  if (render_window_->GetSize()[0] != width_px || render_window_->GetSize()[1] != height_px) {
    render_window_->SetSize(width_px, height_px);
    interactor_->SetSize(width_px, height_px);
  }
  render_window_->SetReadyForRendering(true);
  vtkOpenGLState* state = render_window_->GetState();
  // Qt's painting may have changed GL state behind VTK's state cache.
  state->Reset();
  state->Push();
  state->vtkglDepthFunc(GL_LEQUAL);
  render_window_->Render();
  state->Pop();

  state->PushDrawFramebufferBinding();
  state->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
  render_window_->BlitDisplayFramebuffer();
  state->PopDrawFramebufferBinding();
  render_window_->SetReadyForRendering(false);
}

int VtkOpenGLWidget::toDevice(double logical) const {
  return static_cast<int>(std::lround(logical * devicePixelRatioF()));
}

void VtkOpenGLWidget::setPointerInfo(const QPointF& position, Qt::KeyboardModifiers modifiers,
                                     int repeat) {
  interactor_->SetEventInformationFlipY(toDevice(position.x()), toDevice(position.y()),
                                        (modifiers & Qt::ControlModifier) ? 1 : 0,
                                        (modifiers & Qt::ShiftModifier) ? 1 : 0, 0, repeat);
  interactor_->SetAltKey((modifiers & Qt::AltModifier) ? 1 : 0);
}

void VtkOpenGLWidget::pressButton(QMouseEvent* event, int repeat) {
  setPointerInfo(event->position(), event->modifiers(), repeat);
  switch (event->button()) {
    case Qt::LeftButton:
      interactor_->LeftButtonPressEvent();
      break;
    case Qt::MiddleButton:
      interactor_->MiddleButtonPressEvent();
      break;
    case Qt::RightButton:
      interactor_->RightButtonPressEvent();
      break;
    default:
      break;
  }
  event->accept();
}

void VtkOpenGLWidget::mousePressEvent(QMouseEvent* event) { pressButton(event, 0); }

// VTK recognises a double click as a press with repeat count 1.
void VtkOpenGLWidget::mouseDoubleClickEvent(QMouseEvent* event) { pressButton(event, 1); }

void VtkOpenGLWidget::mouseReleaseEvent(QMouseEvent* event) {
  setPointerInfo(event->position(), event->modifiers());
  switch (event->button()) {
    case Qt::LeftButton:
      interactor_->LeftButtonReleaseEvent();
      break;
    case Qt::MiddleButton:
      interactor_->MiddleButtonReleaseEvent();
      break;
    case Qt::RightButton:
      interactor_->RightButtonReleaseEvent();
      break;
    default:
      break;
  }
  event->accept();
}

void VtkOpenGLWidget::mouseMoveEvent(QMouseEvent* event) {
  setPointerInfo(event->position(), event->modifiers());
  interactor_->MouseMoveEvent();
  event->accept();
}

void VtkOpenGLWidget::wheelEvent(QWheelEvent* event) {
  setPointerInfo(event->position(), event->modifiers());
  // angleDelta is in eighths of a degree; VTK expects one event per 15° notch, and touchpads
  // deliver fractions of a notch that must add up.
  wheel_remainder_deg_ += event->angleDelta().y() / 8.0;
  while (wheel_remainder_deg_ >= 15) {
    interactor_->MouseWheelForwardEvent();
    wheel_remainder_deg_ -= 15;
  }
  while (wheel_remainder_deg_ <= -15) {
    interactor_->MouseWheelBackwardEvent();
    wheel_remainder_deg_ += 15;
  }
  event->accept();
}

namespace {

// The X11 keysym names VTK's styles test for; printable keys use their character.
const char* keySym(int key) {
  switch (key) {
    case Qt::Key_Left:
      return "Left";
    case Qt::Key_Right:
      return "Right";
    case Qt::Key_Up:
      return "Up";
    case Qt::Key_Down:
      return "Down";
    case Qt::Key_Escape:
      return "Escape";
    case Qt::Key_Return:
      return "Return";
    case Qt::Key_Space:
      return "space";
    case Qt::Key_Plus:
      return "plus";
    case Qt::Key_Minus:
      return "minus";
    case Qt::Key_Shift:
      return "Shift_L";
    case Qt::Key_Control:
      return "Control_L";
    default:
      return nullptr;
  }
}

}  // namespace

void VtkOpenGLWidget::setKeyInfo(QKeyEvent* event) {
  const QByteArray text = event->text().toLatin1();
  const char key_code = text.isEmpty() ? '\0' : text.at(0);
  const char* sym = keySym(event->key());
  // VTK copies the key symbol, so `text` may go out of scope afterwards.
  interactor_->SetKeyEventInformation((event->modifiers() & Qt::ControlModifier) ? 1 : 0,
                                      (event->modifiers() & Qt::ShiftModifier) ? 1 : 0, key_code,
                                      event->count(), sym ? sym : text.constData());
}

void VtkOpenGLWidget::keyPressEvent(QKeyEvent* event) {
  setKeyInfo(event);
  interactor_->KeyPressEvent();
  interactor_->CharEvent();
  event->accept();
}

void VtkOpenGLWidget::keyReleaseEvent(QKeyEvent* event) {
  setKeyInfo(event);
  interactor_->KeyReleaseEvent();
  event->accept();
}

void VtkOpenGLWidget::enterEvent(QEnterEvent* event) {
  interactor_->EnterEvent();
  QOpenGLWidget::enterEvent(event);
}

void VtkOpenGLWidget::leaveEvent(QEvent* event) {
  interactor_->LeaveEvent();
  QOpenGLWidget::leaveEvent(event);
}

void VtkOpenGLWidget::onCreateTimer() {
  const int platform_id = next_timer_id_++;
  auto* timer = new QTimer(this);
  timer->setTimerType(Qt::PreciseTimer);
  timer->setSingleShot(interactor_->GetTimerEventType() == vtkRenderWindowInteractor::OneShotTimer);
  timer->setInterval(static_cast<int>(interactor_->GetTimerEventDuration()));
  connect(timer, &QTimer::timeout, this, [this, platform_id] {
    int vtk_id = interactor_->GetVTKTimerId(platform_id);
    interactor_->InvokeEvent(vtkCommand::TimerEvent, &vtk_id);
  });
  timers_.insert(platform_id, timer);
  // VTK reads the platform id back from the interactor after the event.
  interactor_->SetTimerEventPlatformId(platform_id);
  timer->start();
}

void VtkOpenGLWidget::onDestroyTimer() {
  if (QTimer* timer = timers_.take(interactor_->GetTimerEventPlatformId())) {
    timer->stop();
    timer->deleteLater();
  }
}

}  // namespace auvmag::widgets
