// The graticule of lon/lat tracks: round steps for the view, labels as maps write them, lines
// across the antimeridian and round a pole, and the seal's whole-track view labelled with the
// parallels it spans.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "RenderTestSupport.h"
#include "render/Graticule.h"
#include "render/OffscreenView.h"
#include "render/PlaybackScene.h"

namespace sharksim::render {
namespace {

bool contains(const std::vector<std::string>& labels, const std::string& label) {
  return std::find(labels.begin(), labels.end(), label) != labels.end();
}

GeoFrame azimuthalAbout(double lat_deg, double lon_deg) {
  GeoFrame frame;
  frame.projection = GeoProjection::AzimuthalEquidistant;
  frame.origin = frame.centre = GeoOrigin{lat_deg, lon_deg};
  return frame;
}

TEST(Graticule, StepsAreRoundAnglesAboutAHundredPixelsApart) {
  // 1 km per pixel: 110 km, the length of a degree of latitude.
  EXPECT_DOUBLE_EQ(chooseGraticuleStep_deg(1000.0), 1.0);
  EXPECT_DOUBLE_EQ(chooseGraticuleStep_deg(2000.0), 2.0);
  EXPECT_DOUBLE_EQ(chooseGraticuleStep_deg(100.0), 5.0 / 60.0);  // 11 km: 5'
  EXPECT_DOUBLE_EQ(chooseGraticuleStep_deg(1.0), 5.0 / 3600.0);  // 110 m, 3.6": 5"
  EXPECT_DOUBLE_EQ(chooseGraticuleStep_deg(1e6), 30.0);          // never coarser than 30°
  EXPECT_EQ(chooseGraticuleStep_deg(0.0), 0.0);
  // From 0.5" to 30°: the nearest round step is within the square root of the ladder's widest
  // ratio (2.5) of 110 px.
  for (double m = 0.3; m < 2e4; m *= 1.3) {
    const double px = chooseGraticuleStep_deg(m) * 111195.0 / m;
    EXPECT_GT(px, 110.0 / 1.6) << m;
    EXPECT_LT(px, 110.0 * 1.6) << m;
  }
}

TEST(Graticule, LabelsReadAsOnMaps) {
  EXPECT_EQ(formatLatitude(60.0, 5.0), "60°N");
  EXPECT_EQ(formatLatitude(-35.0, 5.0), "35°S");
  EXPECT_EQ(formatLatitude(0.0, 5.0), "0°");
  EXPECT_EQ(formatLongitude(-150.0, 10.0), "150°W");
  EXPECT_EQ(formatLongitude(180.0, 10.0), "180°");
  EXPECT_EQ(formatLongitude(190.0, 10.0), "170°W");  // unwrapped longitudes come back round
  EXPECT_EQ(formatLongitude(-167.5, 0.5), "167°30'W");
  EXPECT_EQ(formatLatitude(66.0 + 53.0 / 60.0, 1.0 / 60.0), "66°53'N");
  EXPECT_EQ(formatLatitude(36.0 + 1.0 / 60.0 + 20.0 / 3600.0, 10.0 / 3600.0), "36°01'20\"N");
  EXPECT_EQ(formatGraticuleStep(5.0), "5°");
  EXPECT_EQ(formatGraticuleStep(10.0 / 60.0), "10'");
  EXPECT_EQ(formatGraticuleStep(20.0 / 3600.0), "20\"");
}

TEST(Graticule, PlanCoversTheViewAndCrossesTheAntimeridianAsOneRange) {
  const GeoFrame frame = azimuthalAbout(-20.0, 180.0);
  // 1,000 km either way of the focal point at 5 km per pixel: steps of 5°.
  const GraticulePlan plan = planGraticule(frame, 0.0, 0.0, 5000.0, 1.0e6, -1.0);
  EXPECT_DOUBLE_EQ(plan.step_deg, 5.0);
  EXPECT_EQ(plan.z_m, -1.0);
  // About 9° of latitude either side of 20 S.
  EXPECT_LE(plan.lat0 * plan.step_deg, -29.0);
  EXPECT_GE(plan.lat1 * plan.step_deg, -11.0);
  EXPECT_LE(plan.lat1 - plan.lat0, 10);
  // One continuous run of meridians through 180 (not two ranges at -180 and 180).
  const double west = plan.lon0 * plan.lon_step_deg, east = plan.lon1 * plan.lon_step_deg;
  EXPECT_LT(west, 175.0);
  EXPECT_GT(east, 185.0);
  EXPECT_LT(east - west, 40.0);
}

TEST(Graticule, AViewOfAPoleGetsEveryMeridian) {
  const GeoFrame frame = azimuthalAbout(88.0, -40.0);
  const PlanePoint pole = planeOf(frame, 0.0, 90.0);
  const GraticulePlan plan = planGraticule(frame, pole.x_m, pole.y_m, 2000.0, 6.0e5, 0.0);
  ASSERT_GT(plan.step_deg, 0.0);
  EXPECT_DOUBLE_EQ(plan.lat1 * plan.step_deg, 90.0);
  EXPECT_NEAR((plan.lon1 - plan.lon0 + 1) * plan.lon_step_deg, 360.0, 1e-9);  // 180 drawn once
  EXPECT_LE(plan.lon1 - plan.lon0, 60);
}

TEST(Graticule, TheSealsWholeTrackViewIsLabelledWithItsParallels) {
  if (!test::haveDisplay()) return;
  const QcTable table = test::loadDataTable("bearded_seal_argos_alaska.csv", "EB2011_3000");
  const SimulationOptions sim_options = test::smallShark();
  Simulation sim(table, sim_options);
  OffscreenView view(1280, 720);
  PlaybackScene scene;
  PlaybackOptions options;
  options.camera = CameraMode::Overview;
  scene.build(sim, table, view.renderer(), options);
  scene.setTime(1e6);
  view.render();
  // The seal swam from about 64 N to 72 N, along 165 W.
  EXPECT_GT(scene.graticuleStep_deg(), 0.0);
  const std::vector<std::string> labels = scene.graticuleLabels();
  // Steps of 2°: the parallels it crosses are labelled at the left edge.
  EXPECT_DOUBLE_EQ(scene.graticuleStep_deg(), 2.0);
  for (const char* parallel : {"64°N", "66°N", "68°N"}) {
    EXPECT_TRUE(contains(labels, parallel)) << parallel << ::testing::PrintToString(labels);
  }
  const bool has_meridian = std::any_of(labels.begin(), labels.end(), [](const std::string& l) {
    return !l.empty() && l.back() == 'W';
  });
  EXPECT_TRUE(has_meridian);
  // The HUD says the step instead of a metric grid.
  EXPECT_EQ(scene.gridSpacing_m(), 0.0);
  // A local-metre track has no graticule in the same view.
  const QcTable sample = test::loadDataTable("sample_leopard_shark_auv.csv");
  Simulation sample_sim(sample, sim_options);
  OffscreenView sample_view(1280, 720);
  PlaybackScene sample_scene;
  sample_scene.build(sample_sim, sample, sample_view.renderer(), options);
  sample_scene.setTime(100.0);
  sample_view.render();
  EXPECT_EQ(sample_scene.graticuleStep_deg(), 0.0);
  EXPECT_GT(sample_scene.gridSpacing_m(), 0.0);
}

}  // namespace
}  // namespace sharksim::render
