// sharksim-cli kinematics: the path's state at regular times or at the fixes, as CSV.
#include <iostream>
#include <memory>

#include "Commands.h"
#include "CommonOptions.h"
#include "core/sim/KinematicsCsv.h"
#include "core/sim/KinematicsTimes.h"
#include "core/util/AtomicFile.h"

namespace sharksim::cli {
namespace {

struct KinematicsArguments {
  TrackArguments track;
  KinematicsRequest request;
  ModelArguments model;
  std::string out;
};

}  // namespace

Runner addKinematicsCommand(CLI::App& app) {
  auto args = std::make_shared<KinematicsArguments>();
  CLI::App* command =
      app.add_subcommand("kinematics",
                         "Sample the reconstructed path: position, speed, heading, turning angle, "
                         "vertical state and illegal speeds, per time step or at each used fix");
  addTrackArguments(*command, args->track);
  addQcArguments(*command, args->track);
  addKinematicsSamplingArguments(*command, args->request);
  addModelArguments(*command, args->model);
  command->add_option("--out", args->out, "Output CSV (default: stdout); written atomically");
  return [args]() {
    finishTrackArguments(args->track);
    TrackFile file = loadTrackFile(args->track.file, args->track.analysis);
    reportSkippedRows(file);
    const std::size_t index = selectIndividual(file, args->track.individual);
    const QcTable table = takeAndAnalyseIndividual(file, index, args->track.analysis);
    SimulationOptions model = simulationOptions(args->model, args->track);
    model.mesh_vertices = kMinSharkVertices;  // the table needs the rig, not a fine mesh
    const Simulation sim(table, model);
    KinematicsSampling sampling;
    try {
      sampling = kinematicsSampling(sim, table, args->request);
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
    const std::vector<double>& times = sampling.times;
    // A chosen step is news to a script's log; stdout may be the table itself.
    if (sampling.step_chosen) {
      std::cerr << "kinematics: default --dt " << sampling.dt_s << " s (median fix interval "
                << table.summary.median_interval_s << " s), rows: " << times.size() << "\n";
    }
    if (args->out.empty()) {
      writeKinematicsCsv(std::cout, sim, table, times);
      return kExitOk;
    }
    AtomicFile output(args->out, args->track.file);
    writeKinematicsCsv(output.stream(), sim, table, times);
    output.commit();
    return kExitOk;
  };
}

}  // namespace sharksim::cli
