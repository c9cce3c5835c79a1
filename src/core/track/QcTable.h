// The QC result of one individual: one row per fix, in time order. Shared by GUI and CLI.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/track/GeoReference.h"
#include "core/track/QcOptions.h"
#include "core/track/Track.h"

namespace sharksim {

enum class UseOverride : std::int8_t { Automatic = 0, ForceUse = 1, ForceExclude = -1 };

struct QcSummary {
  std::size_t fixes = 0;
  std::size_t used = 0;
  // Counted once by QC (flags never change after it), so that the window's counts and warnings
  // need no pass over ten million fixes on its GUI thread.
  std::size_t flagged = 0;         // fixes with any flag
  std::size_t valid = 0;           // fixes without kInvalid
  std::size_t valid_too_fast = 0;  // of those, flagged by the speed filter
  double start_time_s = 0.0;  // time of the first valid fix (time order), in the file's time base
  double end_time_s = 0.0;
  double duration_s = 0.0;
  // Every valid fix in time order, outliers and same-time jumps included (geodesic for lon/lat;
  // 1.5 x path_length_m and more on real Argos tracks): how far the raw data say it went.
  double raw_length_m = 0.0;
  // The used fixes only, in time order: the track the path is built on, by straight steps
  // (the swum spline is a little longer). Kept up to date by QcTable::setOverride.
  double path_length_m = 0.0;
  double median_interval_s = 0.0;  // over positive intervals between valid fixes
  double median_step_m = 0.0;
  double gap_threshold_s = 0.0;                    // the value actually applied
  std::map<std::string, std::size_t> flag_counts;  // every flag name, zero included
};

// Columns rather than row structs: the fixes move in from the reader and are sorted in place,
// so QC of a million fixes adds about 20 bytes per fix instead of copying 100.
class QcTable {
 public:
  std::string individual;
  CoordinateKind coordinates = CoordinateKind::LocalMetres;
  TimeKind time_kind = TimeKind::Seconds;
  int time_decimals = 0;  // of the file's times (TrackFile::time_decimals)
  // How geo-referencing made x, y from lon/lat (geographic input only): exports turn path
  // positions back into lon/lat with it (lonLatOf).
  GeoFrame geo_frame;
  QcOptions options;
  QcSummary summary;
  // One entry per fix, time order (stable: equal times keep file order). Fix::row names the line.
  FixVector fixes;              // x/y/z filled by geo-referencing, flags by QC
  BigVector<double> speed_m_s;  // from the previous used fix; NaN when there is none or dt = 0
  BigVector<UseOverride> overrides;
  BigVector<char> used;  // derived from flags and override
  // Acoustic-array detections: the receiver of each fix (time order, an index into
  // station_names). Both empty when the file has no station column.
  std::vector<std::string> station_names;
  BigVector<std::uint32_t> station_of_fix;

  bool hasStations() const { return !station_of_fix.empty(); }
  const std::string& stationOf(std::size_t i) const { return station_names[station_of_fix[i]]; }

  std::size_t size() const { return fixes.size(); }
  // Seconds since the individual's first fix.
  double t_s(std::size_t i) const { return fixes[i].time_s - summary.start_time_s; }

  // Changes whether one fix is used, without touching its flags; updates summary.used.
  void setOverride(std::size_t index, UseOverride value);

  // Indices of the used fixes, in time order: what the path is built from.
  std::vector<std::size_t> usedRows() const;

  // Bytes the per-fix columns fill: what a loaded track costs. Sizes, not capacities: the
  // reader reserves the first individual's fixes for the whole file, but pages it never
  // writes are never resident.
  std::size_t memoryBytes() const;
};

}  // namespace sharksim
