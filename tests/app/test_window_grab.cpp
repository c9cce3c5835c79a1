// Pictures of the window and of its view: the grab shows the loaded track (also straight after a
// load, and from the command line), screenshots have their asked size.

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkRenderer.h>
#include <QApplication>
#include <QCursor>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QImage>
#include <QItemSelectionModel>
#include <QMimeData>
#include <QMouseEvent>
#include <QProcess>
#include <QSet>
#include <QSettings>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QTemporaryDir>
#include <QToolTip>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <optional>
#include "PlaybackView.h"

#include <QTest>
#include <QtCharts/QChartView>

#include "KinematicsPlots.h"
#include "MainWindow.h"
#include "PlaybackBar.h"
#include "QcTableModel.h"
#include "WindowTestSupport.h"
#include "core/sim/TrackLoader.h"
#include "core/track/QcFlags.h"
#include "render/FlagStyle.h"
#include "render/PlaybackScene.h"
#include "render/SharkActor.h"
#include "render/TrackScene.h"

namespace sharksim::app {
namespace {

using namespace window_test;

TEST_F(MainWindowTest, TheGrabbedWindowShowsTheTrackAndItsFlags) {
  ASSERT_TRUE(window_->openFile(kSample));
  QApplication::processEvents();
  const QString path = outputPath("window_grab.png");
  ASSERT_TRUE(window_->grabWindow().save(path, "PNG"));
  const QImage image = QImage(path).convertToFormat(QImage::Format_RGB32);
  ASSERT_FALSE(image.isNull());
  EXPECT_EQ(image.size(), window_->size() * window_->devicePixelRatioF());
  QSet<QRgb> colours;
  int speed_pixels = 0;
  const auto& speed = render::flagFamilyStyle(render::FlagFamily::Speed).colour;
  for (int y = 0; y < image.height(); ++y) {
    const auto* line = reinterpret_cast<const QRgb*>(image.constScanLine(y));
    for (int x = 0; x < image.width(); ++x) {
      colours.insert(line[x]);
      speed_pixels += std::abs(qRed(line[x]) - speed[0]) <= 6 &&
                      std::abs(qGreen(line[x]) - speed[1]) <= 6 &&
                      std::abs(qBlue(line[x]) - speed[2]) <= 6;
    }
  }
  EXPECT_GT(colours.size(), 1000);
  EXPECT_GE(speed_pixels, 20) << "the 3D view's speed outliers are missing from the grab";
}

TEST_F(MainWindowTest, ScreenshotsHaveTheRequestedSize) {
  EXPECT_FALSE(window_->saveScreenshot(outputPath("nothing.png")));  // nothing loaded yet
  ASSERT_TRUE(window_->openFile(kSample));
  const QString path = outputPath("screenshot_800x500.png");
  ASSERT_TRUE(window_->saveScreenshot(path, QSize(800, 500))) << window_->lastError().toStdString();
  EXPECT_EQ(QImage(path).size(), QSize(800, 500));
  EXPECT_FALSE(window_->saveScreenshot("/no/such/dir/view.png", QSize(800, 500)));
  EXPECT_TRUE(window_->lastError().contains("/no/such/dir/view.png"));
}

// sharksim FILE --screenshot showed the "open a file" placeholder in some runs: it grabbed the
// window right after the load, before Qt had repainted the view. A grab straight after a load,
// with no event processed in between, must show the loaded track.
TEST_F(MainWindowTest, AGrabRightAfterALoadShowsTheTrackNotThePlaceholder) {
  ASSERT_TRUE(waitForRenderer(*window_));
  QTest::qWait(200);  // every repaint of the placeholder is done
  const QImage placeholder = viewPart(*window_, window_->grabWindow());
  const int placeholder_colours = distinctColours(placeholder);
  for (const char* name : {"scipy_struct_v5.mat", "scipy_matrix_v5.mat"}) {
    ASSERT_TRUE(window_->openFile(kMatDir + "/" + name)) << window_->lastError().toStdString();
    const QImage view = viewPart(*window_, window_->grabWindow());
    ASSERT_EQ(view.size(), placeholder.size());
    int differing = 0;
    for (int y = 0; y < view.height(); ++y) {
      for (int x = 0; x < view.width(); ++x)
        differing += view.pixel(x, y) != placeholder.pixel(x, y);
    }
    view.save(outputPath(QString("grab_after_load_%1.png").arg(name)));
    // The track, the shark, the grid and the HUD: at least 2 % of the view, and many colours
    // (the placeholder is a gradient and a line of text).
    EXPECT_GT(differing, view.width() * view.height() / 50)
        << name << ": the grab is the placeholder";
    EXPECT_GT(distinctColours(view), 3 * placeholder_colours / 2) << name;
  }
}

// The command line's screenshot, run as users run it and several times over (the race showed
// in 2 of 10 runs): in every picture the 3D view shows the track, not the placeholder.
TEST_F(MainWindowTest, CommandLineScreenshotsOfAMatFileShowTheTrack) {
  // The same window at the same size lays the view out where the program's does.
  window_->resize(1024, 700);
  QApplication::processEvents();
  ASSERT_TRUE(waitForRenderer(*window_));
  const int placeholder_colours = distinctColours(viewPart(*window_, window_->grabWindow()));
  QTemporaryDir dir;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.insert("XDG_CONFIG_HOME", dir.path());  // the program's settings, not the user's
  for (int run = 0; run < 6; ++run) {
    const QString png = dir.filePath(QString("shot%1.png").arg(run));
    QProcess app;
    app.setProcessEnvironment(env);
    app.start(SHARKSIM_APP,
              {kMatDir + "/scipy_matrix_v5.mat", "--screenshot", png, "--window-size", "1024x700"});
    ASSERT_TRUE(app.waitForFinished(90000)) << "run " << run;
    ASSERT_EQ(app.exitCode(), 0) << app.readAllStandardError().toStdString();
    const QImage shot = QImage(png);
    ASSERT_EQ(shot.size(), window_->size() * window_->devicePixelRatioF()) << "run " << run;
    const int colours = distinctColours(viewPart(*window_, shot));
    EXPECT_GT(colours, 3 * placeholder_colours / 2) << "run " << run << ": the placeholder";
    std::printf("run %d: %d colours in the view (placeholder %d)\n", run, colours,
                placeholder_colours);
  }
}
}  // namespace
}  // namespace sharksim::app

namespace sharksim::app {
namespace {

using namespace window_test;

// Real data in the window: the seal file opens in the map view (its fixes are hundreds of
// body lengths apart), and the animal is in the 3D view's grab where the scene put it.
TEST_F(MainWindowTest, TheSealFileShowsTheAnimalInTheView) {
  ASSERT_TRUE(window_->openFile(kSeals, "EB2011_3001"));
  QApplication::processEvents();
  render::PlaybackScene* scene = window_->scene();
  ASSERT_NE(scene, nullptr);
  EXPECT_EQ(scene->cameraRig().mode(), render::CameraMode::Top);
  EXPECT_GT(scene->animalDisplayScale(), 1.0);  // drawn as a symbol at this scale
  const auto at = scene->animalOnScreen();
  ASSERT_TRUE(at.has_value());
  // The embedded window draws when Qt asks it to: render, then let the event loop run.
  const auto redraw = [&] {
    window_->trackView()->renderWindow()->Render();
    QTest::qWait(200);
  };
  redraw();
  const QImage with = window_->grabWindow().convertToFormat(QImage::Format_RGB32);
  vtkActor* shark = scene->shark()->actor();
  shark->SetVisibility(false);
  redraw();
  const QImage without = window_->grabWindow().convertToFormat(QImage::Format_RGB32);
  shark->SetVisibility(true);
  ASSERT_EQ(with.size(), without.size());
  int changed = 0;
  double sx = 0.0, sy = 0.0;
  for (int y = 0; y < with.height(); ++y) {
    for (int x = 0; x < with.width(); ++x) {
      if (with.pixel(x, y) == without.pixel(x, y)) continue;
      ++changed;
      sx += x;
      sy += y;
    }
  }
  ASSERT_GT(changed, 30) << "the animal is not in the view";
  // Where the scene says it drew the root: window pixels, y down, from the view's corner.
  const double ratio = window_->devicePixelRatioF();
  const QWidget* view = window_->findChild<QWidget*>("trackView");
  ASSERT_NE(view, nullptr);
  const QPoint corner = view->mapTo(window_.get(), QPoint(0, 0)) * ratio;
  const double expect_x = corner.x() + (*at)[0];
  const double expect_y = corner.y() + view->height() * ratio - (*at)[1];
  EXPECT_LT(std::hypot(sx / changed - expect_x, sy / changed - expect_y),
            std::max(15.0, 1.5 * std::sqrt(double(changed))));
}

}  // namespace
}  // namespace sharksim::app
