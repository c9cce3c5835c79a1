// One row of the kinematics table at full precision: the path's state and the shark's pose at a
// clock time. The CSV writer (KinematicsCsv) rounds it; the Python module returns it as numbers,
// so both give the same values from one computation.
#pragma once

#include "core/path/PathAnalysis.h"
#include "core/shark/Locomotion.h"
#include "core/sim/Simulation.h"

namespace sharksim {

struct KinematicsRow {
  PathState state;  // positions are the path's own, without the display's lift
  SharkPose pose;
};

// The row at `t_s` (seconds since the individual's first fix). `cursor` makes consecutive
// increasing times O(1); any time gives the same row with a fresh cursor.
KinematicsRow kinematicsRowAt(const Simulation& sim, double t_s, TimeCurve::Cursor& cursor);

}  // namespace sharksim
