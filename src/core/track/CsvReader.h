// Plain and Movebank CSV tracks.
#pragma once

#include <string>

#include "core/track/ReadOptions.h"
#include "core/track/Track.h"

namespace sharksim {

// Longest record accepted: anything longer is not a track row (a binary file, a broken export).
constexpr std::size_t kMaxCsvRecordBytes = 64 * 1024;

// Parses CSV text already read from `path` (used in messages). Throws ReadError.
TrackFile readCsvText(const std::string& path, std::string text, const ReadOptions& options);

}  // namespace sharksim
