// The pieces of the scene that need no display: sizes, grid, flag styles, geometry, camera.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>

#include "RenderTestSupport.h"
#include "core/track/QcFlags.h"
#include "render/FlagStyle.h"
#include "render/GridPlane.h"
#include "render/Overlay2D.h"
#include "render/SceneLegend.h"
#include "render/TimeColours.h"
#include "render/TrackGeometry.h"
#include "render/TrackScene.h"

namespace sharksim::render {
namespace {

using test::loadDataTable;

TEST(GridPlane, SpacingIsOneTwoOrFiveTimesAPowerOfTen) {
  EXPECT_DOUBLE_EQ(chooseGridSpacing_m(100.0, 10), 10.0);
  EXPECT_DOUBLE_EQ(chooseGridSpacing_m(101.0, 10), 20.0);
  EXPECT_DOUBLE_EQ(chooseGridSpacing_m(9.0, 12), 1.0);
  EXPECT_DOUBLE_EQ(chooseGridSpacing_m(25.0, 12), 5.0);
  EXPECT_DOUBLE_EQ(chooseGridSpacing_m(1.2e6, 12), 1e5);
  EXPECT_DOUBLE_EQ(chooseGridSpacing_m(0.3, 12), 0.05);
  EXPECT_DOUBLE_EQ(chooseGridSpacing_m(0.0), 1.0);
  EXPECT_DOUBLE_EQ(chooseGridSpacing_m(std::nan("")), 1.0);
}

TEST(GridPlane, DistancesAreWrittenInMetresOrKilometres) {
  EXPECT_EQ(formatDistance(0.5), "0.5 m");
  EXPECT_EQ(formatDistance(50.0), "50 m");
  EXPECT_EQ(formatDistance(2000.0), "2 km");
  EXPECT_EQ(formatDistance(1e5), "100 km");
}

TEST(GridPlane, CoversTheTrackWithASpareCellAndSitsBelowIt) {
  const double bounds[6] = {-12.0, 388.0, 3.0, 250.0, 0.0, 0.0};
  const GridPlan plan = planGrid(bounds);
  EXPECT_DOUBLE_EQ(plan.spacing_m, 50.0);
  EXPECT_DOUBLE_EQ(plan.x_min_m, -100.0);
  EXPECT_DOUBLE_EQ(plan.x_max_m, 450.0);
  EXPECT_DOUBLE_EQ(plan.y_min_m, -50.0);
  EXPECT_DOUBLE_EQ(plan.y_max_m, 300.0);
  EXPECT_LT(plan.z_m, 0.0);
}

TEST(FlagStyle, AFixIsMarkedByTheReasonItIsExcluded) {
  EXPECT_EQ(glyphFamily(kSpeed | kGapBefore), FlagFamily::Speed);
  EXPECT_EQ(glyphFamily(kGapBefore), FlagFamily::GapBefore);
  EXPECT_EQ(glyphFamily(kDuplicateTime | kTimeReversal), FlagFamily::Duplicate);
  EXPECT_EQ(glyphFamily(kNotVisible), FlagFamily::MovebankMark);
  EXPECT_EQ(glyphFamily(kMarkedOutlier), FlagFamily::MovebankMark);
  EXPECT_EQ(glyphFamily(kInvalid | kSpeed), FlagFamily::Invalid);
  EXPECT_EQ(glyphFamily(0), std::nullopt);
}

TEST(FlagStyle, EveryFlagBelongsToExactlyOneFamily) {
  for (QcFlag flag : allQcFlags()) {
    int families = 0;
    for (const auto& style : flagFamilyStyles()) families += (style.bits & flag) != 0;
    EXPECT_EQ(families, 1) << qcFlagName(flag);
  }
}

int colourDistance(const Rgb8& a, const Rgb8& b) {
  int d = 0;
  for (int c = 0; c < 3; ++c) d += (int(a[c]) - int(b[c])) * (int(a[c]) - int(b[c]));
  return static_cast<int>(std::sqrt(d));
}

TEST(FlagStyle, FlagColoursDifferFromEachOtherAndFromThePath) {
  const auto& styles = flagFamilyStyles();
  for (std::size_t a = 0; a < styles.size(); ++a) {
    if (!styles[a].drawn) continue;
    for (std::size_t b = a + 1; b < styles.size(); ++b) {
      if (!styles[b].drawn) continue;
      EXPECT_GT(colourDistance(styles[a].colour, styles[b].colour), 80)
          << styles[a].label << " / " << styles[b].label;
    }
    for (int k = 0; k <= 20; ++k) {
      EXPECT_GT(colourDistance(styles[a].colour, timeColour(k / 20.0)), 60)
          << styles[a].label << " at time fraction " << k / 20.0;
    }
  }
}

TEST(FlagStyle, CountsTheSampleFlagsPerFamily) {
  const QcTable table = loadDataTable("sample_leopard_shark_auv.csv");
  const auto counts = countFlagFamilies(table);
  const auto& styles = flagFamilyStyles();
  for (std::size_t k = 0; k < styles.size(); ++k) {
    const std::size_t expected = styles[k].family == FlagFamily::Duplicate   ? 6
                                 : styles[k].family == FlagFamily::Speed     ? 3
                                 : styles[k].family == FlagFamily::GapBefore ? 2
                                                                             : 0;
    EXPECT_EQ(counts[k], expected) << styles[k].label;
  }
}

TEST(TimeColours, UnitFitsTheDuration) {
  EXPECT_EQ(chooseTimeAxis(6.25).unit, "s");
  EXPECT_EQ(chooseTimeAxis(2096.7).unit, "min");
  EXPECT_EQ(chooseTimeAxis(30000.0).unit, "h");
  EXPECT_EQ(chooseTimeAxis(2.5e7).unit, "days");
  EXPECT_DOUBLE_EQ(chooseTimeAxis(2.5e7).seconds_per_unit, 86400.0);
}

TEST(TimeColours, RampRunsFromDarkPurpleToYellowGreen) {
  const Rgb8 start = timeColour(0.0), end = timeColour(1.0);
  EXPECT_GT(start[2], start[1]);  // purple: more blue than green
  EXPECT_GT(end[1], 200);         // light at the end
  EXPECT_LT(start[0] + start[1] + start[2], end[0] + end[1] + end[2]);
  EXPECT_EQ(timeColour(-1.0), start);  // clamped
  EXPECT_EQ(timeColour(2.0), end);
}

TEST(Overlay2D, NiceStepsForTicks) {
  EXPECT_DOUBLE_EQ(niceStep(290.0, 5), 100.0);
  EXPECT_DOUBLE_EQ(niceStep(34.9, 5), 10.0);
  EXPECT_DOUBLE_EQ(niceStep(6.25, 5), 2.0);
}

TEST(TrackScene, MarkersScaleWithTheTrack) {
  // AUV: 1.5 m steps over a few hundred metres; Argos: 890 m steps over ~1200 km.
  EXPECT_NEAR(chooseGlyphRadius_m(1.52, 300.0), 0.608, 1e-9);
  EXPECT_DOUBLE_EQ(chooseGlyphRadius_m(1.52, 800.0), 800.0 / 500.0);
  EXPECT_DOUBLE_EQ(chooseGlyphRadius_m(887.0, 1.2e6), 1.2e6 / 500.0);
  EXPECT_DOUBLE_EQ(chooseGlyphRadius_m(50.0, 60.0), 60.0 / 110.0);
  EXPECT_GT(chooseGlyphRadius_m(0.0, 0.0), 0.0);
  EXPECT_GE(chooseFlaggedGlyphRadius_m(0.6, 560.0), 1.7 * 0.6);
}

TEST(TrackGeometry, SampleSplitsIntoPathGapsAndMarkers) {
  const QcTable table = loadDataTable("sample_leopard_shark_auv.csv");
  const TrackGeometry g = buildTrackGeometry(table, 60.0, 1.0);
  EXPECT_EQ(g.path->GetNumberOfPoints(), 669);  // the used fixes
  EXPECT_EQ(g.path->GetNumberOfLines(), 3);     // two gaps cut the path in three runs
  EXPECT_GT(g.gaps->GetNumberOfLines(), 6);     // each gap is several dashes
  EXPECT_EQ(g.raw->GetNumberOfPoints(), 678);
  EXPECT_EQ(g.excluded->GetNumberOfPoints(), 9);      // 6 duplicates + 3 speed outliers
  EXPECT_EQ(g.flagged_used->GetNumberOfPoints(), 2);  // the fixes after the gaps
  EXPECT_EQ(g.plain_fixes->GetNumberOfPoints(), 667);
  EXPECT_TRUE(g.has_bounds);
  EXPECT_EQ(g.bounds[4], 0.0);  // no depth: the track lies in z = 0
  EXPECT_EQ(g.bounds[5], 0.0);
}

TEST(TrackGeometry, InvalidFixesAreNotDrawn) {
  QcTable table = loadDataTable("thesis_appendix_a.csv");
  table.fixes[2].flags |= kInvalid;
  table.fixes[2].x_m = std::nan("");
  table.setOverride(2, UseOverride::Automatic);
  const TrackGeometry g = buildTrackGeometry(table, 1.0, 0.1);
  EXPECT_EQ(g.raw->GetNumberOfPoints(), 4);
  for (vtkPolyData* data : {g.path.Get(), g.plain_fixes.Get(), g.excluded.Get()}) {
    for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i) {
      EXPECT_TRUE(std::isfinite(data->GetPoint(i)[0]));
    }
  }
}

TEST(TrackScene, FocusMovesTheFocalPointOntoAFixAndKeepsTheView) {
  const QcTable table = loadDataTable("sample_leopard_shark_auv.csv");
  vtkNew<vtkRenderer> renderer;  // no window: building and camera maths need no display
  TrackScene scene;
  scene.build(table, renderer, "sample");
  EXPECT_FALSE(scene.empty());
  vtkCamera* camera = renderer->GetActiveCamera();
  const double distance = camera->GetDistance();
  double before[3];
  camera->GetDirectionOfProjection(before);
  ASSERT_TRUE(scene.focusOnFix(300));
  const Fix& fix = table.fixes[300];
  EXPECT_NEAR(camera->GetFocalPoint()[0], fix.x_m, 1e-9);
  EXPECT_NEAR(camera->GetFocalPoint()[1], fix.y_m, 1e-9);
  EXPECT_NEAR(camera->GetDistance(), distance, 1e-6 * distance);
  EXPECT_NEAR(camera->GetDirectionOfProjection()[2], before[2], 1e-9);
  // Looking down at the track from above.
  EXPECT_LT(before[2], -0.5);
  EXPECT_FALSE(scene.focusOnFix(table.size()));
}

TEST(TrackScene, RebuildingReplacesTheProps) {
  vtkNew<vtkRenderer> renderer;
  TrackScene scene;
  scene.build(loadDataTable("thesis_appendix_a.csv"), renderer, "a");
  const int props = renderer->GetViewProps()->GetNumberOfItems();
  scene.build(loadDataTable("thesis_appendix_a.csv"), renderer, "b");
  EXPECT_EQ(renderer->GetViewProps()->GetNumberOfItems(), props);
  scene.clear();
  EXPECT_EQ(renderer->GetViewProps()->GetNumberOfItems(), 0);
  EXPECT_TRUE(scene.empty());
}

TEST(TrackScene, ArgosTrackGetsAKilometreGrid) {
  vtkNew<vtkRenderer> renderer;
  TrackScene scene;
  scene.build(loadDataTable("bearded_seal_argos_alaska.csv", "EB2011_3001"), renderer, "seal");
  EXPECT_GE(scene.metrics().grid_spacing_m, 1e4);
  EXPECT_EQ(scene.metrics().time_axis.unit, "days");
  EXPECT_GE(scene.metrics().glyph_radius_m, scene.metrics().diagonal_m / 500.0);
}

TEST(SceneLegend, RowsAreFoundUnderThePointer) {
  LegendEntry speed{LegendGlyph::Ring, {214, 39, 40}, "speed: 3", FlagFamily::Speed, false};
  LegendEntry path{LegendGlyph::TimeLine, {0, 0, 0}, "path", std::nullopt, false};
  const SceneLegend legend({path, speed}, 13);
  // 800 x 600 viewport: the box hangs 10 px from the top-right corner, 21 px rows after 8 px.
  const int x = 800 - 10 - legend.widthPx() / 2;
  EXPECT_EQ(legend.entryAt(x, 600 - 10 - 8 - 5, 800, 600)->family, std::nullopt);
  EXPECT_EQ(legend.entryAt(x, 600 - 10 - 8 - 21 - 5, 800, 600)->family, FlagFamily::Speed);
  EXPECT_EQ(legend.entryAt(x, 300, 800, 600), nullptr);
  EXPECT_EQ(legend.entryAt(10, 590, 800, 600), nullptr);
}

}  // namespace
}  // namespace sharksim::render
