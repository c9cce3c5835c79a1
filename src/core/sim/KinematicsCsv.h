// The kinematics table (`sharksim-cli kinematics`, and File > Export kinematics in the app):
// one row per clock time with the path's state and the shark's locomotion, in one format so
// both front ends write the same bytes.
#pragma once

#include <ostream>
#include <vector>

#include "core/sim/KinematicsTimes.h"
#include "core/sim/Simulation.h"

namespace sharksim {

// Header and rows; times in seconds since the individual's first fix.
void writeKinematicsCsv(std::ostream& out, const Simulation& sim, const std::vector<double>& times);

}  // namespace sharksim
