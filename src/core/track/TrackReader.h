// Entry point: reads any supported track file (CSV, Movebank CSV, MATLAB .mat).
#pragma once

#include <string>

#include "core/track/ReadError.h"
#include "core/track/ReadOptions.h"
#include "core/track/Track.h"

namespace sharksim {

// Throws ReadError for anything that cannot be read. Never writes to the input.
TrackFile readTrackFile(const std::string& path, const ReadOptions& options = {});

}  // namespace sharksim
