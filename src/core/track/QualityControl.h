// Runs geo-referencing and every QC flag over one individual's fixes.
#pragma once

#include "core/track/GeoReference.h"
#include "core/track/QcOptions.h"
#include "core/track/QcTable.h"
#include "core/track/Track.h"

namespace sharksim {

struct StageTimings {
  double georef_ms = 0.0;
  double qc_ms = 0.0;
};

// Sorts (stably) by time, geo-references geographic fixes, sets flags and `used`.
QcTable runQualityControl(const TrackFile& file, std::size_t individual_index,
                          const QcOptions& options, const GeoOptions& geo = {},
                          StageTimings* timings = nullptr);

}  // namespace sharksim
