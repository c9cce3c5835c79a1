// PathLod: the playback path's geometry, chunks, levels of detail and colourings, the last read
// back from offscreen renders.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkScalarsToColors.h>
#include <vtkWindowToImageFilter.h>

#include "RenderTestSupport.h"
#include "core/sim/Simulation.h"
#include "core/track/QcFlags.h"
#include "render/PathLod.h"

namespace sharksim::render {
namespace {

using test::haveDisplay;
using test::loadDataTable;
using test::readPng;
using test::renderOutputPath;

using test::randomWalk;

// An offscreen window as the app's playback view has it, minus the Qt around it.
struct View {
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  View(int width, int height) {
    window->SetOffScreenRendering(1);
    window->SetMultiSamples(0);
    window->SetSize(width, height);
    window->AddRenderer(renderer);
    renderer->SetBackground(0.5, 0.5, 0.5);  // red, white, yellow, green and black all differ
  }
  void lookDownAt(const double bounds[6]) {
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetPosition(0, 0, 1);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 1, 0);
    renderer->ResetCamera(const_cast<double*>(bounds));
  }
  test::RgbImage render(PathLod& lod, const std::string& png_name) {
    renderer->ResetCameraClippingRange();
    lod.update(renderer);
    window->Render();
    vtkNew<vtkWindowToImageFilter> capture;
    capture->SetInput(window);
    capture->SetInputBufferTypeToRGB();
    capture->ReadFrontBufferOff();
    vtkNew<vtkPNGWriter> writer;
    const std::string path = renderOutputPath(png_name);
    writer->SetFileName(path.c_str());
    writer->SetInputConnection(capture->GetOutputPort());
    writer->Write();
    return readPng(path);
  }
};

void boundsAround(const glm::dvec3& centre, double half_m, double out[6]) {
  const double b[6] = {centre.x - half_m, centre.x + half_m, centre.y - half_m,
                       centre.y + half_m, centre.z - 1.0,    centre.z + 1.0};
  std::copy_n(b, 6, out);
}

TEST(PathLod, SampleIsSampledEightTimesPerSegmentAndCutAtItsTwoGaps) {
  const QcTable table = loadDataTable("sample_leopard_shark_auv.csv");
  const Simulation sim(table);
  ASSERT_EQ(sim.path().knotCount(), 669u);
  vtkNew<vtkRenderer> renderer;
  PathLod lod;
  lod.build(sim, table, renderer);
  EXPECT_EQ(lod.samplesPerSegment(), 8u);  // 250000 / 669 knots, capped at 8
  EXPECT_EQ(lod.chunkCount(), 1u);
  // Three runs of knots: 8 points per segment plus each run's last knot; without the gap cuts
  // it would be 668 * 8 + 1 = 5345.
  EXPECT_EQ(lod.fullPointCount(), (669u - 3u) * 8u + 3u);
  // The chunk, and the spline across the two gaps (8 samples and the far knot each), drawn
  // apart so the shark has a path under it inside a gap too.
  EXPECT_EQ(renderer->GetActors()->GetNumberOfItems(), 2);
  EXPECT_EQ(lod.gapPointCount(), 2u * 9u);
  // The coarsest level still has both ends of every run and the two knots after the gaps.
  EXPECT_LT(lod.chunkPointCount(0, PathLod::kLevelCount - 1), 60u);
  lod.clear();
  EXPECT_EQ(renderer->GetActors()->GetNumberOfItems(), 0);
}

TEST(PathLod, BigTrackIsChunkedAndCoarseInOverviewButFullWhenZoomedIn) {
  QcTable table = randomWalk(200000, 7);
  for (std::size_t k = 500; k < table.size(); k += 997) table.fixes[k].flags |= kTimeReversal;
  table.fixes[100000].flags |= kGapBefore;
  const Simulation sim(table);
  View view(1280, 720);
  PathLod lod;
  lod.build(sim, table, view.renderer);
  EXPECT_EQ(lod.samplesPerSegment(), 1u);
  EXPECT_EQ(lod.chunkCount(), 25u);  // 199999 segments in chunks of 8192 knots
  // Every knot once, plus the 24 knots two chunks share.
  EXPECT_EQ(lod.fullPointCount(), 200000u + 24u);

  double bounds[6];
  lod.bounds(bounds);
  view.lookDownAt(bounds);
  view.renderer->ResetCameraClippingRange();
  lod.update(view.renderer);
  EXPECT_LT(lod.drawnPointCount(), 50000u);
  EXPECT_GT(lod.drawnPointCount(), 25u * 32u);  // coarser than the coarsest level is impossible
  // All in view: two groups, of 16 and 9 chunks, and the gap; but the first holds the animal
  // (marker 0), whose colours move every frame in the Knots colouring, so its 16 chunks are
  // drawn instead and the still layer keeps all but the one there.
  EXPECT_EQ(lod.drawnActorCount(), 16u + 1u + 1u);
  lod.setColouring(PathColouring::Time);  // colours that stay: the groups again
  lod.update(view.renderer);
  EXPECT_EQ(lod.drawnActorCount(), 3u);
  lod.setColouring(PathColouring::Knots);
  lod.update(view.renderer);
  if (haveDisplay()) {
    const test::RgbImage image = view.render(lod, "path_lod_200k_overview.png");
    EXPECT_GT(image.countNear(kFarColour, 10), 5000u);  // marker 0: nearly all far future
  }

  // Zoomed onto the middle of one chunk: that chunk at full detail, most others culled.
  const std::size_t chunk = 5;
  const glm::dvec3 middle = sim.path().spaceCurve().knot(chunk * 8192 + 4096);
  double near[6];
  boundsAround(middle, 40.0, near);
  view.lookDownAt(near);
  view.renderer->ResetCameraClippingRange();
  lod.update(view.renderer);
  EXPECT_EQ(lod.chunkLevel(chunk), 0);
  EXPECT_LT(lod.drawnPointCount(), lod.fullPointCount() / 4);
  EXPECT_GE(lod.drawnActorCount(), 1u);
  EXPECT_LE(lod.drawnActorCount(), 4u);  // the group is not wholly in view: its chunks are drawn
  if (haveDisplay()) {
    const test::RgbImage image = view.render(lod, "path_lod_200k_zoomed.png");
    EXPECT_GT(image.countNear(kFarColour, 10), 2000u);
  }
}

TEST(PathLod, FlaggedKnotsSurviveEveryLevel) {
  QcTable table = randomWalk(30000, 11);
  std::vector<std::size_t> flagged;
  for (std::size_t k = 123; k < table.size(); k += 611) {
    table.fixes[k].flags |= kTimeReversal;
    flagged.push_back(k);
  }
  const Simulation sim(table);
  vtkNew<vtkRenderer> renderer;
  PathLod lod;
  PathLodOptions options;
  options.chunk_knots = 4096;
  lod.build(sim, table, renderer, options);
  ASSERT_EQ(lod.chunkCount(), 8u);
  for (std::size_t k : flagged) {
    const std::size_t chunk = k / options.chunk_knots;
    for (int level = 0; level < PathLod::kLevelCount; ++level) {
      EXPECT_TRUE(lod.chunkLevelHasKnot(chunk, level, k)) << "knot " << k << " level " << level;
      EXPECT_TRUE(lod.chunkLevelHasKnot(chunk, level, k - 1)) << "knot " << k - 1;
    }
  }
  // An unflagged knot off the coarsest stride is dropped there: the test above can fail.
  EXPECT_FALSE(lod.chunkLevelHasKnot(0, PathLod::kLevelCount - 1, 1000));
}

TEST(PathLod, KnotsColouringIsRedBehindTheSharkAndWhiteYellowGreenAhead) {
  if (!haveDisplay()) return;
  const QcTable table = loadDataTable("sample_leopard_shark_auv.csv");
  const Simulation sim(table);
  View view(640, 480);
  PathLod lod;
  PathLodOptions options;
  options.chunk_knots = 64;  // several chunks, so flat past/future chunks are drawn too
  options.line_width_px = 3.0;
  lod.build(sim, table, view.renderer, options);
  ASSERT_GT(lod.chunkCount(), 8u);
  double near[6];
  boundsAround(sim.path().spaceCurve().knot(300), 45.0, near);
  view.lookDownAt(near);

  lod.setCurrentMarker(300.0);
  // The chunk or two the horizon lies in, and the group holding all chunks; the rest are flat.
  EXPECT_LE(lod.colourMappedPieceCount(), 3u);
  const test::RgbImage at300 = view.render(lod, "path_lod_knots_300.png");
  EXPECT_GT(at300.countNear(kPassedColour, 10), 200u);
  EXPECT_GT(at300.countNear(kSharkColour, 40), 10u);
  EXPECT_GT(at300.countNear(kNearColour, 30), 20u);
  EXPECT_GT(at300.countNear(kMidColour, 30), 20u);
  EXPECT_GT(at300.countNear(kFarColour, 10), 200u);

  lod.setCurrentMarker(0.0);
  const test::RgbImage at0 = view.render(lod, "path_lod_knots_0.png");
  EXPECT_EQ(at0.countNear(kPassedColour, 10), 0u);
  EXPECT_GT(at0.countNear(kFarColour, 10), 200u);
}

TEST(PathLod, QcColouringShowsTheFlagFamilyColour) {
  if (!haveDisplay()) return;
  QcTable table = randomWalk(200, 3);
  table.fixes[100].flags |= kTimeReversal;
  const Simulation sim(table);
  View view(640, 480);
  PathLod lod;
  PathLodOptions options;
  options.line_width_px = 3.0;
  lod.build(sim, table, view.renderer, options);
  lod.setColouring(PathColouring::Qc);
  double near[6];
  boundsAround(sim.path().spaceCurve().knot(100), 12.0, near);
  view.lookDownAt(near);
  const test::RgbImage image = view.render(lod, "path_lod_qc.png");
  const Rgb8 reversal = flagFamilyStyle(FlagFamily::TimeReversal).colour;
  EXPECT_GT(image.countNear(reversal, 30), 20u);
  EXPECT_GT(image.countNear(kQcPathColour, 10), 200u);
  EXPECT_EQ(image.countNear(flagFamilyStyle(FlagFamily::Speed).colour, 30), 0u);
  EXPECT_EQ(image.countNear(kPassedColour, 30), 0u);  // no Knots colours left
}

TEST(PathLod, SpeedColouringDrawsTheRampAndItsBar) {
  if (!haveDisplay()) return;
  const QcTable table = loadDataTable("sample_leopard_shark_auv.csv");
  const Simulation sim(table);
  View view(640, 480);
  PathLod lod;
  PathLodOptions options;
  options.line_width_px = 3.0;
  lod.build(sim, table, view.renderer, options);
  lod.setColouring(PathColouring::Speed);
  const auto bar = lod.makeSpeedBar();
  auto rampColoursPresent = [&](const test::RgbImage& image) {
    int present = 0;
    for (int k = 0; k <= 8; ++k) {
      double rgb[3];
      bar->GetLookupTable()->GetColor(lod.speedMax_m_s() * k / 8.0, rgb);
      const Rgb8 c{static_cast<std::uint8_t>(std::lround(rgb[0] * 255)),
                   static_cast<std::uint8_t>(std::lround(rgb[1] * 255)),
                   static_cast<std::uint8_t>(std::lround(rgb[2] * 255))};
      present += image.countNear(c, 12) >= 20;
    }
    return present;
  };
  double bounds[6];
  lod.bounds(bounds);
  view.lookDownAt(bounds);
  const test::RgbImage path_only = view.render(lod, "path_lod_speed_path.png");
  EXPECT_GE(rampColoursPresent(path_only), 5);  // the sample swims from 0.2 to over 1 m/s
  EXPECT_EQ(path_only.countNear(kPassedColour, 10), 0u);
  view.renderer->AddActor2D(bar);
  EXPECT_GE(rampColoursPresent(view.render(lod, "path_lod_speed.png")), 9);  // the whole bar
}

TEST(PathLod, SpeedRangeIsThe99thPercentileCappedAtVmaxAndHasABar) {
  const QcTable table = randomWalk(2000, 5);
  const Simulation sim(table);
  vtkNew<vtkRenderer> renderer;
  PathLod lod;
  lod.build(sim, table, renderer);
  // Chords of 1-2 m over 1-5 s: at most 2 m/s, and the 99th percentile well above 1 m/s.
  EXPECT_GT(lod.speedMax_m_s(), 1.0);
  EXPECT_LE(lod.speedMax_m_s(), 2.0);
  const auto bar = lod.makeSpeedBar();
  EXPECT_STREQ(bar->GetTitle(), "speed (m/s)");
  ASSERT_NE(bar->GetLookupTable(), nullptr);
  EXPECT_DOUBLE_EQ(bar->GetLookupTable()->GetRange()[1], lod.speedMax_m_s());
}

}  // namespace
}  // namespace sharksim::render
