// The playback HUD: scale from the camera, north on screen, the texts, and the drawn pixels.
#include <gtest/gtest.h>

#include <cmath>

#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkWindowToImageFilter.h>

#include "RenderTestSupport.h"
#include "render/CameraRig.h"
#include "render/Hud.h"
#include "render/TrackScene.h"

namespace sharksim::render {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Looking straight down at the origin from 100 m, screen up along compass bearing `up_deg`.
void lookDown(vtkCamera* camera, double up_deg) {
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(0.0, 0.0, 100.0);
  camera->SetViewUp(std::sin(up_deg * kPi / 180.0), std::cos(up_deg * kPi / 180.0), 0.0);
}

TEST(HudScaleBar, MetresPerPixelAtTheFocalPoint) {
  vtkNew<vtkCamera> camera;
  lookDown(camera, 0.0);
  camera->SetViewAngle(30.0);
  // 2 * 100 m * tan(15 deg) / 600 px = 53.5898 m / 600 px.
  EXPECT_NEAR(metresPerPixel(camera, 600), 0.0893164, 1e-7);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(240.0);  // half the view height: 480 m over 480 px
  EXPECT_DOUBLE_EQ(metresPerPixel(camera, 480), 1.0);
  EXPECT_EQ(metresPerPixel(camera, 0), 0.0);
}

TEST(HudScaleBar, LongestOneTwoFiveLengthThatFits) {
  // 160 px at 0.0893 m/px is 14.3 m: 10 m, 112 px.
  EXPECT_DOUBLE_EQ(chooseScaleBar_m(0.0893164, 160.0), 10.0);
  EXPECT_DOUBLE_EQ(chooseScaleBar_m(1.0, 160.0), 100.0);    // 100 px
  EXPECT_DOUBLE_EQ(chooseScaleBar_m(0.625, 160.0), 100.0);  // exactly 160 px fits
  EXPECT_DOUBLE_EQ(chooseScaleBar_m(2.5, 160.0), 200.0);    // 400 m fit: 200 m, 80 px
  EXPECT_DOUBLE_EQ(chooseScaleBar_m(3.2, 160.0), 500.0);    // 512 m fit: 500 m
  EXPECT_DOUBLE_EQ(chooseScaleBar_m(30.0, 160.0), 2000.0);  // 4.8 km fit: 2 km, 67 px
  EXPECT_DOUBLE_EQ(chooseScaleBar_m(0.004, 160.0), 0.5);    // 0.64 m fit
  EXPECT_EQ(chooseScaleBar_m(0.0, 160.0), 0.0);
  for (double mpp = 1e-3; mpp < 1e4; mpp *= 1.07) {
    const double px = chooseScaleBar_m(mpp, 160.0) / mpp;
    EXPECT_LE(px, 160.0 * (1 + 1e-9)) << mpp;
    EXPECT_GT(px, 64.0 * (1 - 1e-9)) << mpp;
  }
}

TEST(HudNorthArrow, TopDownViewsRotatedByKnownAzimuths) {
  vtkNew<vtkCamera> camera;
  for (double up_deg : {0.0, 90.0, -45.0, 135.0}) {
    lookDown(camera, up_deg);
    const NorthOnScreen north = northOnScreen(camera);
    EXPECT_NEAR(north.angle_deg, up_deg, 1e-9);
    EXPECT_NEAR(north.visible, 1.0, 1e-12);
  }
  // Looking north and 60 degrees down: north is straight up the screen, foreshortened.
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(0.0, -50.0, 50.0 * std::sqrt(3.0));
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->OrthogonalizeViewUp();
  EXPECT_NEAR(northOnScreen(camera).angle_deg, 0.0, 1e-9);
  EXPECT_NEAR(northOnScreen(camera).visible, std::sqrt(3.0) / 2.0, 1e-9);  // sin 60 deg
}

TEST(HudNorthArrow, GreyedWhenNorthPointsAlongTheView) {
  vtkNew<vtkRenderer> renderer;  // no window: the arrow needs the camera only
  Hud hud;
  hud.build(renderer);
  vtkCamera* camera = renderer->GetActiveCamera();
  lookDown(camera, 90.0);
  hud.update(renderer, {});
  EXPECT_NEAR(hud.northAngle_deg(), 90.0, 1e-9);
  EXPECT_TRUE(hud.northReliable());
  camera->SetPosition(0.0, -100.0, 5.0);  // level with the water, looking north
  camera->SetViewUp(0.0, 0.0, 1.0);
  hud.update(renderer, {});
  EXPECT_FALSE(hud.northReliable());
  EXPECT_EQ(hud.scaleBarLength_m(), 0.0);  // no viewport size yet: nothing to measure
}

TEST(HudText, SpeedInMetresAndBodyLengths) {
  EXPECT_EQ(formatSpeedReadout(0.62, 1.0, 0.9), "0.62 m/s  (0.62 L/s)  tail beat 0.9 Hz");
  EXPECT_EQ(formatSpeedReadout(1.24, 2.0, 1.25), "1.24 m/s  (0.62 L/s)  tail beat 1.2 Hz");
  EXPECT_EQ(formatSpeedReadout(0.5, 0.0, 0.8), "0.50 m/s  tail beat 0.8 Hz");
  // Played too fast for the screen: the true frequency, and a note that the tail is slowed.
  EXPECT_EQ(formatSpeedReadout(0.62, 1.0, 1.04, true),
            "0.62 m/s  (0.62 L/s)  tail beat 1.0 Hz (shown slowed)");
}

// The window's pixels as written to a PNG, so that they can be looked at afterwards.
test::RgbImage capture(vtkRenderWindow* window, const std::string& name) {
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  const std::string path = test::renderOutputPath(name);
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(grab->GetOutputPort());
  writer->SetFileName(path.c_str());
  writer->Write();
  return test::readPng(path);
}

Rgb8 at(const test::RgbImage& image, int x, int y) {
  return image.pixels[static_cast<std::size_t>(y) * image.width + x];
}

bool dark(const Rgb8& p) {
  return int(p[0]) + p[1] + p[2] < 330;
}

// Dark pixels in a square of half-size `r` around (x, y), origin bottom-left.
int darkAround(const test::RgbImage& image, int x, int y, int r) {
  int n = 0;
  for (int j = y - r; j <= y + r; ++j) {
    for (int i = x - r; i <= x + r; ++i) n += dark(at(image, i, j));
  }
  return n;
}

TEST(HudRender, BarArrowAndWarningAreDrawnWhereExpected) {
  if (!test::haveDisplay()) return;
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(640, 480);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.6, 0.7, 0.8);
  window->AddRenderer(renderer);
  vtkCamera* camera = renderer->GetActiveCamera();
  lookDown(camera, 0.0);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(240.0);  // 1 m per pixel

  Hud hud;
  HudOptions options;
  options.title = "HUD test";
  hud.build(renderer, options);
  HudReadout readout;
  readout.time_kind = TimeKind::UtcDateTime;
  readout.start_time_s = 1371205900.0;
  readout.t_s = 25.0;
  readout.speed_m_s = 0.62;
  readout.body_length_m = 1.0;
  readout.tail_beat_hz = 0.9;
  hud.update(renderer, readout);
  EXPECT_DOUBLE_EQ(hud.scaleBarLength_m(), 100.0);
  EXPECT_DOUBLE_EQ(hud.scaleBarLength_px(), 100.0);
  const Rgb8 ink{35, 38, 45}, red{200, 30, 30};
  const test::RgbImage plain = capture(window, "hud_north_up.png");

  // The bar spans x 16..116 px, y 16..22 px; its outline 2 px beyond.
  const int y_mid = 19;
  int first = -1, last = -1;
  for (int x = 0; x < 320; ++x) {
    const Rgb8 p = at(plain, x, y_mid);
    if (std::abs(int(p[0]) - ink[0]) <= 6 && std::abs(int(p[2]) - ink[2]) <= 6) {
      if (first < 0) first = x;
      last = x;
    }
  }
  EXPECT_EQ(first, 16);
  EXPECT_EQ(last, 115);
  EXPECT_FALSE(dark(at(plain, 10, y_mid)));
  EXPECT_FALSE(dark(at(plain, 122, y_mid)));
  EXPECT_EQ(plain.countNear(red, 6), 0u);
  // The arrow's centre is 44 px from the top-right corner, the "N" 28 px beyond, up the screen.
  const int cx = 640 - 44, cy = 480 - 44;
  EXPECT_GT(darkAround(plain, cx, cy + 28, 6), 5);
  EXPECT_EQ(darkAround(plain, cx - 28, cy, 6), 0);

  // Screen up pointing east: north is to the left; ten times farther: a 1 km bar.
  lookDown(camera, 90.0);
  camera->SetParallelScale(2400.0);
  readout.illegal = true;
  hud.update(renderer, readout);
  EXPECT_DOUBLE_EQ(hud.scaleBarLength_m(), 1000.0);
  EXPECT_NEAR(hud.northAngle_deg(), 90.0, 1e-9);
  const test::RgbImage turned = capture(window, "hud_east_up_illegal.png");
  EXPECT_GT(darkAround(turned, cx - 28, cy, 6), 5);
  EXPECT_EQ(darkAround(turned, cx, cy + 28, 6), 0);
  EXPECT_GT(turned.countNear(red, 6), 1000u);  // the tag is about 130 x 20 px

  hud.clear();
  EXPECT_EQ(renderer->GetViewProps()->GetNumberOfItems(), 0);
}

TEST(HudRender, OverTheSampleTrackWithTheRigsViews) {
  if (!test::haveDisplay()) return;
  const QcTable table = test::loadDataTable("sample_leopard_shark_auv.csv");
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(800, 500);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  TrackScene scene;
  SceneOptions no_title;
  no_title.show_title = false;
  scene.build(table, renderer, "", no_title);
  Hud hud;
  HudOptions options;
  options.title = "sample_leopard_shark_auv.csv";
  options.scale_bar_y_px = 80.0;  // above the time bar
  options.north_y_px = -240.0;    // below the legend
  hud.build(renderer, options);

  const Fix& fix = table.fixes[300];
  CameraTarget target;
  target.root = {fix.x_m, fix.y_m, fix.z_m};
  target.heading_deg = 30.0;
  target.body_length_m = 1.5;
  TrackBounds bounds;
  std::copy(scene.metrics().bounds, scene.metrics().bounds + 6, bounds.begin());
  HudReadout readout;
  readout.time_kind = table.time_kind;
  readout.start_time_s = table.summary.start_time_s;
  readout.t_s = table.t_s(300);
  readout.speed_m_s = 0.62;
  readout.body_length_m = 1.5;
  readout.tail_beat_hz = 0.9;

  CameraRig rig;
  for (CameraMode mode : {CameraMode::Overview, CameraMode::Top, CameraMode::Follow}) {
    rig.setMode(mode, renderer->GetActiveCamera());
    for (int frame = 0; frame < 40; ++frame) rig.update(renderer, target, bounds, 1.0 / 60.0);
    hud.update(renderer, readout);
    const std::string name = mode == CameraMode::Overview ? "overview"
                             : mode == CameraMode::Top    ? "top"
                                                          : "follow";
    const test::RgbImage image = capture(window, "hud_sample_" + name + ".png");
    EXPECT_GT(image.distinctColours(), 200u) << name;
    EXPECT_GT(hud.scaleBarLength_px(), 64.0) << name;
    EXPECT_LE(hud.scaleBarLength_px(), 160.0) << name;
  }
  // Top view: 30 body lengths over the view's 500 px height.
  rig.setMode(CameraMode::Top, renderer->GetActiveCamera());
  for (int frame = 0; frame < 40; ++frame) rig.update(renderer, target, bounds, 1.0 / 60.0);
  hud.update(renderer, readout);
  EXPECT_NEAR(metresPerPixel(renderer->GetActiveCamera(), 500), 45.0 / 500.0, 1e-9);
  EXPECT_DOUBLE_EQ(hud.scaleBarLength_m(), 10.0);  // 160 px = 14.4 m
  EXPECT_NEAR(hud.northAngle_deg(), 0.0, 1e-9);
}

}  // namespace
}  // namespace sharksim::render
