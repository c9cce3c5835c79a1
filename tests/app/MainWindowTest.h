// The window tests' fixture: a real main window under the X display, dialogs off (errors go to
// lastError()), and the bundled files and an output folder.
#pragma once

#include <gtest/gtest.h>

#include <QApplication>
#include <QByteArray>
#include <QDir>
#include <QFile>
#include <QString>
#include <memory>

#include "MainWindow.h"

namespace sharksim::app {

inline const QString kDataDir = QStringLiteral(SHARKSIM_DATA_DIR);
inline const QString kSample = kDataDir + "/sample_leopard_shark_auv.csv";
inline const QString kSeals = kDataDir + "/bearded_seal_argos_alaska.csv";

inline QString outputPath(const QString& name) {
  QDir().mkpath(SHARKSIM_APP_TEST_OUTPUT_DIR);
  return QString(SHARKSIM_APP_TEST_OUTPUT_DIR) + "/" + name;
}

inline QByteArray readAll(const QString& path) {
  QFile file(path);
  return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

class MainWindowTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (qApp == nullptr) {
      FAIL() << "no X display (DISPLAY is not set): run as "
                "xvfb-run -a -s \"-screen 0 1920x1080x24\" ctest";
    }
    window_ = std::make_unique<MainWindow>();
    window_->setDialogsEnabled(false);
    window_->resize(1280, 800);
    window_->show();
    QApplication::processEvents();
  }

  void TearDown() override { window_.reset(); }

  std::unique_ptr<MainWindow> window_;
};

}  // namespace sharksim::app
