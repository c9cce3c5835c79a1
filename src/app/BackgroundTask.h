// Work the GUI thread must not do (reading a file, rebuilding a million-fix path) run on a
// worker thread while the window's event loop keeps turning, behind a progress dialog that
// shows after 400 ms and can cancel. The caller waits, so it reads as a plain function call.
#pragma once

#include <QCoreApplication>
#include <QEventLoop>
#include <QFutureWatcher>
#include <QProgressDialog>
#include <QString>
#include <QTimer>
#include <QWidget>
#include <QtConcurrent/QtConcurrent>
#include <atomic>
#include <cstddef>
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

// How far a task of runCancellable is: the worker writes, the dialog reads.
struct TaskProgress {
  std::atomic<std::size_t> done{0};
  std::atomic<std::size_t> total{0};  // 0 while unknown: a busy bar
  std::atomic<bool> cancel{false};    // set by Cancel; the worker stops at its next check

  // A progress callback for the core's writers: records the count, says whether to go on.
  bool report(std::size_t done_now, std::size_t total_now) {
    total = total_now;
    done = done_now;
    return !cancel;
  }
};

// For work that can stop half-way and report how far it is (writing a large file): the dialog
// shows a bar filled from `progress`, and Cancel sets progress.cancel and then waits for `work`
// to return, so `work` may use the caller's data by reference (it must check the flag often).
// Returns what `work(progress)` returned, cancelled or not: only the work knows whether it
// stopped before or after the point of no return (an output already committed).
template <class Result, class Work>
std::shared_ptr<Result> runCancellable(QWidget* parent, const QString& title, const QString& label,
                                       Work work) {
  auto progress = std::make_shared<TaskProgress>();
  QFutureWatcher<std::shared_ptr<Result>> watcher;
  QEventLoop loop;
  QObject::connect(&watcher, &QFutureWatcher<std::shared_ptr<Result>>::finished, &loop,
                   &QEventLoop::quit);
  watcher.setFuture(
      QtConcurrent::run([progress, work = std::move(work)]() mutable { return work(*progress); }));
  QProgressDialog dialog(label, QCoreApplication::translate("BackgroundTask", "Cancel"), 0, 0,
                         parent);
  dialog.setWindowTitle(title);
  dialog.setWindowModality(Qt::WindowModal);
  dialog.setMinimumDuration(400);
  QTimer poll;
  QObject::connect(&poll, &QTimer::timeout, &dialog, [&] {
    // wasCanceled, not the canceled signal: it also sees Esc, closing the dialog and cancel().
    if (dialog.wasCanceled()) progress->cancel = true;
    const std::size_t total = progress->total;
    if (total == 0 || progress->cancel) return;
    // QProgressDialog counts in int: per mille keeps any row count in range.
    if (dialog.maximum() != 1000) dialog.setMaximum(1000);
    dialog.setValue(static_cast<int>(1000.0 * static_cast<double>(progress->done) /
                                     static_cast<double>(total)));
  });
  poll.start(100);
  if (!watcher.isFinished()) loop.exec();  // after a Cancel too: the worker stops on its own
  poll.stop();
  dialog.reset();
  return watcher.result();
}

}  // namespace sharksim::app
