// What QC should tell the user in words: a preset that flags an implausible share of the fixes
// as too fast (the seal preset on a flying bird, a storm, an acoustic array), with the speeds the
// data actually show and a vmax or preset that would fit them. For `info`, `qc` and the window.
#pragma once

#include <string>
#include <vector>

#include "core/track/QcTable.h"

namespace sharksim {

struct QcWarning {
  std::string code;     // machine-readable: "speed_flags_implausible"
  std::string message;  // one plain sentence or two
};

// Above this share of valid fixes flagged `speed`, the preset does not fit the animal.
inline constexpr double kImplausibleSpeedShare = 0.25;

// The speeds the track shows over intervals long enough for position errors to average out:
// from every valid fix to the first one at least `min_interval_s` later (an hour, or a tenth of a
// shorter track), the 95th percentile; NaN with fewer than 10 such intervals.
double sustainedSpeedP95_m_s(const QcTable& table, double min_interval_s = 3600.0);

std::vector<QcWarning> qcWarnings(const QcTable& table);

}  // namespace sharksim
