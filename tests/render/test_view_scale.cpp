// The view at every scale: the glyph factor, the whole-track framing without outliers, the scale
// bar and grid after a zoom, the overlay scale of an output size, the defaults of a track.
#include <gtest/gtest.h>

#include <cmath>

#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkRenderer.h>

#include "RenderTestSupport.h"
#include "render/CloseUp.h"
#include "render/Hud.h"
#include "render/OffscreenView.h"
#include "render/Overlay2D.h"
#include "render/PlaybackScene.h"
#include "render/SharkActor.h"
#include "render/TrackScene.h"
#include "render/ViewDefaults.h"
#include "render/ViewGrid.h"

namespace sharksim::render {
namespace {

TEST(GlyphFactor, OneWhenLargeEnoughElseTheNextOneTwoFive) {
  EXPECT_EQ(glyphFactor(40.0, 32.0), 1.0);
  EXPECT_EQ(glyphFactor(32.0, 32.0), 1.0);
  EXPECT_EQ(glyphFactor(31.0, 32.0), 2.0);        // never a factor under 2: 1.03 would read as 1
  EXPECT_EQ(glyphFactor(10.0, 32.0), 5.0);        // 3.2 -> 5
  EXPECT_EQ(glyphFactor(6.0, 32.0), 10.0);        // 5.3 -> 10
  EXPECT_EQ(glyphFactor(0.05, 32.0), 1000.0);     // 640 -> 1000
  EXPECT_EQ(glyphFactor(0.0016, 32.0), 20000.0);  // 20000 exactly
  EXPECT_EQ(glyphFactor(0.0, 32.0), 1.0);         // nothing to enlarge
  EXPECT_EQ(glyphFactor(NAN, 32.0), 1.0);
  for (double px = 1e-6; px < 100.0; px *= 1.37) {
    const double f = glyphFactor(px, 32.0);
    EXPECT_GE(px * f, std::min(32.0, px) - 1e-9) << px;        // at least the minimum
    EXPECT_LE(px * f, std::max(32.0 * 2.5, px) + 1e-9) << px;  // at most one step beyond
  }
  EXPECT_EQ(formatGlyphNote(1.0), "");
  EXPECT_EQ(formatGlyphNote(2000.0), "shark drawn \u00d72000");
  EXPECT_EQ(formatScaleNotes(2000.0, 500.0), "grid 2 km    shark drawn \u00d7500");
  EXPECT_EQ(formatScaleNotes(0.0, 1.0), "");
}

TEST(OverlayScale, ReadableSmallAndNotTinyLarge) {
  EXPECT_DOUBLE_EQ(overlayScale(1280, 720), 1.0);
  EXPECT_DOUBLE_EQ(overlayScale(1034, 588), 1.0);  // the window's view
  EXPECT_DOUBLE_EQ(overlayScale(640, 360), 0.75);
  EXPECT_DOUBLE_EQ(overlayScale(320, 180), 0.7);
  EXPECT_DOUBLE_EQ(overlayScale(1920, 1080), 1.5);
  EXPECT_DOUBLE_EQ(overlayScale(3840, 2160), 3.0);
  EXPECT_TRUE(compactOverlay(640, 360));
  EXPECT_FALSE(compactOverlay(1280, 720));
  EXPECT_EQ(scaledFontPx(13, 3.0), 39);
  EXPECT_EQ(scaledFontPx(13, 0.5), 8);  // never under 8 px
}

TEST(ViewDefaults, FarApartFixesOpenInTheMapViewTenStepsWide) {
  const QcTable seal = test::loadDataTable("bearded_seal_argos_alaska.csv", "EB2011_3000");
  const ViewDefaults argos = chooseViewDefaults(seal, 1.0);
  EXPECT_EQ(argos.mode, CameraMode::Top);
  EXPECT_NEAR(argos.view.top_span_bl, 10.0 * seal.summary.median_step_m, 1e-9);
  const QcTable sample = test::loadDataTable("sample_leopard_shark_auv.csv");
  const ViewDefaults auv = chooseViewDefaults(sample, 1.0);
  EXPECT_EQ(auv.mode, CameraMode::Follow);
  EXPECT_EQ(auv.view.top_span_bl, CameraView{}.top_span_bl);
  // The rule is in body lengths: for a 100 m animal the seal's fixes are 9 lengths apart, for
  // a 5 cm one the sample's are 30.
  EXPECT_EQ(chooseViewDefaults(seal, 100.0).mode, CameraMode::Follow);
  EXPECT_EQ(chooseViewDefaults(sample, 0.05).mode, CameraMode::Top);
}

TEST(ViewGridPlan, CellsAboutAHundredPixelsOnRoundMultiples) {
  const std::array<double, 6> track{-5e5, 5e5, -5e5, 5e5, 0.0, 0.0};
  const ViewGridPlan a = planViewGrid(1234.0, -567.0, 10.0, 5000.0, track);
  EXPECT_DOUBLE_EQ(a.spacing_m, 1000.0);  // 110 px x 10 m = 1.1 km -> 1 km
  EXPECT_LE(a.i0 * a.spacing_m, 1234.0 - 5000.0 + a.spacing_m);
  EXPECT_GE(a.i1 * a.spacing_m, 1234.0 + 5000.0 - a.spacing_m);
  // Zoomed out 20 times: coarser cells, the label with them.
  const ViewGridPlan b = planViewGrid(1234.0, -567.0, 200.0, 100000.0, track);
  EXPECT_DOUBLE_EQ(b.spacing_m, 20000.0);
  // Looking to the horizon: at most 40 lines a side (and a couple for rounding).
  const ViewGridPlan c = planViewGrid(0.0, 0.0, 0.01, 4e5, track);
  EXPECT_LE(c.i1 - c.i0, 42);
  EXPECT_LE(c.j1 - c.j0, 42);
  // Never beyond the track and a cell.
  const ViewGridPlan d = planViewGrid(0.0, 0.0, 1000.0, 1e7, track);
  EXPECT_GE(d.i0 * d.spacing_m, -5e5 - 2 * d.spacing_m);
  EXPECT_LE(d.i1 * d.spacing_m, 5e5 + 2 * d.spacing_m);
}

SimulationOptions smallShark() {
  SimulationOptions options;
  options.mesh_vertices = 4000;
  return options;
}

// One fix rejected 300 km from a 2 km track: the whole-track view frames the track, counts the
// outlier on screen, and the track fills the view.
TEST(WholeTrackView, FramesTheUsedFixesAndCountsTheExcludedOutside) {
  if (!test::haveDisplay()) return;
  QcTable table = test::randomWalk(400, 5);
  Fix& outlier = table.fixes[200];
  outlier.x_m += 300000.0;
  table.used[200] = 0;
  table.summary.used -= 1;
  table.summary.median_step_m = 1.5;
  Simulation sim(table, smallShark());
  OffscreenView view(640, 360);
  PlaybackScene scene;
  PlaybackOptions options;
  options.camera = CameraMode::Overview;
  scene.build(sim, table, view.renderer(), options);
  scene.setTime(100.0);
  view.render();
  // The used fixes' box spans at least a third of the view's width or height.
  const auto& b = scene.track().metrics().used_bounds;
  EXPECT_LT(b[1] - b[0], 10000.0);
  vtkRenderer* r = view.renderer();
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (!table.used[i]) continue;
    r->SetWorldPoint(table.fixes[i].x_m, table.fixes[i].y_m, table.fixes[i].z_m, 1.0);
    r->WorldToDisplay();
    double d[3];
    r->GetDisplayPoint(d);
    for (int c = 0; c < 2; ++c) lo[c] = std::min(lo[c], d[c]), hi[c] = std::max(hi[c], d[c]);
  }
  EXPECT_GT(std::max((hi[0] - lo[0]) / 640.0, (hi[1] - lo[1]) / 360.0), 0.33);
  for (int c = 0; c < 2; ++c) {
    EXPECT_GE(lo[c], 0.0);
    EXPECT_LE(hi[c], c == 0 ? 640.0 : 360.0);
  }
  double m[16];
  vtkMatrix4x4::DeepCopy(
      m, r->GetActiveCamera()->GetCompositeProjectionTransformMatrix(640.0 / 360.0, -1.0, 1.0));
  EXPECT_EQ(scene.track().excludedOutside(m), 1u);
}

// Zooming in the free view by any means (the window's wheel, VTK's interactor) changes the
// scale bar and the grid label at the next render.
TEST(WholeTrackView, TheScaleBarAndGridFollowEveryZoom) {
  if (!test::haveDisplay()) return;
  const QcTable table = test::loadDataTable("bearded_seal_argos_alaska.csv", "EB2011_3000");
  Simulation sim(table, smallShark());
  OffscreenView view(640, 360);
  PlaybackScene scene;
  PlaybackOptions options;
  options.camera = CameraMode::Overview;
  scene.build(sim, table, view.renderer(), options);
  scene.setTime(1e6);
  view.render();
  const double bar_before = scene.hud().scaleBarLength_m();
  // A lon/lat track's whole-track view is a map: a graticule instead of the metric grid.
  const double grid_before = scene.graticuleStep_deg();
  EXPECT_GE(grid_before, 1.0);
  EXPECT_EQ(scene.gridSpacing_m(), 0.0);
  EXPECT_GE(bar_before, 100000.0);  // a 1,500 km track: the bar is in hundreds of km
  // The window's wheel: 16 notches towards the middle of the view.
  scene.zoomAt(320.0, 180.0, std::pow(1.15, 16.0));
  EXPECT_EQ(scene.cameraRig().mode(), CameraMode::Free);
  view.render();  // no setTime: the render itself brings the HUD up to date
  EXPECT_LE(scene.hud().scaleBarLength_m(), bar_before / 5.0);
  EXPECT_LE(scene.graticuleStep_deg(), grid_before / 4.0);  // the free view is a map too
  // VTK's own dolly, as its interactor does.
  const double bar_mid = scene.hud().scaleBarLength_m();
  view.renderer()->GetActiveCamera()->Dolly(20.0);
  view.render();
  EXPECT_LE(scene.hud().scaleBarLength_m(), bar_mid / 5.0);
}

}  // namespace
}  // namespace sharksim::render
