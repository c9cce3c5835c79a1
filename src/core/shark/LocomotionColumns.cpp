#include "core/shark/LocomotionColumns.h"

#include <charconv>
#include <cmath>

namespace sharksim {
namespace {

void appendFixed(std::string& line, double value, int decimals) {
  line += ',';
  if (!std::isfinite(value)) {
    line += "nan";
    return;
  }
  if (std::fabs(value) < 0.5 * std::pow(10.0, -decimals)) value = 0.0;  // no "-0.000"
  char buffer[64];
  const auto r =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, decimals);
  line.append(buffer, r.ptr);
}

}  // namespace

const std::string& locomotionColumnsHeader() {
  static const std::string header =
      "tail_beat_hz,tail_amplitude_bl,tail_lateral_deg,pitch_deg,pectoral_alpha_deg,"
      "pectoral_centre_deg,pectoral_beta_deg";
  return header;
}

void appendLocomotionColumns(std::string& line, const SharkPose& pose) {
  appendFixed(line, pose.tail_beat_hz, 4);
  appendFixed(line, pose.tail_amplitude_bl, 4);
  appendFixed(line, tailLateral_deg(pose), 3);
  appendFixed(line, pose.body_pitch_deg, 3);
  appendFixed(line, pose.pectoral.alpha_deg, 3);
  appendFixed(line, pose.pectoral.centre_deg, 3);
  appendFixed(line, pose.pectoral.beta_deg, 3);
}

}  // namespace sharksim
