// Tracks for the region and projection tests: small hand-made ones and the bundled real files.
#pragma once

#include <utility>
#include <vector>

#include "TestFiles.h"
#include "core/sim/TrackLoader.h"
#include "core/track/QcTable.h"

namespace sharksim::testing {

// A table of lon/lat fixes, geo-referenced as the loader does (the frame is what matters here).
inline QcTable lonLatTable(const std::vector<std::pair<double, double>>& lon_lat,
                           const GeoOptions& options = {}) {
  QcTable table;
  table.coordinates = CoordinateKind::Geographic;
  for (const auto& [lon, lat] : lon_lat) {
    Fix f;
    f.lon_deg = lon;
    f.lat_deg = lat;
    f.time_s = static_cast<double>(table.fixes.size());
    table.fixes.push_back(f);
  }
  table.geo_frame = geoReference(table.fixes, options);
  return table;
}

inline QcTable sealTable(std::size_t individual) {
  const AnalysisOptions options;
  const TrackFile file = loadTrackFile(dataFile("bearded_seal_argos_alaska.csv"), options);
  return analyseIndividual(file, individual, options);
}

// All 511 storms as one track: the region of the whole data set, an ocean basin.
inline QcTable allStormsTable() {
  const AnalysisOptions options;
  TrackFile file = loadTrackFile(dataFile("atlantic_storm_tracks_hurdat2.csv"), options);
  for (std::size_t i = 1; i < file.individuals.size(); ++i) {
    const FixVector& fixes = file.individuals[i].fixes;
    for (std::size_t k = 0; k < fixes.size(); ++k) file.individuals[0].fixes.push_back(fixes[k]);
  }
  file.individuals.resize(1);
  return analyseIndividual(file, 0, options);
}

}  // namespace sharksim::testing
