// The window soak (issue 14): the desktop window playing a track for MINUTES of real time,
// pressing play again whenever it reaches the end, with its resident memory sampled every 10 s
// and the frames drawn counted. Prints the samples and, after the first minute (shaders,
// caches, the first pass), the lowest and highest RSS. Exit 1 when they differ by more than 5 %.
// Usage: xvfb-run -a -s "-screen 0 1920x1080x24" sharksim_window_soak TRACK [MINUTES] [RATE|fit]
#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "EventLoop.h"
#include "GlSetup.h"
#include "MainWindow.h"
#include "PlaybackBar.h"
#include "ResidentMemory.h"

namespace {

using sharksim::bench::residentMb;
using sharksim::bench::runEventLoop_ms;

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s TRACK [MINUTES] [RATE|fit]\n", argv[0]);
    return 2;
  }
  const double minutes = argc > 2 ? std::atof(argv[2]) : 30.0;
  if (!(minutes >= 2.0)) {  // memory is judged after the first minute
    std::fprintf(stderr, "%s: MINUTES must be at least 2\n", argv[0]);
    return 2;
  }
  const std::string rate = argc > 3 ? argv[3] : "fit";
  sharksim::app::setUpOpenGl();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("SharkSimSoak");  // not the user's settings
  sharksim::app::MainWindow window;
  window.setDialogsEnabled(false);
  window.resize(1440, 900);  // the application's default size
  window.show();
  QElapsedTimer ready;
  ready.start();
  while (!window.rendererIsReady() && ready.elapsed() < 5000) runEventLoop_ms(20);
  if (!window.openFile(QString::fromLocal8Bit(argv[1]))) {
    std::fprintf(stderr, "cannot open: %s\n", window.lastError().toLocal8Bit().constData());
    return 1;
  }
  sharksim::app::PlaybackBar* bar = window.playbackBar();
  if (rate == "fit") {
    bar->setFit();
  } else {
    bar->setRate(std::atof(rate.c_str()));
  }
  long frames = 0, passes = 0;
  QObject::connect(bar, &sharksim::app::PlaybackBar::timeChanged, [&frames] { ++frames; });
  // At the end the clock pauses; the user presses play, which starts from the beginning.
  QObject::connect(bar, &sharksim::app::PlaybackBar::playingChanged, [&](bool playing) {
    if (playing) return;
    ++passes;
    QTimer::singleShot(0, bar, &sharksim::app::PlaybackBar::togglePlay);
  });
  bar->togglePlay();

  std::printf("elapsed_s,rss_mb,frames,passes\n");
  QElapsedTimer elapsed;
  elapsed.start();
  double low = 1e300, high = 0.0;
  long frames_at_minute = 0;
  const double total_s = minutes * 60.0;
  for (double next_s = 10.0; next_s <= total_s + 1e-9; next_s += 10.0) {
    runEventLoop_ms(static_cast<int>(next_s * 1000.0) - static_cast<int>(elapsed.elapsed()));
    const double rss = residentMb();
    const double t_s = static_cast<double>(elapsed.elapsed()) / 1000.0;
    std::printf("%.0f,%.1f,%ld,%ld\n", t_s, rss, frames, passes);
    std::fflush(stdout);
    if (t_s < 60.0) {
      frames_at_minute = frames;
      continue;
    }
    low = std::min(low, rss);
    high = std::max(high, rss);
  }
  const double fps = static_cast<double>(frames - frames_at_minute) /
                     std::max(1.0, static_cast<double>(elapsed.elapsed()) / 1000.0 - 60.0);
  const double spread = low > 0.0 && high > 0.0 ? high / low - 1.0 : 0.0;
  std::printf("# after the first minute: RSS %.1f-%.1f MB (%.2f %%), %.1f frames/s, %ld passes\n",
              low, high, 100.0 * spread, fps, passes);
  return spread > 0.05 ? 1 : 0;
}
