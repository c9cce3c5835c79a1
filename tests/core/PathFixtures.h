// Paths from CSV text, for the path, locomotion, keyframe and rig tests.
#pragma once

#include <string>

#include "core/path/Path.h"
#include "core/track/CsvReader.h"
#include "core/track/QualityControl.h"

namespace sharksim::testing {

// QC without filters, so every fix of a hand-made track is a knot.
inline QcTable tableFrom(const std::string& csv) {
  const TrackFile file = readCsvText("fixture.csv", csv, {});
  return runQualityControl(file, 0, qcOptionsForPreset("none", file.coordinates));
}

inline Path pathFrom(const std::string& csv, PathTiming timing = PathTiming::Distance) {
  return Path(tableFrom(csv), SpaceCurveOptions{}, nullptr, timing);
}

}  // namespace sharksim::testing
