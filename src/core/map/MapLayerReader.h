// Reading map layers: any vector file GDAL/OGR reads (shapefile, GeoPackage, GeoJSON, KML, ...)
// and CSV files of receiver stations (name, lon, lat). Bad files throw MapLayerError naming the
// file and, where there is one, the line and column; nothing is ever written.
#pragma once

#include <stdexcept>
#include <string>

#include "core/map/MapLayer.h"

namespace sharksim {

class MapLayerError : public std::runtime_error {
 public:
  // The whole message: "FILE: line L, column C (NAME): ..." (station CSV), "FILE: feature FID:
  // ..." (OGR), "FILE: ..." where neither applies.
  using std::runtime_error::runtime_error;
};

// By content and extension: .csv (any case) is a station file, everything else goes to OGR. Every
// layer of a multi-layer file (a GeoPackage) is read into one MapLayer named after the file
// ("coast.shp"). Coordinates are transformed to WGS84 lon/lat when the file says it has another
// CRS; a file without a CRS must already be in lon/lat. Longitudes come back in -180..180.
// Labels: the feature's first field of name, label, title, station, receiver, id (in that
// order, any case). Throws MapLayerError: "FILE: what", or "FILE: feature FID: what".
MapLayer readMapLayerFile(const std::string& path);

// Stations: a header row naming a name column (name, station, receiver, station_name, id), a
// longitude column (lon, longitude, long, x) and a latitude column (lat, latitude, y), any case,
// in any order; every row one labelled point. Without a name column the points are unlabelled.
// Read with the track reader's CSV tokenizer (quotes, ',' ';' or tab, '#' lines before the
// header). Throws MapLayerError: "FILE: line L, column C (NAME): what was expected".
MapLayer readStationCsv(const std::string& path);

}  // namespace sharksim
