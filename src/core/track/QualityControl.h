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
// The track is taken by value: move it in when the file is not needed again.
QcTable runQualityControl(Track track, CoordinateKind coordinates, TimeKind time_kind,
                          const QcOptions& options, const GeoOptions& geo = {},
                          StageTimings* timings = nullptr);

// The same on a copy of one individual of a file.
QcTable runQualityControl(const TrackFile& file, std::size_t individual_index,
                          const QcOptions& options, const GeoOptions& geo = {},
                          StageTimings* timings = nullptr);

}  // namespace sharksim
