// The one definition of pi in SharkSim (it was written out in 14 files), and the conversions
// between degrees and radians.
#pragma once

namespace sharksim {

inline constexpr double kPi = 3.14159265358979323846;

constexpr double radiansFromDegrees(double angle_deg) {
  return angle_deg * kPi / 180.0;
}
constexpr double degreesFromRadians(double angle_rad) {
  return angle_rad * 180.0 / kPi;
}

}  // namespace sharksim
