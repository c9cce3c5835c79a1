// MATLAB .mat track reader (SPEC section 2): the thesis's simulator read .mat files, so users
// still have them. matio does the container work (v5, compressed v7, HDF5-based v7.3).
#pragma once

#include <string>

#include "core/track/ReadError.h"
#include "core/track/ReadOptions.h"
#include "core/track/Track.h"

namespace sharksim {

// Reads a .mat file, opened read-only. Accepted layouts, names and units: docs/formats-matlab.md.
// A .mat file has no lines, so Fix::row is the 1-based index of the fix's element in the file's
// vectors (the matrix row, or the column of a transposed matrix), and every ReadError has line 0.
// NaN values are passed through for QC; options.skip_bad_rows has nothing to skip here.
TrackFile readMatFile(const std::string& path, const ReadOptions& options);

}  // namespace sharksim
