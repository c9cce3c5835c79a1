// What the window tests share: the data files, a shown main window per test, and helpers to
// look at pictures of it.
#pragma once

#include <gtest/gtest.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QImage>
#include <QSet>
#include <QString>
#include <QTest>
#include <memory>

#include "MainWindow.h"
#include "core/track/QcTable.h"

namespace sharksim::app::window_test {

inline const QString kDataDir = QStringLiteral(SHARKSIM_DATA_DIR);
inline const QString kSample = kDataDir + "/sample_leopard_shark_auv.csv";
inline const QString kSeals = kDataDir + "/bearded_seal_argos_alaska.csv";
inline const QString kMatDir = QStringLiteral(SHARKSIM_TEST_DATA_DIR) + "/mat";

QString outputPath(const QString& name);
std::size_t flaggedFixes(const QcTable& table);
QByteArray readAll(const QString& path);
// The part of a grab of the window that is the 3D view.
QImage viewPart(MainWindow& window, const QImage& grab);
int distinctColours(const QImage& image);
// Turns the event loop until the view has compiled its shaders (rendererReady), 20 s at most.
bool waitForRenderer(MainWindow& window);

class MainWindowTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override { window_.reset(); }

  std::unique_ptr<MainWindow> window_;
};

}  // namespace sharksim::app::window_test
