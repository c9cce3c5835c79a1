// The mouse on the 3D view (PlaybackView): a drag turns the orbit camera round the shark, a drag
// in a view that follows the animal hands the camera to the user (free), the wheel comes closer
// to the animal in the views centred on it and zooms the map on the pointer in the others.
#include <QActionGroup>
#include <QApplication>
#include <QMouseEvent>
#include <QWheelEvent>

#include "PlaybackBar.h"
#include "PlaybackView.h"
#include "WindowTestSupport.h"
#include "render/CameraRig.h"
#include "render/PlaybackScene.h"

namespace sharksim::app::window_test {
namespace {

class CameraInputTest : public MainWindowTest {
 protected:
  void SetUp() override {
    MainWindowTest::SetUp();
    ASSERT_TRUE(window_->openFile(kSample)) << window_->lastError().toStdString();
    if (window_->playbackBar()->clock().playing()) window_->playbackBar()->togglePlay();
    view_ = window_->trackView();
  }

  void chooseCamera(const QString& name) {
    for (QAction* action : window_->findChild<QActionGroup*>("cameraGroup")->actions())
      if (action->data() == name) action->trigger();
    ASSERT_EQ(window_->settings().camera, name);
  }
  QString checkedCamera() const {
    QAction* checked = window_->findChild<QActionGroup*>("cameraGroup")->checkedAction();
    return checked ? checked->data().toString() : QString();
  }
  void mouse(QEvent::Type type, QPoint at, Qt::MouseButtons buttons) {
    QMouseEvent event(type, at, view_->mapToGlobal(at), Qt::LeftButton, buttons, Qt::NoModifier);
    QApplication::sendEvent(view_->embeddedOpenGLWindow(), &event);
  }
  void drag(QPoint from, QPoint to) {
    mouse(QEvent::MouseButtonPress, from, Qt::LeftButton);
    mouse(QEvent::MouseMove, to, Qt::LeftButton);
    mouse(QEvent::MouseButtonRelease, to, Qt::NoButton);
  }
  void wheel(QPoint at, int notches) {
    QWheelEvent event(at, view_->mapToGlobal(at), QPoint(), QPoint(0, 120 * notches), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(view_->embeddedOpenGLWindow(), &event);
  }
  const render::CameraView& cameraView() { return window_->scene()->cameraRig().view(); }

  PlaybackView* view_ = nullptr;
};

TEST_F(CameraInputTest, ADragTurnsTheOrbitCameraRoundTheShark) {
  chooseCamera("orbit");
  const double azimuth_deg = cameraView().orbit_azimuth_deg;
  const double elevation_deg = cameraView().orbit_elevation_deg;
  drag(QPoint(200, 200), QPoint(250, 190));  // 0.4 degrees a pixel
  EXPECT_NEAR(cameraView().orbit_azimuth_deg - azimuth_deg, 0.4 * 50, 1e-9);
  EXPECT_NEAR(cameraView().orbit_elevation_deg - elevation_deg, 0.4 * -10, 1e-9);
  EXPECT_EQ(window_->scene()->cameraMode(), render::CameraMode::Orbit);  // not handed over
  EXPECT_EQ(checkedCamera(), "orbit");
}

TEST_F(CameraInputTest, ADragInTheFollowViewHandsTheCameraToTheUser) {
  chooseCamera("follow");
  drag(QPoint(200, 200), QPoint(260, 200));
  EXPECT_EQ(window_->scene()->cameraMode(), render::CameraMode::Free);
  EXPECT_EQ(window_->settings().camera, "free");
  EXPECT_EQ(checkedCamera(), "free");
}

TEST_F(CameraInputTest, TheWheelComesCloserToTheAnimalInTheViewsCentredOnIt) {
  chooseCamera("follow");
  const double follow_scale = cameraView().follow_scale;
  wheel(QPoint(100, 100), 2);  // 1.15 a notch
  EXPECT_NEAR(follow_scale / cameraView().follow_scale, 1.15 * 1.15, 1e-9);
  EXPECT_EQ(window_->scene()->cameraMode(), render::CameraMode::Follow);
  chooseCamera("orbit");
  const double distance_bl = cameraView().orbit_distance_bl;
  wheel(QPoint(100, 100), -1);
  EXPECT_NEAR(cameraView().orbit_distance_bl / distance_bl, 1.15, 1e-9);
  EXPECT_EQ(checkedCamera(), "orbit");
}

TEST_F(CameraInputTest, TheWheelOnTheOverviewZoomsTheMapAsTheUsersCamera) {
  chooseCamera("overview");
  wheel(QPoint(view_->width() / 2, view_->height() / 2), 1);
  EXPECT_EQ(window_->scene()->cameraMode(), render::CameraMode::Free);
  EXPECT_EQ(checkedCamera(), "free");
}

}  // namespace
}  // namespace sharksim::app::window_test
