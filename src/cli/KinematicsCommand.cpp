// sharksim-cli kinematics: the path's state at regular times or at the fixes, as CSV.
#include <charconv>
#include <cmath>
#include <iostream>
#include <memory>

#include "Commands.h"
#include "CommonOptions.h"
#include "core/path/PathAnalysis.h"
#include "core/shark/LocomotionColumns.h"
#include "core/util/AtomicFile.h"

namespace sharksim::cli {
namespace {

struct KinematicsArguments {
  TrackArguments track;
  double dt_s = 0.1;
  std::optional<double> from_s, to_s;
  bool at_fixes = false;
  ModelArguments model;
  std::string out;
};

void appendFixed(std::string& line, double value, int decimals) {
  value += 0.0;  // no "-0.0000" in the output
  if (std::fabs(value) < 0.5 * std::pow(10.0, -decimals)) value = 0.0;
  char buffer[64];
  const auto r =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, decimals);
  line.append(buffer, r.ptr);
}

void writeRows(std::ostream& out, const Path& path, const std::vector<double>& times,
               const PathAnalysisOptions& options, const Locomotion& locomotion,
               const PhaseTable& phases) {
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

}  // namespace

Runner addKinematicsCommand(CLI::App& app) {
  auto args = std::make_shared<KinematicsArguments>();
  CLI::App* command =
      app.add_subcommand("kinematics",
                         "Sample the reconstructed path: position, speed, heading, turning angle, "
                         "vertical state and illegal speeds, per time step or at each used fix");
  addTrackArguments(*command, args->track);
  addQcArguments(*command, args->track);
  command->add_option("--dt", args->dt_s, "Time step, s (default 0.1)")->check(CLI::PositiveNumber);
  command->add_option("--from", args->from_s,
                      "First time, s since the individual's first fix (default: first used fix)");
  command->add_option("--to", args->to_s, "Last time, s (default: last used fix)");
  command->add_flag("--at-fixes", args->at_fixes,
                    "One row at each used fix's time instead of every --dt");
  addModelArguments(*command, args->model);
  command->add_option("--out", args->out, "Output CSV (default: stdout); written atomically");
  return [args]() {
    finishTrackArguments(args->track);
    TrackFile file = loadTrackFile(args->track.file, args->track.analysis);
    reportSkippedRows(file);
    const std::size_t index = selectIndividual(file, args->track.individual);
    const QcTable table = takeAndAnalyseIndividual(file, index, args->track.analysis);
    const SimulationOptions model = simulationOptions(args->model, args->track);
    const Path path(table, model.spline, nullptr, model.timing);
    PathAnalysisOptions options;
    options.body_length_m = model.body_length_m;
    options.vmax_m_s = table.options.vmax_m_s;
    LocomotionOptions locomotion_options;
    locomotion_options.body_length_m = options.body_length_m;
    locomotion_options.harmonics = model.harmonics;
    const Locomotion locomotion(locomotion_options);
    const PhaseTable phases(path, locomotion_options);
    const double from = args->from_s.value_or(path.startTime_s());
    const double to = args->to_s.value_or(path.endTime_s());
    if (!(to >= from)) throw UsageError("--to must not be before --from");
    std::vector<double> times;
    if (args->at_fixes) {
      for (std::uint32_t row : path.knotRows()) {
        const double t = table.t_s(row);
        if (t >= from && t <= to) times.push_back(t);
      }
    } else {
      const auto steps = static_cast<std::size_t>(std::floor((to - from) / args->dt_s + 1e-9));
      if (steps > 50'000'000)
        throw UsageError("--dt is too small for this time range (over 5e7 rows)");
      for (std::size_t k = 0; k <= steps; ++k)
        times.push_back(from + static_cast<double>(k) * args->dt_s);
    }
    if (args->out.empty()) {
      writeRows(std::cout, path, times, options, locomotion, phases);
      return kExitOk;
    }
    AtomicFile output(args->out, args->track.file);
    writeRows(output.stream(), path, times, options, locomotion, phases);
    output.commit();
    return kExitOk;
  };
}

}  // namespace sharksim::cli
