// The kinematics table (`sharksim-cli kinematics`, and File > Export kinematics in the app):
// one row per clock time with the path's state and the shark's locomotion, in one format so
// both front ends write the same bytes.
#pragma once

#include <ostream>
#include <vector>

#include "core/sim/Simulation.h"

namespace sharksim {

// Header and rows; times in seconds since the individual's first fix.
void writeKinematicsCsv(std::ostream& out, const Simulation& sim, const std::vector<double>& times);

// Every dt_s from `from_s` to `to_s` (inclusive within rounding); throws std::invalid_argument
// when that is over 5e7 rows.
std::vector<double> regularTimes(double from_s, double to_s, double dt_s);
// The times of the used fixes within [from_s, to_s].
std::vector<double> knotTimes(const Simulation& sim, const QcTable& table, double from_s,
                              double to_s);

}  // namespace sharksim
