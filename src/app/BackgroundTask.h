// Work the GUI thread must not do (reading a file, rebuilding a million-fix path) run on a
// worker thread while the window's event loop keeps turning, behind a progress dialog that
// shows after 400 ms and can cancel. The caller waits, so it reads as a plain function call.
#pragma once

#include <QCoreApplication>
#include <QEventLoop>
#include <QFutureWatcher>
#include <QProgressDialog>
#include <QString>
#include <QWidget>
#include <QtConcurrent/QtConcurrent>
#include <memory>

namespace sharksim::app {

// Runs `work` (which must capture only copies: after a cancel the worker finishes on its own
// and its result is dropped) and returns its result, or nullptr if the user cancelled.
template <class Result, class Work>
std::shared_ptr<Result> runWithProgress(QWidget* parent, const QString& title, const QString& label,
                                        Work work) {
  QFutureWatcher<std::shared_ptr<Result>> watcher;
  QEventLoop loop;
  QObject::connect(&watcher, &QFutureWatcher<std::shared_ptr<Result>>::finished, &loop,
                   &QEventLoop::quit);
  watcher.setFuture(QtConcurrent::run(std::move(work)));
  QProgressDialog progress(label, QCoreApplication::translate("BackgroundTask", "Cancel"), 0, 0,
                           parent);
  progress.setWindowTitle(title);
  progress.setWindowModality(Qt::WindowModal);
  progress.setMinimumDuration(400);
  bool cancelled = false;
  QObject::connect(&progress, &QProgressDialog::canceled, &loop, [&] {
    cancelled = true;
    loop.quit();
  });
  if (!watcher.isFinished()) loop.exec();
  progress.reset();
  if (cancelled) return nullptr;
  return watcher.result();
}

}  // namespace sharksim::app
