// One timestamped position as read from a file, before and after quality control.
#pragma once

#include <cstdint>
#include <limits>

#include "core/util/BigVector.h"

namespace sharksim {

// 56 bytes: a million fixes must fit in memory several times over (file, QC table, GUI).
struct Fix {
  // Absolute tracks: seconds since 1970-01-01T00:00:00Z. Local tracks: seconds as in the file.
  double time_s = 0.0;
  double lon_deg = std::numeric_limits<double>::quiet_NaN();  // geographic input only
  double lat_deg = std::numeric_limits<double>::quiet_NaN();
  // Local frame: x east, y north, z up (metres). Read from local files, computed by geo-referencing
  // for geographic files. Depth d is stored as z = -d.
  double x_m = 0.0;
  double y_m = 0.0;
  double z_m = 0.0;
  std::uint32_t row = 0;    // 1-based physical line in the source file (header = line 1 for CSV)
  std::uint32_t flags = 0;  // QcFlag bits; readers may set the source flags (kNotVisible, ...)
};

// The fixes of a track: huge-page backed, since tracks run to millions of fixes.
using FixVector = BigVector<Fix>;

}  // namespace sharksim
