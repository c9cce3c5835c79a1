// Geometry far from the track's origin: a 1 m shark 5,000 km from the first fix is drawn as at
// the origin. Float32 alone would place vertices there to half a metre.
#include <gtest/gtest.h>

#include <cstdlib>

#include "RenderTestSupport.h"
#include "render/OffscreenView.h"
#include "render/PlaybackScene.h"

namespace sharksim::render {
namespace {

std::vector<std::uint8_t> renderAt(const QcTable& table, CameraMode mode, double t_s) {
  SimulationOptions model;
  model.mesh_vertices = 4000;
  Simulation sim(table, model);
  OffscreenView view(640, 360);
  PlaybackScene scene;
  PlaybackOptions options;
  options.camera = mode;
  options.show_legend = false;
  options.show_hud = false;
  scene.build(sim, table, view.renderer(), options);
  scene.setTime(t_s);
  view.render();
  std::vector<std::uint8_t> rgb;
  view.readRgb(rgb);
  return rgb;
}

QcTable shifted(QcTable table, double dx_m, double dy_m) {
  for (Fix& fix : table.fixes) {
    fix.x_m += dx_m;
    fix.y_m += dy_m;
  }
  return table;
}

// Share of pixels where any channel differs by more than `levels`.
double differingShare(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b,
                      int levels) {
  std::size_t differ = 0;
  for (std::size_t i = 0; i + 2 < a.size(); i += 3) {
    for (int c = 0; c < 3; ++c) {
      if (std::abs(int(a[i + c]) - int(b[i + c])) > levels) {
        ++differ;
        break;
      }
    }
  }
  return double(differ) / double(a.size() / 3);
}

TEST(FarFromOrigin, CloseViewsLookTheSame5000KmAway) {
  if (!test::haveDisplay()) return;
  const QcTable table = test::loadDataTable("sample_leopard_shark_auv.csv");
  const QcTable far = shifted(table, 4.0e6, 3.0e6);  // 5,000 km from the origin
  for (CameraMode mode : {CameraMode::Follow, CameraMode::Orbit, CameraMode::Top}) {
    for (double t_s : {300.0, 1234.5}) {
      const auto here = renderAt(table, mode, t_s);
      const auto there = renderAt(far, mode, t_s);
      ASSERT_EQ(here.size(), there.size());
      // A few edge pixels may round differently; a shifted path or shark moves hundreds.
      EXPECT_LT(differingShare(here, there, 40), 0.002)
          << cameraModeName(mode) << " at " << t_s << " s";
    }
  }
}

}  // namespace
}  // namespace sharksim::render
