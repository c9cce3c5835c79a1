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
  using std::runtime_error::runtime_error;  // the whole message: "FILE: line L, column C: ..."
};

// By content and extension: .csv is a station file, everything else goes to OGR. Every layer of
// a multi-layer file (a GeoPackage) is read into one MapLayer. Coordinates are transformed to
// WGS84 lon/lat when the file says it has another CRS. Throws MapLayerError.
MapLayer readMapLayerFile(const std::string& path);

// Stations: a header row naming a name column (name, station, receiver, station_name, id), a
// longitude column (lon, longitude, long, x) and a latitude column (lat, latitude, y), any case,
// in any order; every row one labelled point. Throws MapLayerError.
MapLayer readStationCsv(const std::string& path);

}  // namespace sharksim
