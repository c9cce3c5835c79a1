// The window benchmarks' wait: the event loop run for `ms` as QApplication::exec() runs it,
// waiting rather than spinning (a loop of processEvents() calls would take a core from
// llvmpipe's rasterizer threads).
#pragma once

#include <QEventLoop>
#include <QTimer>

namespace sharksim::bench {

inline void runEventLoop_ms(int ms) {
  QEventLoop loop;
  QTimer::singleShot(ms, &loop, &QEventLoop::quit);
  loop.exec();
}

}  // namespace sharksim::bench
