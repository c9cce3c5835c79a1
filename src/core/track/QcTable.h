// The QC result of one individual: one row per fix, in time order. Shared by GUI and CLI.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/track/QcOptions.h"
#include "core/track/Track.h"

namespace sharksim {

enum class UseOverride : std::int8_t { Automatic = 0, ForceUse = 1, ForceExclude = -1 };

struct QcRow {
  Fix fix;                   // as read, with x/y/z filled by geo-referencing and flags by QC
  std::size_t file_index;    // index into the individual's fixes in file order
  double t_s = 0.0;          // seconds since the individual's first fix (time order)
  double speed_m_s = 0.0;    // from the previous used fix; NaN when there is none or dt = 0
  UseOverride override_use = UseOverride::Automatic;
  bool used = false;         // derived: flags and override
};

struct QcSummary {
  std::size_t fixes = 0;
  std::size_t used = 0;
  double start_time_s = 0.0;  // time of the first fix (time order), in the file's time base
  double end_time_s = 0.0;
  double duration_s = 0.0;
  double raw_length_m = 0.0;  // consecutive valid fixes in time order (geodesic for lon/lat)
  double median_interval_s = 0.0;  // over positive intervals between valid fixes
  double median_step_m = 0.0;
  double gap_threshold_s = 0.0;    // the value actually applied
  std::map<std::string, std::size_t> flag_counts;  // every flag name, zero included
};

class QcTable {
 public:
  std::string individual;
  CoordinateKind coordinates = CoordinateKind::LocalMetres;
  TimeKind time_kind = TimeKind::Seconds;
  QcOptions options;
  std::vector<QcRow> rows;  // time order (stable)
  QcSummary summary;

  // Changes whether one row is used, without touching its flags; updates summary.used.
  void setOverride(std::size_t row_index, UseOverride value);

  // Indices of the used rows, in time order: what the path is built from.
  std::vector<std::size_t> usedRows() const;
};

}  // namespace sharksim
