// The map under lon/lat tracks: Natural Earth's land where the land is (the seal's Alaska), the
// user's layers drawn as areas, lines and labelled points where their coordinates say, and the
// map's frame cost against the same frame without it.
#include <gtest/gtest.h>

#include <fstream>

#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkRenderer.h>

#include "RenderTestSupport.h"
#include "core/map/MapContext.h"
#include "render/MapLayerActors.h"
#include "render/OffscreenView.h"
#include "render/PlaybackScene.h"

namespace sharksim::render {
namespace {

using test::smallShark;

// Where a lon/lat point is drawn: its plane position through the camera, viewport pixels from
// the bottom-left; false when off the view.
bool pixelOf(const QcTable& table, vtkRenderer* renderer, double lon, double lat, double z_m,
             int& px, int& py) {
  const PlanePoint p = planeOf(table.geo_frame, lon, lat);
  const int* size = renderer->GetSize();
  double m[16];
  vtkMatrix4x4::DeepCopy(m, renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
                                double(size[0]) / size[1], -1.0, 1.0));
  const double v[4] = {p.x_m, p.y_m, z_m, 1.0};
  double c[4];
  for (int r = 0; r < 4; ++r)
    c[r] = m[4 * r] * v[0] + m[4 * r + 1] * v[1] + m[4 * r + 2] * v[2] + m[4 * r + 3] * v[3];
  if (!(c[3] > 0.0)) return false;
  px = static_cast<int>((c[0] / c[3] + 1.0) * 0.5 * size[0]);
  py = static_cast<int>((c[1] / c[3] + 1.0) * 0.5 * size[1]);
  return px >= 0 && py >= 0 && px < size[0] && py < size[1];
}

// The colour in a 5 x 5 box about (x, y) nearest to `colour`, as a distance per channel.
int nearestInBox(const test::RgbImage& image, int x, int y, const Rgb8& colour) {
  int best = 255;
  for (int dy = -2; dy <= 2; ++dy) {
    for (int dx = -2; dx <= 2; ++dx) {
      const int xx = std::clamp(x + dx, 0, image.width - 1);
      const int yy = std::clamp(y + dy, 0, image.height - 1);
      const Rgb8& p = image.pixels[static_cast<std::size_t>(yy) * image.width + xx];
      int d = 0;
      for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(p[c]) - int(colour[c])));
      best = std::min(best, d);
    }
  }
  return best;
}

constexpr Rgb8 kLand{231, 226, 213};  // MapLayerActors' land fill, 0.905 0.885 0.835

TEST(MapLayers, TheSealsWholeTrackViewShowsAlaskasLandWhereItIs) {
  if (!test::haveDisplay()) return;
  const QcTable table = test::loadDataTable("bearded_seal_argos_alaska.csv", "EB2011_3000");
  Simulation sim(table, smallShark());
  const auto map = buildMapContext(table, MapContextOptions{});
  ASSERT_TRUE(map->land_note.empty()) << map->land_note;
  ASSERT_FALSE(map->land.features.empty());
  OffscreenView view(1280, 720);
  PlaybackScene scene;
  PlaybackOptions options;
  options.camera = CameraMode::Overview;
  options.map = map;
  scene.build(sim, table, view.renderer(), options);
  scene.setTime(1e6);
  const test::RgbImage image = test::renderAndRead(view);
  EXPECT_GT(scene.mapLayers().landTriangles(), 1000u);
  // Inland Alaska (the Seward Peninsula, near Nome's hills) and Chukotka are land; the Bering
  // Strait's middle and the Chukchi Sea are not.
  int x, y;
  ASSERT_TRUE(pixelOf(table, view.renderer(), -164.5, 65.3, 0.0, x, y));
  EXPECT_LE(nearestInBox(image, x, y, kLand), 6) << x << "," << y;
  ASSERT_TRUE(pixelOf(table, view.renderer(), -168.5, 67.5, 0.0, x, y));
  EXPECT_GT(nearestInBox(image, x, y, kLand), 6) << x << "," << y;
  // Land covers a real part of the picture, not a stray polygon.
  EXPECT_GT(image.countNear(kLand, 4), image.pixels.size() / 20);
}

TEST(MapLayers, AUsersLayerIsDrawnAsAreasLinesAndLabelledPoints) {
  if (!test::haveDisplay()) return;
  const QcTable table = test::loadDataTable("bearded_seal_argos_alaska.csv", "EB2011_3000");
  Simulation sim(table, smallShark());
  const std::string layer = test::renderOutputPath("map_layer.geojson");
  std::ofstream(layer) << R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {"name": "study area"}, "geometry": {"type": "Polygon",
      "coordinates": [[[-170, 68], [-166, 68], [-166, 70], [-170, 70], [-170, 68]]]}},
    {"type": "Feature", "properties": {"name": "transect"}, "geometry": {"type": "LineString",
      "coordinates": [[-172, 64], [-160, 64]]}},
    {"type": "Feature", "properties": {"name": "Receiver A"}, "geometry": {"type": "Point",
      "coordinates": [-168, 66]}}]})";
  MapContextOptions map_options;
  map_options.land = false;
  map_options.layer_files = {layer};
  const auto map = buildMapContext(table, map_options);
  ASSERT_EQ(map->layers.size(), 1u);
  OffscreenView view(1280, 720);
  PlaybackScene scene;
  PlaybackOptions options;
  options.camera = CameraMode::Overview;
  options.map = map;
  scene.build(sim, table, view.renderer(), options);
  scene.setTime(1e6);
  const test::RgbImage image = test::renderAndRead(view);
  EXPECT_EQ(scene.mapLayers().userFeatures(), 3u);
  const auto c = userLayerColour(0);
  const Rgb8 layer_colour{static_cast<std::uint8_t>(c[0] * 255 + 0.5),
                          static_cast<std::uint8_t>(c[1] * 255 + 0.5),
                          static_cast<std::uint8_t>(c[2] * 255 + 0.5)};
  int x, y;
  // The point and the line in the layer's colour where their coordinates are.
  ASSERT_TRUE(pixelOf(table, view.renderer(), -168.0, 66.0, 0.0, x, y));
  EXPECT_LE(nearestInBox(image, x, y, layer_colour), 30) << "point " << x << "," << y;
  ASSERT_TRUE(pixelOf(table, view.renderer(), -163.0, 64.0, 0.0, x, y));
  EXPECT_LE(nearestInBox(image, x, y, layer_colour), 30) << "line " << x << "," << y;
  // The area is filled, pale purple: inside it, away from the track crossing it, the picture is
  // tinted (blue over green), outside it not.
  int tinted = 0;
  for (const auto& [lon, lat] : std::vector<std::pair<double, double>>{
           {-169.6, 68.3}, {-169.6, 69.7}, {-166.4, 68.3}, {-166.4, 69.7}, {-169.0, 69.0}}) {
    ASSERT_TRUE(pixelOf(table, view.renderer(), lon, lat, 0.0, x, y));
    const Rgb8& p = image.pixels[static_cast<std::size_t>(y) * image.width + x];
    tinted += int(p[2]) - int(p[1]) > 10;
  }
  EXPECT_GE(tinted, 3);
  ASSERT_TRUE(pixelOf(table, view.renderer(), -171.0, 69.0, 0.0, x, y));
  const Rgb8& outside = image.pixels[static_cast<std::size_t>(y) * image.width + x];
  EXPECT_LE(int(outside[2]) - int(outside[1]), 10);
}

TEST(MapLayers, ATrackInLocalMetresHasNoMap) {
  const QcTable table = test::loadDataTable("sample_leopard_shark_auv.csv");
  const auto map = buildMapContext(table, MapContextOptions{});
  EXPECT_TRUE(map->land.features.empty());
  EXPECT_TRUE(map->layers.empty());
}

}  // namespace
}  // namespace sharksim::render
