#include "core/sim/KinematicsRow.h"

namespace sharksim {

KinematicsRow kinematicsRowAt(const Simulation& sim, double t_s, TimeCurve::Cursor& cursor) {
  const Path& path = sim.path();
  const Locomotion& locomotion = sim.locomotion();
  KinematicsRow row;
  row.state = analysePath(path, t_s, sim.analysisOptions(), &cursor);
  row.pose = locomotion.poseAt(row.state, sim.phases().phase_rad(t_s),
                               smoothedInputs(path, t_s, locomotion.options(), cursor));
  return row;
}

}  // namespace sharksim
