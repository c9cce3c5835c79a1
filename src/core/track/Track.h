// The tracks of one file: one Track per individual, rows kept in file order.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/track/Fix.h"

namespace sharksim {

enum class CoordinateKind { LocalMetres, Geographic };
enum class TimeKind { Seconds, UtcDateTime };

struct Track {
  std::string individual;  // "" when the file has no id column
  FixVector fixes;         // file order
};

// A row that --skip-bad-rows skipped, with the message it would have raised.
struct SkippedRow {
  std::int64_t line = 0;
  std::string message;
};

struct TrackFile {
  std::string path;
  std::string format;  // "csv", "movebank-csv", "mat-v5", "mat-v7.3"
  CoordinateKind coordinates = CoordinateKind::LocalMetres;
  TimeKind time_kind = TimeKind::Seconds;
  bool has_depth = false;  // a z or depth column was present
  // Some date-time named no zone (no Z, no offset) and was read as UTC. Movebank files say UTC by
  // definition and never set it.
  bool times_without_zone = false;
  std::int64_t rows_read = 0;      // data rows turned into fixes (all individuals)
  std::vector<Track> individuals;  // in order of first appearance in the file
  std::vector<SkippedRow> skipped_rows;

  // Index of the individual with this id, or -1.
  int findIndividual(const std::string& id) const;
};

}  // namespace sharksim
