// What `sharksim-cli info --json` says of a file and of each individual, as JSON objects: one
// definition for the command line and the Python module's info() (docs/formats.md, "info").
#pragma once

#include <nlohmann/json.hpp>

#include "core/track/QcTable.h"
#include "core/track/Track.h"

namespace sharksim {

// Said of a file whose date-times have no zone (info's text and JSON).
inline constexpr const char* kTimesWithoutZoneWarning =
    "time stamps carry no time zone (no Z or offset such as +02:00): they were read as UTC";

// file, format, coordinates, time, has_depth, fixes, skipped_rows, warnings.
nlohmann::json infoFileJson(const TrackFile& file);
// id, fixes, used, start, end, duration_s, lengths, intervals, flags, qc, stations, warnings.
nlohmann::json infoIndividualJson(const QcTable& table);

}  // namespace sharksim
