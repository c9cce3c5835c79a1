#include "core/map/MapLayerReader.h"

#include <ogr_spatialref.h>
#include <ogrsf_frmts.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <memory>
#include <sstream>

#include "core/map/GdalSupport.h"
#include "core/map/OgrFeatures.h"

namespace sharksim {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw MapLayerError(path + ": " + what);
}

std::string lowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

std::string number(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

// OGRSpatialReference is not thread-safe even when only read (it caches PROJ objects), so every
// reader builds its own; that takes well under a millisecond.
OGRSpatialReference wgs84LonLat() {
  OGRSpatialReference srs;
  srs.SetWellKnownGeogCS("WGS84");
  srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);  // x = longitude, as OGR hands x, y
  return srs;
}

// Reads the layers of one OGR data set into a MapLayer; every message starts with the path.
class OgrFileReader {
 public:
  OgrFileReader(const std::string& path, GDALDataset& dataset, detail::GdalMessages& messages)
      : path_(path), dataset_(dataset), messages_(messages), wgs84_(wgs84LonLat()) {}

  MapLayer read() {
    MapLayer layer;
    layer.name = fs::path(path_).filename().string();
    layer.source = path_;
    const int count = dataset_.GetLayerCount();
    if (count == 0) fail(path_, "no layers to read (GDAL driver " + driverName() + ")");
    for (int i = 0; i < count; ++i) {
      OGRLayer* ogr_layer = dataset_.GetLayer(i);
      if (ogr_layer) readLayer(*ogr_layer, count > 1, layer.features);
    }
    if (features_read_ == 0) {
      fail(path_, "no features in " + std::to_string(count) + (count == 1 ? " layer" : " layers"));
    }
    if (layer.features.empty()) {
      fail(path_, std::to_string(features_read_) +
                      (features_read_ == 1 ? " feature" : " features") +
                      ", none with a geometry to draw");
    }
    return layer;
  }

 private:
  std::string driverName() const {
    return dataset_.GetDriver() ? dataset_.GetDriver()->GetDescription() : "unknown";
  }

  void readLayer(OGRLayer& layer, bool name_layer, std::vector<MapFeature>& out) {
    where_ = path_ + ": ";
    if (name_layer) where_ += "layer '" + std::string(layer.GetName()) + "', ";
    const OGRSpatialReference* srs = layer.GetSpatialRef();
    std::unique_ptr<OGRCoordinateTransformation> to_wgs84;
    // The layer's own axis mapping says how its geometries hold x and y; the transformation
    // honours it, so the source is passed as it is and only the target is set to lon, lat.
    if (srs && !srs->IsSame(&wgs84_)) {
      messages_.clear();
      to_wgs84.reset(OGRCreateCoordinateTransformation(srs, &wgs84_));
      if (!to_wgs84) {
        fail(where_.substr(0, where_.size() - 2),
             "cannot transform from its CRS '" + std::string(srs->GetName()) +
                 "' to WGS84 lon/lat: " + messages_.reason("no transformation found"));
      }
    }
    const int label_field = detail::labelFieldIndex(*layer.GetLayerDefn());
    layer.ResetReading();
    GIntBig previous_fid = OGRNullFID;
    for (;;) {
      messages_.clear();
      OGRFeatureUniquePtr feature(layer.GetNextFeature());
      if (!feature) {
        // The end, or a record the driver could not decode (a truncated shapefile, ...).
        if (messages_.failed()) {
          const std::string after = previous_fid == OGRNullFID
                                        ? "before the first feature"
                                        : "after feature " + std::to_string(previous_fid);
          fail(where_ + "reading stopped " + after, messages_.reason(""));
        }
        return;
      }
      ++features_read_;
      previous_fid = feature->GetFID();
      const std::string which =
          "feature " + (feature->GetFID() == OGRNullFID ? "number " + std::to_string(features_read_)
                                                        : std::to_string(feature->GetFID()));
      if (messages_.failed()) fail(where_ + which, "unreadable: " + messages_.reason(""));
      std::unique_ptr<OGRGeometry> geometry(feature->StealGeometry());
      if (!geometry || geometry->IsEmpty()) continue;
      if (to_wgs84 && geometry->transform(to_wgs84.get()) != OGRERR_NONE) {
        fail(where_ + which,
             "cannot transform its coordinates from '" + std::string(srs->GetName()) +
                 "' to WGS84 lon/lat: " + messages_.reason("outside the CRS's area"));
      }
      checkLonLat(*geometry, srs != nullptr, which);
      const std::string label = label_field >= 0 && feature->IsFieldSetAndNotNull(label_field)
                                    ? feature->GetFieldAsString(label_field)
                                    : std::string();
      detail::appendFeatures(*geometry, label, out);
    }
  }

  void checkLonLat(const OGRGeometry& geometry, bool had_crs, const std::string& which) const {
    OGREnvelope box;
    geometry.getEnvelope(&box);
    const bool finite = std::isfinite(box.MinX) && std::isfinite(box.MaxX) &&
                        std::isfinite(box.MinY) && std::isfinite(box.MaxY);
    if (finite && box.MinX >= -180.0 && box.MaxX <= 360.0 && box.MinY >= -90.0 &&
        box.MaxY <= 90.0) {
      return;
    }
    const std::string range = "x " + number(box.MinX) + " to " + number(box.MaxX) + ", y " +
                              number(box.MinY) + " to " + number(box.MaxY);
    if (had_crs) {
      fail(where_ + which, "coordinates " + range + " are not lon/lat after the transformation");
    }
    fail(where_ + which,
         "coordinates " + range +
             " are outside lon/lat (-180..360, -90..90) and the file has no CRS: it seems to be "
             "in projected metres, and needs its CRS (a .prj beside a shapefile, or a CRS in the "
             "file) to be placed");
  }

  const std::string& path_;
  GDALDataset& dataset_;
  detail::GdalMessages& messages_;
  const OGRSpatialReference wgs84_;
  std::string where_;
  std::size_t features_read_ = 0;
};

}  // namespace

MapLayer readMapLayerFile(const std::string& path) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status)) fail(path, "no such file");
  const bool directory = fs::is_directory(status);
  // Opening a FIFO without a writer blocks for ever (GDAL's fopen did, in the window), and a
  // device never ends: as for tracks, only files and folders are read.
  if (!directory && !fs::is_regular_file(status)) {
    fail(path,
         "is not a regular file (a FIFO, device or socket); expected a map layer file or a "
         "folder of shapefiles");
  }
  if (!directory && lowerExtension(path) == ".csv") return readStationCsv(path);
  if (fs::is_regular_file(status) && fs::file_size(path, ec) == 0 && !ec) {
    fail(path, "empty file, not a map layer");
  }
  detail::GdalMessages messages;
  GDALDatasetUniquePtr dataset = detail::openVectorDataset(path);
  if (!dataset) {
    std::string why = messages.reason("");
    // GDAL's "`PATH' not recognized as a supported file format." would repeat the path.
    if (why.empty() || why.find("not recognized as a supported file format") != std::string::npos) {
      why = "no GDAL driver recognises its format";
    }
    if (directory) {
      fail(path,
           "a directory, and not one GDAL reads as vector data (a folder of shapefiles, a "
           "File Geodatabase): " +
               why);
    }
    fail(path, "not a vector file GDAL can read: " + why);
  }
  return OgrFileReader(path, *dataset, messages).read();
}

}  // namespace sharksim
