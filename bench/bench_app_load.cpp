// The window while a large file loads and plays (issue: the event loop never blocked over
// 100 ms while loading 1,000,000 fixes; plays at the render frame rate with every panel shown).
// A 10 ms timer records the longest gap between its ticks during MainWindow::openFile and
// during 3 s of playback; prints both, the load time and the frames drawn per second; then the
// same for taking fix 1 off the path, and the longest stall opening the file again over it.
// Usage: xvfb-run -a -s "-screen 0 1920x1080x24" sharksim_app_bench TRACK.csv
#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>
#include <cstdio>
#include <cstdlib>

#include "EventLoop.h"
#include "GlSetup.h"
#include "MainWindow.h"
#include "PlaybackBar.h"

namespace {

using sharksim::bench::runEventLoop_ms;

// The longest wait between two ticks of a 10 ms timer while `run` executes.
template <class Run>
double longestStall_ms(Run run) {
  QElapsedTimer since_tick;
  double worst = 0.0;
  QTimer timer;
  timer.setInterval(10);
  QObject::connect(&timer, &QTimer::timeout,
                   [&] { worst = std::max(worst, static_cast<double>(since_tick.restart())); });
  since_tick.start();
  timer.start();
  run();
  // One more tick: a stall at the very end (building the scene) shows only at the next one.
  runEventLoop_ms(30);
  return worst;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s TRACK.csv\n", argv[0]);
    return 2;
  }
  sharksim::app::setUpOpenGl();  // as the application does
  QApplication app(argc, argv);
  QApplication::setOrganizationName("SharkSimBench");
  sharksim::app::MainWindow window;
  window.setDialogsEnabled(false);
  const int width = argc > 2 ? std::atoi(argv[2]) : 1600,
            height = argc > 3 ? std::atoi(argv[3]) : 1000;
  window.resize(width, height);
  window.show();
  // As a user would: the window is up, its view has compiled its shaders, then a file opens.
  QElapsedTimer ready;
  ready.start();
  while (!window.rendererIsReady() && ready.elapsed() < 5000) runEventLoop_ms(20);
  QApplication::processEvents();
  QElapsedTimer load;
  load.start();
  bool opened = false;
  const double load_stall =
      longestStall_ms([&] { opened = window.openFile(QString::fromLocal8Bit(argv[1])); });
  const double load_ms = static_cast<double>(load.elapsed());
  if (!opened) {
    std::fprintf(stderr, "cannot open: %s\n", window.lastError().toLocal8Bit().constData());
    return 1;
  }
  int frames = 0;
  QObject::connect(window.playbackBar(), &sharksim::app::PlaybackBar::timeChanged,
                   [&frames] { ++frames; });
  window.playbackBar()->setRate(5.0);
  window.playbackBar()->togglePlay();
  QElapsedTimer play;
  play.start();
  const double play_stall = longestStall_ms([&] { runEventLoop_ms(3000); });
  const double play_fps = frames / (static_cast<double>(play.elapsed()) / 1000.0);
  // Taking a fix off the path rebuilds the path, plots and scene (on the loading thread too).
  QElapsedTimer toggle;
  toggle.start();
  bool toggled = false;
  const double toggle_stall = longestStall_ms([&] { toggled = window.setFixUsed(1, false); });
  const double toggle_ms = static_cast<double>(toggle.elapsed());
  // Opening a file over the loaded one: the old track is freed as the new one comes in.
  bool reopened = false;
  const double reopen_stall =
      longestStall_ms([&] { reopened = window.openFile(QString::fromLocal8Bit(argv[1])); });
  std::printf(
      "load_ms %.0f\nload_longest_stall_ms %.0f\nplay_fps %.1f\nplay_longest_stall_ms %.0f\n"
      "toggle_ms %.0f\ntoggle_longest_stall_ms %.0f\nreopen_longest_stall_ms %.0f\n",
      load_ms, load_stall, play_fps, play_stall, toggle_ms, toggle_stall, reopen_stall);
  if (!toggled || !reopened) {
    std::fprintf(stderr, "cannot %s\n", toggled ? "open the file again" : "toggle fix 1");
    return 1;
  }
  return 0;
}
