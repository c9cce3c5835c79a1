// Options every subcommand that reads a track shares, and the exit-status conventions.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "core/sim/KinematicsTimes.h"
#include "core/sim/Simulation.h"
#include "core/sim/TrackLoader.h"

namespace sharksim::cli {

constexpr int kExitOk = 0;
constexpr int kExitInternal = 1;
constexpr int kExitBadInput = 2;

// Bad input or usage discovered after parsing (unknown individual, bad origin, ...).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct TrackArguments {
  std::string file;
  std::string individual;
  std::string up_axis = "auto";
  std::string origin;  // "LAT,LON"
  bool skip_bad_rows = false;
  AnalysisOptions analysis;
};

// FILE, --individual, then addReadArguments.
void addTrackArguments(CLI::App& command, TrackArguments& args);
// --skip-bad-rows, --up-axis, --origin: how any track file is read (batch takes many files).
void addReadArguments(CLI::App& command, TrackArguments& args);
// --preset, --vmax, --gap, --body-length.
void addQcArguments(CLI::App& command, TrackArguments& args);

// How the path and the shark are modelled: what kinematics, render and video share.
struct ModelArguments {
  std::string spline = "centripetal";
  std::string timing = "distance";
  std::string harmonics = "B";
  SpaceCurveOptions spline_options;
};

// --spline, --handle-scale, --min-fraction, --timing, --harmonics.
void addModelArguments(CLI::App& command, ModelArguments& args);
// --dt, --from, --to, --at-fixes: the times of a kinematics table (kinematics and batch).
void addKinematicsSamplingArguments(CLI::App& command, KinematicsRequest& request);

// The simulation options these arguments and the track's body length stand for.
SimulationOptions simulationOptions(const ModelArguments& args, const TrackArguments& track);

// Turns the parsed strings into AnalysisOptions and protects FILE from every output; throws
// UsageError.
void finishTrackArguments(TrackArguments& args);
// The same without FILE.
void finishReadArguments(TrackArguments& args);

// Prints "sharksim-cli: warning: skipped line N: ..." for each skipped row.
void reportSkippedRows(const TrackFile& file);

// Peak resident set size of this process, MiB.
double peakRssMb();
// Resident set size now, MiB (/proc/self/statm); 0 where that cannot be read.
double residentMb();

}  // namespace sharksim::cli
