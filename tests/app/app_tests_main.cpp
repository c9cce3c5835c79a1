// main() of the window tests: a QApplication only when there is an X display (Qt and VTK would
// abort without one; the fixture then fails each test with a message saying so).
#include <gtest/gtest.h>

#include <QApplication>
#include <QSettings>
#include <QTemporaryDir>
#include <cstdlib>
#include <memory>

#include "GlSetup.h"

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  std::unique_ptr<QApplication> app;
  std::unique_ptr<QTemporaryDir> settings;
  const char* display = std::getenv("DISPLAY");
  if (display != nullptr && *display != '\0') {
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
