// The fix glyphs are GL_POINTS whose size the vertex shader sets (FixGlyphs): their radius
// must be the one asked for, in metres, in perspective and in parallel projection, follow
// setGlyphRadius without a rebuild, sit in front of the lines through their centres (rings
// behind them), and leave every other point drawn at its own size.
#include <gtest/gtest.h>

#include <cmath>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include "RenderTestSupport.h"
#include "render/FixGlyphs.h"
#include "render/OffscreenView.h"

namespace sharksim::render {
namespace {

using test::haveDisplay;
using test::renderAndRead;
using test::RgbImage;

constexpr int kSize = 200;
constexpr Rgb8 kRed{230, 20, 20}, kBlue{20, 20, 230}, kWhite{255, 255, 255};

// One point (a vertex cell) at `at`, coloured `rgb` through a direct-scalar array.
vtkSmartPointer<vtkPolyData> onePoint(const double at[3], const Rgb8& rgb) {
  auto data = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  const vtkIdType id = points->InsertNextPoint(at);
  vtkNew<vtkCellArray> verts;
  verts->InsertNextCell(1, &id);
  vtkNew<vtkUnsignedCharArray> colour;
  colour->SetNumberOfComponents(3);
  colour->InsertNextTuple3(rgb[0], rgb[1], rgb[2]);
  data->SetPoints(points);
  data->SetVerts(verts);
  data->GetPointData()->SetScalars(colour);
  return data;
}

// The camera 100 m above the origin, looking down, 30 degrees high, or parallel 10 m half-high.
void lookDown(vtkRenderer* renderer, bool parallel) {
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(0, 0, 100);
  camera->SetViewUp(0, 1, 0);
  camera->SetViewAngle(30.0);
  camera->SetParallelProjection(parallel);
  camera->SetParallelScale(10.0);
  camera->SetClippingRange(1.0, 1000.0);
  renderer->SetBackground(1, 1, 1);
}

// Pixels that are not the white background.
std::size_t inked(const RgbImage& image) {
  return image.pixels.size() - image.countNear(kWhite, 10);
}

// A disc's pixels against the area of a circle of the radius in pixels that `radius_m` projects
// to: r * P[1][1] * h / (2 d), P[1][1] = 1 / tan(15 deg) for d = 100 m; r * h / (2 * 10 m) in
// parallel.
TEST(FixGlyphs, ADiscCoversItsRadiusInMetresInBothProjections) {
  if (!haveDisplay()) return;
  for (const bool parallel : {false, true}) {
    OffscreenView view(kSize, kSize);
    lookDown(view.renderer(), parallel);
    const double origin[3] = {0, 0, 0};
    auto glyph = makeGlyphActor(onePoint(origin, kRed), GlyphShape::Disc, 2.0);
    view.renderer()->AddActor(glyph);
    const double px_per_m = parallel ? kSize / 20.0 : kSize / (2.0 * 100.0 * std::tan(M_PI / 12));
    for (const double radius_m : {2.0, 4.0}) {
      setGlyphRadius(glyph, radius_m);
      const double radius_px = radius_m * px_per_m;
      const double area = M_PI * radius_px * radius_px;
      const std::size_t drawn = inked(renderAndRead(view));
      EXPECT_NEAR(static_cast<double>(drawn), area, 0.08 * area + 4.0)
          << (parallel ? "parallel" : "perspective") << ", radius " << radius_m << " m";
    }
  }
}

// A line through the glyph's centre at the same depth: a disc hides it, a ring lets it through.
TEST(FixGlyphs, DiscsComeInFrontOfTheirPathAndRingsGoBehindIt) {
  if (!haveDisplay()) return;
  for (const GlyphShape shape : {GlyphShape::Disc, GlyphShape::Ring}) {
    OffscreenView view(kSize, kSize);
    lookDown(view.renderer(), false);
    vtkNew<vtkPolyData> line;
    vtkNew<vtkPoints> points;
    points->InsertNextPoint(-20, 0, 0);
    points->InsertNextPoint(20, 0, 0);
    vtkNew<vtkCellArray> lines;
    const vtkIdType ids[2] = {0, 1};
    lines->InsertNextCell(2, ids);
    line->SetPoints(points);
    line->SetLines(lines);
    vtkNew<vtkPolyDataMapper> line_mapper;
    line_mapper->SetInputData(line);
    vtkNew<vtkActor> line_actor;
    line_actor->SetMapper(line_mapper);
    line_actor->GetProperty()->SetColor(kBlue[0] / 255.0, kBlue[1] / 255.0, kBlue[2] / 255.0);
    line_actor->GetProperty()->SetLineWidth(3.0);
    line_actor->GetProperty()->LightingOff();
    const double origin[3] = {0, 0, 0};
    view.renderer()->AddActor(makeGlyphActor(onePoint(origin, kRed), shape, 8.0));
    view.renderer()->AddActor(line_actor);  // drawn after the glyph: only depth decides
    const RgbImage image = renderAndRead(view);
    // The ring's band: 0.67-1.0 of its radius (about 41 px) to the right of the centre.
    const int band_x = kSize / 2 + 35;
    const Rgb8 centre = image.pixels[(kSize / 2) * kSize + kSize / 2];
    const Rgb8 band = image.pixels[(kSize / 2) * kSize + band_x];
    if (shape == GlyphShape::Disc) {
      EXPECT_GT(centre[0], 150) << "the disc's centre shows the line";
      EXPECT_LT(centre[2], 100);
    } else {
      EXPECT_GT(band[2], 150) << "the ring hides the line";
      EXPECT_LT(band[0], 100);
    }
  }
}

// A plain vertex drawn after the glyphs keeps its property's 5-pixel size. (FixGlyphs turns
// GL_PROGRAM_POINT_SIZE off after the glyphs because the size of a point whose shader writes no
// gl_PointSize is undefined while it is on; Mesa then happens to use the property's size, so on
// llvmpipe this checks the outcome, not the switch.)
TEST(FixGlyphs, OtherPointsKeepTheirOwnSize) {
  if (!haveDisplay()) return;
  OffscreenView view(kSize, kSize);
  lookDown(view.renderer(), true);
  const double left[3] = {-5, 0, 0}, right[3] = {5, 0, 0};
  view.renderer()->AddActor(makeGlyphActor(onePoint(left, kRed), GlyphShape::Disc, 1.0));
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(onePoint(right, kBlue));
  mapper->SetColorModeToDirectScalars();
  vtkNew<vtkActor> plain;
  plain->SetMapper(mapper);
  plain->GetProperty()->SetPointSize(5.0f);
  plain->GetProperty()->LightingOff();
  view.renderer()->AddActor(plain);
  const RgbImage image = renderAndRead(view);
  EXPECT_EQ(image.countNear(kBlue, 40), 25u);
  EXPECT_GT(image.countNear(kRed, 40), 50u);  // the disc: 10 px across, its outline dark
}

}  // namespace
}  // namespace sharksim::render
