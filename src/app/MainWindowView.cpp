// The 3D view: its shader warm-up, its share of the window, its input and its picture. The view
// is a QVTKOpenGLStereoWidget: a native window inside the main window. Under Mesa llvmpipe
// (headless machines, VMs) that doubles the frame rate over QVTKOpenGLNativeWidget, whose every
// frame Qt composes with the whole window in software (measured in docs/performance.md). The
// price is that mouse, drop and hover events reach the embedded window, not the widget, so they
// are filtered here; and a grab of the main window leaves the view blank, so grabWindow() draws
// the view's frame, read back from VTK, into it.
#include <QVTKOpenGLStereoWidget.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkUnsignedCharArray.h>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QTimer>
#include <QToolTip>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <iterator>

#include "MainWindow.h"
#include "PlaybackBar.h"
#include "QcTableModel.h"
#include "core/track/QcFlags.h"
#include "render/PlaybackScene.h"
#include "render/TrackScene.h"
#include "ui_MainWindow.h"

namespace sharksim::app {

void MainWindow::setUpTrackViewInput() {
  ui_->trackView->embeddedOpenGLWindow()->installEventFilter(this);
  hover_timer_ = new QTimer(this);
  hover_timer_->setSingleShot(true);
  hover_timer_->setInterval(700);  // Qt's own tool-tip delay
  connect(hover_timer_, &QTimer::timeout, this, &MainWindow::showTrackViewToolTip);
  // The embedded window makes its OpenGL context on first show; compiling the shaders waits
  // for its first frame, and for the event loop after it.
  connect(ui_->trackView->embeddedOpenGLWindow(), &QOpenGLWindow::frameSwapped, this, [this] {
    if (!warmed_up_) QTimer::singleShot(0, this, &MainWindow::warmUpRenderer);
  });
}

// Over a legend entry: what its flags mean; elsewhere: how to move the camera.
void MainWindow::showTrackViewToolTip() {
  QString text = tr("Drag to turn the camera (orbit view: round the shark), wheel to zoom");
  if (!scene_->empty()) {
    // VTK counts pixels from the bottom-left corner, in device pixels.
    const double ratio = ui_->trackView->devicePixelRatioF();
    const int x = static_cast<int>(hover_pos_.x() * ratio);
    const int y = static_cast<int>((ui_->trackView->height() - hover_pos_.y()) * ratio);
    if (const auto family = scene_->legendFamilyAt(x, y)) {
      text = flagDescriptions(render::flagFamilyStyle(*family).bits);
    }
  }
  QToolTip::showText(ui_->trackView->mapToGlobal(hover_pos_), text, ui_->trackView,
                     QRect(hover_pos_ - QPoint(6, 6), QSize(12, 12)));
}

void MainWindow::warmUpRenderer() {
  if (warmed_up_) return;
  warmed_up_ = true;
  if (!scene_->empty() || loading_) {
    emit rendererReady();  // a track came first: its first frame compiled the shaders
    return;
  }
  // Ten level fixes with one of each kind of glyph (excluded rings for a speed outlier and for
  // both duplicates, a note for a gap, whose dashes are drawn too): every shader the scene uses
  // is then compiled here, not in the first file's first frame (the sample's took 70 ms).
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
  try {
    SimulationOptions model;
    model.mesh_vertices = kMinSharkVertices;
    Simulation sim(tiny, model);
    render::PlaybackScene warm;
    warm.build(sim, tiny, renderer_, playbackOptions());
    render();
    warm.clear();
  } catch (const std::exception&) {
    // Only a warm-up: the first file then compiles the shaders itself.
  }
  if (scene_->empty())
    placeholder_->showMessage(renderer_,
                              tr("Open a track file: File > Open, or drop it here.").toStdString());
  render();
  emit rendererReady();
}

void MainWindow::showEvent(QShowEvent* event) {
  QMainWindow::showEvent(event);
  if (docks_sized_) return;
  docks_sized_ = true;
  // 40% of the window for the QC table (the table fits any width), the rest for the view:
  // at 1024 px a fixed 560 px left the view 460 px, where the legend covered the title.
  const int qc_px = std::clamp(width() * 40 / 100, 300, 560);
  resizeDocks({ui_->qcDock}, {qc_px}, Qt::Horizontal);
}

QImage MainWindow::renderedView() {
  // Drawn now and read back from VTK's own framebuffer. The embedded window's framebuffer
  // (grabFramebuffer) holds what Qt last painted, and Qt paints VTK's new frame only on a
  // deferred update request (a 5 ms timer): a grab straight after a load read the placeholder.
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

QImage MainWindow::grabWindow() {
  QImage image = grab().toImage();
  const QImage view = renderedView();
  if (image.isNull() || view.isNull()) return image;
  QPainter painter(&image);
  painter.drawImage(QRect(ui_->trackView->mapTo(this, QPoint(0, 0)), ui_->trackView->size()), view);
  return image;
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
  if (watched != ui_->trackView->embeddedOpenGLWindow())
    return QMainWindow::eventFilter(watched, event);
  // The view is a window of its own (see the file comment): files dropped on it, and the
  // pointer resting on it, reach the main window only through here.
  switch (event->type()) {
    case QEvent::DragEnter:
    case QEvent::DragMove:
      dragEnterEvent(static_cast<QDragEnterEvent*>(event));
      return true;
    case QEvent::Drop:
      dropEvent(static_cast<QDropEvent*>(event));
      return true;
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
  if (scene_->empty()) return QMainWindow::eventFilter(watched, event);
  const render::CameraMode mode = settings_.cameraMode();
  auto redraw = [this] {
    if (!playback_->clock().playing()) showTime(playback_->clock().time_s(), 0.0);
  };
  switch (event->type()) {
    case QEvent::MouseButtonPress:
      drag_from_ = static_cast<QMouseEvent*>(event)->pos();
      dragging_ = true;
      if (mode == render::CameraMode::Orbit) return true;  // the rig turns, not VTK's style
      if (mode != render::CameraMode::Free) setCameraMode(render::CameraMode::Free);
      break;
    case QEvent::MouseMove:
      if (dragging_ && mode == render::CameraMode::Orbit) {
        const QPoint d = static_cast<QMouseEvent*>(event)->pos() - drag_from_;
        drag_from_ = static_cast<QMouseEvent*>(event)->pos();
        scene_->orbitBy(0.4 * d.x(), 0.4 * d.y());
        redraw();
        return true;
      }
      break;
    case QEvent::MouseButtonRelease:
      dragging_ = false;
      if (mode == render::CameraMode::Orbit) return true;
      break;
    case QEvent::Wheel: {
      auto* wheel = static_cast<QWheelEvent*>(event);
      const double factor = std::pow(1.15, wheel->angleDelta().y() / 120.0);
      if (mode == render::CameraMode::Free || mode == render::CameraMode::Overview) {
        // The camera is the user's: zoom on the pointer, as a map does (VTK's own wheel
        // zooms on the view's centre). VTK counts device pixels from the bottom-left.
        if (mode != render::CameraMode::Free) setCameraMode(render::CameraMode::Free);
        const double ratio = ui_->trackView->devicePixelRatioF();
        const QPointF at = wheel->position();
        scene_->zoomAt(at.x() * ratio, (ui_->trackView->height() - at.y()) * ratio, factor);
      } else {
        // Follow, orbit and map views stay centred on the animal.
        scene_->zoomBy(factor);
      }
      redraw();
      return true;
    }
    case QEvent::Resize:
      // The render window learns its new size after this event: draw again once it has.
      QTimer::singleShot(0, this, [this] {
        if (!scene_->empty()) showTime(playback_->clock().time_s(), 0.0);
      });
      break;
    default:
      break;
  }
  return QMainWindow::eventFilter(watched, event);
}

}  // namespace sharksim::app
