// The view is a QVTKOpenGLStereoWidget: a native window inside the main window. Under Mesa
// llvmpipe (headless machines, VMs) that doubles the frame rate over QVTKOpenGLNativeWidget,
// whose every frame Qt composes with the whole window in software (measured in
// docs/performance.md). The price is that mouse, drop and hover events reach the embedded
// window, not the widget, so they are filtered here; and a grab of the main window leaves the
// view blank, so the window draws renderedFrame() into its grab.
#include "PlaybackView.h"

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkUnsignedCharArray.h>
#include <QDragEnterEvent>
#include <QMimeData>
#include <QMouseEvent>
#include <QTimer>
#include <QToolTip>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <iterator>

#include "QcTableModel.h"
#include "core/track/QcFlags.h"
#include "render/PlaybackScene.h"
#include "render/RenderWindowSetup.h"
#include "render/TrackScene.h"

namespace sharksim::app {
namespace {

// Ten level fixes with one of each kind of glyph (excluded rings for a speed outlier and for
// both duplicates, a note for a gap, whose dashes are drawn too): drawing them compiles every
// shader the scene uses.
QcTable warmUpTrack() {
  QcTable tiny;
  const double xs[] = {0, 1, 2, 9, 3, 3, 3.5, 4, 5, 6};
  const double ts[] = {0, 2, 4, 6, 8, 8, 8, 10, 60, 62};
  const std::uint32_t flags[] = {0, 0,          0, kSpeed, 0, kExactDuplicate, kDuplicateTime,
                                 0, kGapBefore, 0};
  constexpr std::size_t n = std::size(xs);
  for (std::size_t i = 0; i < n; ++i) {
    Fix fix;
    fix.time_s = ts[i];
    fix.x_m = xs[i];
    fix.y_m = i == 5 ? 0.3 * 4 : 0.3 * static_cast<double>(i);
    fix.row = static_cast<std::uint32_t>(i + 2);
    fix.flags = flags[i];
    tiny.fixes.push_back(fix);
    tiny.used.push_back((flags[i] & kExcludingFlags) == 0);
  }
  tiny.speed_m_s.assign(n, 0.5);
  tiny.overrides.assign(n, UseOverride::Automatic);
  tiny.summary.fixes = n;
  tiny.summary.used = static_cast<std::size_t>(std::count(tiny.used.begin(), tiny.used.end(), 1));
  tiny.summary.end_time_s = tiny.summary.duration_s = ts[n - 1];
  tiny.summary.median_step_m = 1.0;
  tiny.summary.median_interval_s = 2.0;
  tiny.summary.gap_threshold_s = 30.0;
  return tiny;
}

}  // namespace

QString droppedLocalFile(const QMimeData* mime) {
  const QList<QUrl> urls = mime ? mime->urls() : QList<QUrl>();
  if (urls.isEmpty() || !urls.first().isLocalFile()) return QString();
  return urls.first().toLocalFile();
}

PlaybackView::PlaybackView(QWidget* parent)
    : QVTKOpenGLStereoWidget(parent),
      scene_(std::make_unique<render::PlaybackScene>()),
      placeholder_(std::make_unique<render::TrackScene>()) {
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  setRenderWindow(window);
  render_window_ = window;
  renderer_ = render::setUpRenderWindow(window);  // as every offscreen view is
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  interactor()->SetInteractorStyle(style);
  embeddedOpenGLWindow()->installEventFilter(this);
  hover_timer_ = new QTimer(this);
  hover_timer_->setSingleShot(true);
  hover_timer_->setInterval(700);  // Qt's own tool-tip delay
  connect(hover_timer_, &QTimer::timeout, this, &PlaybackView::showToolTip);
  // The embedded window makes its OpenGL context on first show; compiling the shaders waits
  // for its first frame, and for the event loop after it.
  connect(embeddedOpenGLWindow(), &QOpenGLWindow::frameSwapped, this, [this] {
    if (context_announced_) return;
    context_announced_ = true;
    QTimer::singleShot(0, this, &PlaybackView::contextCreated);
  });
}

PlaybackView::~PlaybackView() = default;

void PlaybackView::render() {
  render::allowWideLines(render_window_);
  render_window_->Render();
}

void PlaybackView::showMessage(const QString& text) {
  message_ = text;
  placeholder_->showMessage(renderer_, text.toStdString());
}

void PlaybackView::clearMessage() {
  message_.clear();
  placeholder_->clear();
}

QSize PlaybackView::pixelSize() const {
  return size() * devicePixelRatioF();
}

void PlaybackView::warmUp(const render::PlaybackOptions& options, bool track_coming) {
  if (warmed_up_) return;
  warmed_up_ = true;
  if (!scene_->empty() || track_coming) {
    emit rendererReady();
    return;
  }
  const QcTable tiny = warmUpTrack();
  try {
    SimulationOptions model;
    model.mesh_vertices = kMinSharkVertices;
    Simulation sim(tiny, model);
    render::PlaybackScene warm;
    warm.build(sim, tiny, renderer_, options);
    render();
    warm.clear();
  } catch (const std::exception&) {
    // Only a warm-up: the first file then compiles the shaders itself.
  }
  if (scene_->empty() && !message_.isEmpty())
    placeholder_->showMessage(renderer_, message_.toStdString());  // the warm-up cleared it
  render();
  emit rendererReady();
}

QImage PlaybackView::renderedFrame() {
  // Qt paints VTK's new frame only on a deferred update request (a 5 ms timer): a grab straight
  // after a load would read the placeholder. So: drawn now, read from VTK's framebuffer.
  if (!render_window_->GetReadyForRendering()) return QImage();  // never shown: no context yet
  render();
  const int* size = render_window_->GetSize();
  const int w = size[0], h = size[1];
  if (w <= 0 || h <= 0) return QImage();
  vtkNew<vtkUnsignedCharArray> rgb;
  if (render_window_->GetPixelData(0, 0, w - 1, h - 1, /*front=*/1, rgb, 0) != VTK_OK)
    return QImage();
  QImage image(w, h, QImage::Format_RGB888);
  const unsigned char* pixels = rgb->GetPointer(0);
  for (int y = 0; y < h; ++y)  // OpenGL's rows go bottom up
    std::memcpy(image.scanLine(h - 1 - y), pixels + static_cast<std::size_t>(y) * w * 3,
                static_cast<std::size_t>(w) * 3);
  return image;
}

// Over a legend entry: what its flags mean; elsewhere: how to move the camera.
void PlaybackView::showToolTip() {
  QString text = tr("Drag to turn the camera (orbit view: round the shark), wheel to zoom");
  if (!scene_->empty()) {
    // VTK counts pixels from the bottom-left corner, in device pixels.
    const double ratio = devicePixelRatioF();
    const int x = static_cast<int>(hover_pos_.x() * ratio);
    const int y = static_cast<int>((height() - hover_pos_.y()) * ratio);
    if (const auto family = scene_->legendFamilyAt(x, y)) {
      text = flagDescriptions(render::flagFamilyStyle(*family).bits);
    }
  }
  QToolTip::showText(mapToGlobal(hover_pos_), text, this,
                     QRect(hover_pos_ - QPoint(6, 6), QSize(12, 12)));
}

bool PlaybackView::eventFilter(QObject* watched, QEvent* event) {
  if (watched != embeddedOpenGLWindow()) return QVTKOpenGLStereoWidget::eventFilter(watched, event);
  // The view is a window of its own (see the file comment): files dropped on it, and the
  // pointer resting on it, reach the widget only through here.
  if (handleDrop(event)) return true;
  trackHover(event);
  if (!scene_->empty() && moveCamera(event)) return true;
  return QVTKOpenGLStereoWidget::eventFilter(watched, event);
}

bool PlaybackView::handleDrop(QEvent* event) {
  switch (event->type()) {
    case QEvent::DragEnter:
    case QEvent::DragMove: {
      auto* drag = static_cast<QDragMoveEvent*>(event);
      if (!droppedLocalFile(drag->mimeData()).isEmpty()) drag->acceptProposedAction();
      return true;
    }
    case QEvent::Drop: {
      auto* drop = static_cast<QDropEvent*>(event);
      const QString path = droppedLocalFile(drop->mimeData());
      if (path.isEmpty()) return true;
      drop->acceptProposedAction();
      emit fileDropped(path);
      return true;
    }
    default:
      return false;
  }
}

void PlaybackView::trackHover(QEvent* event) {
  switch (event->type()) {
    case QEvent::MouseMove:
      if (static_cast<QMouseEvent*>(event)->buttons() == Qt::NoButton) {
        hover_pos_ = static_cast<QMouseEvent*>(event)->pos();
        hover_timer_->start();
      }
      break;
    case QEvent::MouseButtonPress:
    case QEvent::Wheel:
    case QEvent::Leave:
      hover_timer_->stop();
      QToolTip::hideText();
      break;
    default:
      break;
  }
}

// True when the event was the scene's (VTK's style must not also act on it).
bool PlaybackView::moveCamera(QEvent* event) {
  const auto mode = [this] { return scene_->cameraMode(); };
  switch (event->type()) {
    case QEvent::MouseButtonPress:
      drag_from_ = static_cast<QMouseEvent*>(event)->pos();
      dragging_ = true;
      if (mode() == render::CameraMode::Orbit) return true;  // the rig turns, not VTK's style
      if (mode() != render::CameraMode::Free) emit cameraTakenOver();
      return false;
    case QEvent::MouseMove:
      if (dragging_ && mode() == render::CameraMode::Orbit) {
        const QPoint d = static_cast<QMouseEvent*>(event)->pos() - drag_from_;
        drag_from_ = static_cast<QMouseEvent*>(event)->pos();
        scene_->orbitBy(0.4 * d.x(), 0.4 * d.y());
        emit redrawWanted();
        return true;
      }
      return false;
    case QEvent::MouseButtonRelease:
      dragging_ = false;
      return mode() == render::CameraMode::Orbit;
    case QEvent::Wheel: {
      auto* wheel = static_cast<QWheelEvent*>(event);
      const double factor = std::pow(1.15, wheel->angleDelta().y() / 120.0);
      if (mode() == render::CameraMode::Free || mode() == render::CameraMode::Overview) {
        // The camera is the user's: zoom on the pointer, as a map does (VTK's own wheel
        // zooms on the view's centre). VTK counts device pixels from the bottom-left.
        if (mode() != render::CameraMode::Free) emit cameraTakenOver();
        const double ratio = devicePixelRatioF();
        const QPointF at = wheel->position();
        scene_->zoomAt(at.x() * ratio, (height() - at.y()) * ratio, factor);
      } else {
        // Follow, orbit and map views stay centred on the animal.
        scene_->zoomBy(factor);
      }
      emit redrawWanted();
      return true;
    }
    case QEvent::Resize:
      // The render window learns its new size after this event: draw again once it has.
      QTimer::singleShot(0, this, &PlaybackView::redrawWanted);
      return false;
    default:
      return false;
  }
}

}  // namespace sharksim::app
