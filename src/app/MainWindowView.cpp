// The window's side of the 3D view (PlaybackView): what the user's camera moves and dropped
// files mean for the window, the view's share of it, and a grab that includes the view.
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QPainter>
#include <algorithm>

#include "MainWindow.h"
#include "PlaybackBar.h"
#include "PlaybackView.h"
#include "render/PlaybackScene.h"
#include "ui_MainWindow.h"

namespace sharksim::app {

void MainWindow::connectTrackView() {
  PlaybackView* view = ui_->trackView;
  connect(view, &PlaybackView::contextCreated, this,
          [this, view] { view->warmUp(playbackOptions(), loading_); });
  connect(view, &PlaybackView::rendererReady, this, &MainWindow::rendererReady);
  connect(view, &PlaybackView::fileDropped, this, [this](const QString& path) { openFile(path); });
  connect(view, &PlaybackView::cameraTakenOver, this,
          [this] { setCameraMode(render::CameraMode::Free); });
  connect(view, &PlaybackView::redrawWanted, this, &MainWindow::redrawPaused);
}

void MainWindow::redrawPaused() {
  if (!playback_->clock().playing()) showTime(playback_->clock().time_s(), 0.0);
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

QImage MainWindow::grabWindow() {
  // The view is a native window of its own, which a grab leaves blank: its frame, read back
  // from VTK, is drawn into the grab where the view sits.
  QImage image = grab().toImage();
  const QImage view = ui_->trackView->renderedFrame();
  if (image.isNull() || view.isNull()) return image;
  QPainter painter(&image);
  painter.drawImage(QRect(ui_->trackView->mapTo(this, QPoint(0, 0)), ui_->trackView->size()), view);
  return image;
}

PlaybackView* MainWindow::trackView() const {
  return ui_->trackView;
}

vtkRenderer* MainWindow::renderer() const {
  return ui_->trackView->renderer();
}

bool MainWindow::rendererIsReady() const {
  return ui_->trackView->rendererIsReady();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (!droppedLocalFile(event->mimeData()).isEmpty()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  const QString path = droppedLocalFile(event->mimeData());
  if (path.isEmpty()) return;
  event->acceptProposedAction();
  openFile(path);
}

}  // namespace sharksim::app
