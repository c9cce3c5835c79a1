// Natural Earth land from Debian's qgis-common (installed by the setup script): read for a track's
// region, clipped to it, across the antimeridian, and the reasons when there is none.
#include <gtest/gtest.h>

#include <stdlib.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "MapFixtures.h"
#include "MapGeometry.h"
#include "MapTracks.h"
#include "core/map/MapProjection.h"
#include "core/map/NaturalEarth.h"

namespace sharksim {
namespace {

using testing::layerContains;

constexpr const char* kWorldMap = "/usr/share/qgis/resources/data/world_map.gpkg";

// SHARKSIM_NATURAL_EARTH for one test, restored afterwards.
class NaturalEarthVariable {
 public:
  explicit NaturalEarthVariable(const std::string& value) {
    if (const char* old = getenv("SHARKSIM_NATURAL_EARTH")) old_ = old, had_ = true;
    setenv("SHARKSIM_NATURAL_EARTH", value.c_str(), 1);
  }
  ~NaturalEarthVariable() {
    if (had_) {
      setenv("SHARKSIM_NATURAL_EARTH", old_.c_str(), 1);
    } else {
      unsetenv("SHARKSIM_NATURAL_EARTH");
    }
  }

 private:
  std::string old_;
  bool had_ = false;
};

bool insideBox(const LonLatBox& box, const LonLat& p, double eps = 1e-9) {
  if (p.lat_deg < box.lat_min_deg - eps || p.lat_deg > box.lat_max_deg + eps) return false;
  if (box.lon_min_deg <= box.lon_max_deg) {
    return p.lon_deg >= box.lon_min_deg - eps && p.lon_deg <= box.lon_max_deg + eps;
  }
  return p.lon_deg >= box.lon_min_deg - eps || p.lon_deg <= box.lon_max_deg + eps;
}

// On the box's edge, within rounding: where clipping cut a country.
bool onEdge(const LonLatBox& box, const LonLat& p) {
  auto near = [](double a, double b) { return std::fabs(a - b) < 1e-7; };
  return near(p.lat_deg, box.lat_min_deg) || near(p.lat_deg, box.lat_max_deg) ||
         near(p.lon_deg, box.lon_min_deg) || near(p.lon_deg, box.lon_max_deg);
}

// Areas (to fill) and coasts (lines) inside the box, and no coast drawn along its edges.
void expectClippedTo(const MapLayer& land, const LonLatBox& box) {
  std::size_t outside = 0, areas = 0, coasts = 0, edge_segments = 0;
  for (const MapFeature& f : land.features) {
    ASSERT_TRUE(f.kind == MapFeatureKind::Area || f.kind == MapFeatureKind::Line);
    (f.kind == MapFeatureKind::Area ? areas : coasts)++;
    for (const auto& part : f.parts) {
      EXPECT_GE(part.size(), f.kind == MapFeatureKind::Area ? 3u : 2u);
      for (std::size_t k = 0; k < part.size(); ++k) {
        outside += insideBox(box, part[k]) ? 0 : 1;
        if (f.kind == MapFeatureKind::Line && k > 0 && onEdge(box, part[k - 1]) &&
            onEdge(box, part[k]))
          ++edge_segments;
      }
    }
  }
  EXPECT_EQ(outside, 0u);
  if (!land.features.empty()) {
    EXPECT_GT(areas, 0u);
    EXPECT_GT(coasts, 0u);
  }
  EXPECT_EQ(edge_segments, 0u);  // the box's edges are filled to, never drawn as coast
}

TEST(NaturalEarth, TheDataIsInstalled) {
  // The setup script installs qgis-common: no Natural Earth test may pass by skipping.
  ASSERT_TRUE(std::filesystem::is_regular_file(kWorldMap)) << kWorldMap;
  unsetenv("SHARKSIM_NATURAL_EARTH");
  EXPECT_EQ(naturalEarthPath(), kWorldMap);
  EXPECT_NE(std::string(naturalEarthAttribution()).find("public domain"), std::string::npos);
}

TEST(NaturalEarth, TheSealsRegionHoldsAlaska) {
  ASSERT_TRUE(std::filesystem::is_regular_file(kWorldMap));
  const QcTable seal = testing::sealTable(0);
  const LonLatBox region = mapRegionOf(seal);
  const LandResult result = readNaturalEarthLand(region);
  ASSERT_TRUE(result.land.has_value()) << result.why_none;
  EXPECT_EQ(result.why_none, "");
  const MapLayer& land = *result.land;
  EXPECT_EQ(land.name, "land");
  EXPECT_EQ(land.source, kWorldMap);
  ASSERT_FALSE(land.features.empty());
  expectClippedTo(land, region);
  // On land near Point Hope, and the Brooks Range; at sea in the Chukchi Sea and Bering Strait.
  EXPECT_TRUE(layerContains(land, -166.8, 68.35));
  EXPECT_TRUE(layerContains(land, -155.0, 68.0));
  EXPECT_FALSE(layerContains(land, -168.0, 70.0));
  EXPECT_FALSE(layerContains(land, -169.0, 65.9));
  bool usa = false;
  for (const MapFeature& f : land.features) usa = usa || f.label == "United States of America";
  EXPECT_TRUE(usa);
}

TEST(NaturalEarth, TheStormsRegionHoldsTheAtlanticsShores) {
  ASSERT_TRUE(std::filesystem::is_regular_file(kWorldMap));
  const QcTable storms = testing::allStormsTable();
  const LonLatBox region = mapRegionOf(storms);
  const auto start = std::chrono::steady_clock::now();
  const LandResult result = readNaturalEarthLand(region);
  const double read_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(result.land.has_value()) << result.why_none;
  expectClippedTo(*result.land, region);
  // Florida, Yucatan, Spain and the Sahara; the open Atlantic and the Gulf of Mexico are sea.
  EXPECT_TRUE(layerContains(*result.land, -81.5, 28.0));
  EXPECT_TRUE(layerContains(*result.land, -89.0, 20.0));
  EXPECT_TRUE(layerContains(*result.land, -4.0, 40.0));
  EXPECT_TRUE(layerContains(*result.land, 0.0, 22.0));
  EXPECT_FALSE(layerContains(*result.land, -50.0, 30.0));
  EXPECT_FALSE(layerContains(*result.land, -90.0, 25.0));
  // For docs/performance.md.
  std::cout << "storms' region lon " << region.lon_min_deg << ".." << region.lon_max_deg << " lat "
            << region.lat_min_deg << ".." << region.lat_max_deg << ": "
            << result.land->features.size() << " polygons, " << testing::vertexCount(*result.land)
            << " vertices, read in " << read_ms << " ms\n";
}

TEST(NaturalEarth, ARegionAcrossTheAntimeridianHasLandOnBothSides) {
  ASSERT_TRUE(std::filesystem::is_regular_file(kWorldMap));
  const LonLatBox region{170.0, -160.0, 60.0, 70.0};
  const LandResult result = readNaturalEarthLand(region);
  ASSERT_TRUE(result.land.has_value()) << result.why_none;
  expectClippedTo(*result.land, region);
  // Chukotka on both sides of 180 (Anadyr at 177.5 E; Lavrentiya at 171 W), Alaska's Seward
  // Peninsula, and the sea between.
  EXPECT_TRUE(layerContains(*result.land, 176.0, 65.5));
  EXPECT_TRUE(layerContains(*result.land, -173.0, 65.8));
  EXPECT_TRUE(layerContains(*result.land, -164.0, 65.5));
  EXPECT_FALSE(layerContains(*result.land, -175.0, 62.0));
  std::size_t russia_east = 0, russia_west = 0, usa = 0;
  for (const MapFeature& f : result.land->features) {
    const double lon = f.parts[0][0].lon_deg;
    if (f.label == "Russia") (lon > 0 ? russia_east : russia_west) += 1;
    if (f.label == "United States of America") ++usa;
  }
  EXPECT_GT(russia_east, 0u);
  EXPECT_GT(russia_west, 0u);
  EXPECT_GT(usa, 0u);
}

TEST(NaturalEarth, OpenOceanHasNoLandButNoReasonEither) {
  ASSERT_TRUE(std::filesystem::is_regular_file(kWorldMap));
  const LandResult result = readNaturalEarthLand(LonLatBox{-141.0, -139.0, -1.0, 1.0});
  ASSERT_TRUE(result.land.has_value()) << result.why_none;
  EXPECT_TRUE(result.land->features.empty());
  EXPECT_EQ(result.why_none, "");
}

TEST(NaturalEarth, MissingDataIsAReason) {
  NaturalEarthVariable missing("/nonexistent/world_map.gpkg");
  EXPECT_EQ(naturalEarthPath(), "/nonexistent/world_map.gpkg");
  const LandResult result = readNaturalEarthLand(LonLatBox{});
  EXPECT_FALSE(result.land.has_value());
  EXPECT_EQ(result.why_none,
            "no land: Natural Earth data not found at /nonexistent/world_map.gpkg (install "
            "Debian's qgis-common, or set SHARKSIM_NATURAL_EARTH)");
}

TEST(NaturalEarth, UnreadableDataIsAReason) {
  testing::TempDir dir;
  const std::string junk = dir.file("world_map.gpkg", "SQLite format 3 but not really");
  NaturalEarthVariable variable(junk);
  const LandResult result = readNaturalEarthLand(LonLatBox{});
  EXPECT_FALSE(result.land.has_value());
  EXPECT_EQ(result.why_none.rfind("no land: cannot read " + junk + ": ", 0), 0u) << result.why_none;
  EXPECT_GT(result.why_none.size(), junk.size() + 25) << "GDAL's reason follows";
}

}  // namespace
}  // namespace sharksim
