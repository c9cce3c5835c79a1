// The window tests' main: a real QApplication on the X display (Xvfb), settings in a
// throw-away folder; and the helpers of WindowTestSupport.h.
#include <gtest/gtest.h>

#include <QApplication>
#include <QDir>
#include <QSettings>
#include <QTemporaryDir>
#include <cstdlib>
#include <iostream>
#include <memory>
#include "PlaybackView.h"

#include "GlSetup.h"
#include "WindowTestSupport.h"
#include "render/RenderDisplay.h"

namespace sharksim::app::window_test {

QString outputPath(const QString& name) {
  QDir().mkpath(SHARKSIM_APP_TEST_OUTPUT_DIR);
  return QString(SHARKSIM_APP_TEST_OUTPUT_DIR) + "/" + name;
}

std::size_t flaggedFixes(const QcTable& table) {
  std::size_t n = 0;
  for (const Fix& fix : table.fixes) n += fix.flags != 0;
  return n;
}

QByteArray readAll(const QString& path) {
  QFile file(path);
  return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

QImage viewPart(MainWindow& window, const QImage& grab) {
  const QWidget* view = window.trackView();
  const double ratio = window.devicePixelRatioF();
  const QRect rect(view->mapTo(&window, QPoint(0, 0)) * ratio, view->size() * ratio);
  return grab.copy(rect).convertToFormat(QImage::Format_RGB32);
}

int distinctColours(const QImage& image) {
  QSet<QRgb> colours;
  for (int y = 0; y < image.height(); ++y) {
    const auto* line = reinterpret_cast<const QRgb*>(image.constScanLine(y));
    for (int x = 0; x < image.width(); ++x) colours.insert(line[x]);
  }
  return colours.size();
}

bool waitForRenderer(MainWindow& window) {
  QElapsedTimer waited;
  waited.start();
  while (!window.rendererIsReady() && waited.elapsed() < 20000) QTest::qWait(20);
  return window.rendererIsReady();
}

void MainWindowTest::SetUp() {
  if (qApp == nullptr) {
    FAIL() << "no X display (DISPLAY is not set, or its server does not answer): run as "
              "xvfb-run -a -s \"-screen 0 1920x1080x24\" ctest";
  }
  window_ = std::make_unique<MainWindow>();
  window_->setDialogsEnabled(false);
  window_->resize(1280, 800);
  window_->show();
  QApplication::processEvents();
}

}  // namespace sharksim::app::window_test

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  std::unique_ptr<QApplication> app;
  std::unique_ptr<QTemporaryDir> settings;
  const char* display = std::getenv("DISPLAY");
  bool connected = false;
  if (display != nullptr && *display != '\0') {
    try {
      sharksim::render::requireRenderDisplay();  // held, so Qt never meets a resetting server
      connected = true;
    } catch (const std::exception& error) {
      std::cerr << error.what() << "\n";  // every test then fails: no QApplication
    }
  }
  if (connected) {
    sharksim::app::setUpOpenGl();
    app = std::make_unique<QApplication>(argc, argv);
    // Settings (the recent-files list) go to a throw-away folder, never the user's.
    settings = std::make_unique<QTemporaryDir>();
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settings->path());
    QApplication::setOrganizationName("SharkSimTests");
    QApplication::setApplicationName("sharksim_app_tests");
  }
  return RUN_ALL_TESTS();
}
