#include "core/sim/KinematicsCsv.h"

#include <charconv>
#include <cmath>
#include <string>

#include "core/shark/LocomotionColumns.h"

namespace sharksim {
namespace {

void appendFixed(std::string& line, double value, int decimals) {
  value += 0.0;  // no "-0.0000" in the output
  if (std::fabs(value) < 0.5 * std::pow(10.0, -decimals)) value = 0.0;
  char buffer[64];
  const auto r =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, decimals);
  line.append(buffer, r.ptr);
}

}  // namespace

void writeKinematicsCsv(std::ostream& out, const Simulation& sim,
                        const std::vector<double>& times) {
  const Path& path = sim.path();
  const PathAnalysisOptions& options = sim.analysisOptions();
  const Locomotion& locomotion = sim.locomotion();
  const PhaseTable& phases = sim.phases();
  out << "t_s,marker,x_m,y_m,z_m,speed_m_s,speed_bl_s,heading_deg,turn_deg,vertical,illegal,"
      << locomotionColumnsHeader() << "\n";
  TimeCurve::Cursor cursor;
  std::string line;
  for (double t : times) {
    const PathState s = analysePath(path, t, options, &cursor);
    line.clear();
    appendFixed(line, t, 3);
    line += ',';
    appendFixed(line, s.marker, 6);
    for (double v : {s.root.x, s.root.y, s.root.z}) {
      line += ',';
      appendFixed(line, v, 4);
    }
    line += ',';
    appendFixed(line, s.speed_m_s, 4);
    line += ',';
    appendFixed(line, s.speed_m_s / options.body_length_m, 4);
    line += ',';
    appendFixed(line, s.heading_deg, 3);
    line += ',';
    appendFixed(line, s.turn_deg, 4);
    line += ',';
    line += verticalStateName(s.vertical);
    line += s.illegal ? ",1" : ",0";
    const SharkPose pose = locomotion.poseAt(s, phases.phase_rad(t),
                                             smoothedInputs(path, t, locomotion.options(), cursor));
    appendLocomotionColumns(line, pose);
    line += '\n';
    out << line;
  }
}

}  // namespace sharksim
