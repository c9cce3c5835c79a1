// The locomotion columns of `sharksim-cli kinematics` (SPEC 9), kept in the core so the CLI
// only wires them in: a header fragment and the values of one pose, in the same order.
#pragma once

#include <string>

#include "core/shark/Locomotion.h"

namespace sharksim {

// "tail_beat_hz,tail_amplitude_bl,tail_lateral_deg,pitch_deg,pectoral_alpha_deg,
// pectoral_centre_deg,pectoral_beta_deg", without a leading or trailing comma.
const std::string& locomotionColumnsHeader();
// Appends ",<value>" for each column (fixed decimals; never "-0.000").
void appendLocomotionColumns(std::string& line, const SharkPose& pose);

}  // namespace sharksim
