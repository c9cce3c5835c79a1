// Fixtures for the map-layer tests: temporary files (tests/support/TestFiles.h) and small vector
// files written through OGR itself, so a test can make any format GDAL writes.
#pragma once

#include <ogr_spatialref.h>
#include <ogrsf_frmts.h>

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "TestFiles.h"

namespace sharksim::testing {

struct LabelledPoint {
  std::string name;
  double x = 0.0, y = 0.0;
};

// Points with a NAME field in a new data set of `driver` ("ESRI Shapefile", "GPKG"), one layer
// per entry of `layers`, in the CRS of `epsg` (0: none).
inline void writePointLayers(
    const std::string& path, const char* driver, int epsg,
    const std::vector<std::pair<std::string, std::vector<LabelledPoint>>>& layers) {
  GDALAllRegister();
  GDALDriver* d = GetGDALDriverManager()->GetDriverByName(driver);
  if (!d) throw std::runtime_error(std::string("no GDAL driver ") + driver);
  GDALDatasetUniquePtr ds(d->Create(path.c_str(), 0, 0, 0, GDT_Unknown, nullptr));
  if (!ds) throw std::runtime_error("cannot create " + path);
  OGRSpatialReference srs;
  if (epsg) srs.importFromEPSG(epsg);
  for (const auto& [name, points] : layers) {
    OGRLayer* layer = ds->CreateLayer(name.c_str(), epsg ? &srs : nullptr, wkbPoint, nullptr);
    if (!layer) throw std::runtime_error("cannot create layer " + name);
    OGRFieldDefn field("NAME", OFTString);
    layer->CreateField(&field);
    for (const LabelledPoint& p : points) {
      OGRFeatureUniquePtr feature(OGRFeature::CreateFeature(layer->GetLayerDefn()));
      feature->SetField("NAME", p.name.c_str());
      OGRPoint point(p.x, p.y);
      feature->SetGeometry(&point);
      if (layer->CreateFeature(feature.get()) != OGRERR_NONE) {
        throw std::runtime_error("cannot write a feature to " + path);
      }
    }
  }
}

}  // namespace sharksim::testing
