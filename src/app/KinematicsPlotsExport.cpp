// The kinematics plots written to PNG and SVG: a copy laid out at the file's size, with the
// file and individual as a title above the plots, saved atomically.
#include <QBuffer>
#include <QCoreApplication>
#include <QImage>
#include <QLabel>
#include <QPainter>
#include <QSvgGenerator>

#include "AtomicSave.h"
#include "KinematicsPlots.h"

namespace sharksim::app {
namespace {

bool fail(QString* error, const QString& message) {
  if (error != nullptr) *error = message;
  return false;
}

// Encoded in memory, then written whole by AtomicFile (AtomicSave.h).
template <typename Write>
bool saveAtomically(const QString& path, QString* error, Write write) {
  QBuffer buffer;
  buffer.open(QIODevice::WriteOnly);
  if (!write(buffer)) {
    return fail(error, QObject::tr("cannot write %1: cannot encode the drawing").arg(path));
  }
  buffer.close();
  return saveBytesAtomically(path, buffer.data(), error);
}

}  // namespace

std::unique_ptr<KinematicsPlots> KinematicsPlots::offscreenCopy(QSize size) const {
  // A second widget laid out at the asked size, so fonts stay their size instead of scaling,
  // and this one (in the window) neither flickers nor changes size.
  auto copy = std::make_unique<KinematicsPlots>();
  copy->setAttribute(Qt::WA_DontShowOnScreen);
  copy->resize(size);
  copy->adopt(series_, vmax_m_s_, time_base_);
  copy->cursor_t_s_ = cursor_t_s_;
  copy->t0_s_ = t0_s_;
  copy->t1_s_ = t1_s_;
  // A picture on its own needs to say what it shows; in the window the title bar does.
  copy->title_ = title_;
  copy->title_label_->setText(title_.isEmpty() ? tr("SharkSim kinematics") : title_);
  copy->title_label_->show();
  copy->show();
  // Qt Charts lays out axes on posted layout requests; user input stays queued meanwhile.
  QCoreApplication::processEvents(QEventLoop::ExcludeUserInputEvents);
  return copy;
}

bool KinematicsPlots::exportPng(const QString& path, QSize size, QString* error) const {
  if (!series_) return fail(error, tr("no track to plot"));
  if (size.isEmpty()) return fail(error, tr("%1: empty image size").arg(path));
  QImage image(size, QImage::Format_RGB32);
  image.fill(Qt::white);
  offscreenCopy(size)->render(&image);
  return saveAtomically(path, error, [&](QBuffer& file) { return image.save(&file, "PNG"); });
}

bool KinematicsPlots::exportSvg(const QString& path, QString* error) const {
  if (!series_) return fail(error, tr("no track to plot"));
  const QSize size = width() >= 200 && height() >= 150 ? this->size() : QSize(1200, 600);
  const std::unique_ptr<KinematicsPlots> copy = offscreenCopy(size);
  return saveAtomically(path, error, [&](QBuffer& file) {
    QSvgGenerator generator;
    generator.setOutputDevice(&file);
    generator.setSize(size);
    generator.setViewBox(QRect(QPoint(0, 0), size));
    generator.setTitle(title_.isEmpty() ? tr("SharkSim kinematics")
                                        : tr("SharkSim kinematics: %1").arg(title_));
    QPainter painter;
    if (!painter.begin(&generator)) return false;
    copy->render(&painter);
    return painter.end();
  });
}

}  // namespace sharksim::app
