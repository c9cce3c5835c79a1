// Plain and Movebank CSV tracks.
#pragma once

#include <string>

#include "core/track/ReadOptions.h"
#include "core/track/Track.h"

namespace sharksim {

// Longest record accepted: anything longer is not a track row (a binary file, a broken export).
constexpr std::size_t kMaxCsvRecordBytes = 64 * 1024;

// Parses CSV text already read from `path` (used in messages). Throws ReadError.
// The buffer is modified in place (unescaped quotes); it may be a private memory map.
TrackFile readCsvBuffer(const std::string& path, char* data, std::size_t size,
                        const ReadOptions& options);

// The same on a string: for tests and for text that is not in a file.
TrackFile readCsvText(const std::string& path, std::string text, const ReadOptions& options);

}  // namespace sharksim
