#include "CommonOptions.h"

#include <sys/resource.h>
#include <unistd.h>

#include <fstream>

#include <iostream>

#include "core/util/AtomicFile.h"

namespace sharksim::cli {

void addTrackArguments(CLI::App& command, TrackArguments& args) {
  command.add_option("FILE", args.file, "Track file: CSV, Movebank CSV or MATLAB .mat")->required();
  command.add_option("--individual", args.individual,
                     "Individual (animal) to use in a multi-animal file; default: the first");
  addReadArguments(command, args);
}

void addReadArguments(CLI::App& command, TrackArguments& args) {
  command.add_flag("--skip-bad-rows", args.skip_bad_rows,
                   "Skip rows that do not parse (each reported on stderr) instead of failing");
  command
      .add_option("--up-axis", args.up_axis,
                  "Vertical column of local x,y,z files: auto (z unless a comment says 'y is "
                  "up'), z or y")
      ->check(CLI::IsMember({"auto", "z", "y"}));
  command.add_option("--origin", args.origin,
                     "Origin of the local frame for lon/lat data as LAT,LON (default: first fix)");
}

void addQcArguments(CLI::App& command, TrackArguments& args) {
  std::string presets;
  for (const std::string& name : qcPresetNames()) presets += (presets.empty() ? "" : ", ") + name;
  command
      .add_option("--preset", args.analysis.preset,
                  "QC preset: " + presets +
                      " (auto reads receiver, sensor-type and taxon columns; docs/"
                      "quality-control.md)")
      ->check(CLI::IsMember(qcPresetNames()));
  command
      .add_option("--vmax", args.analysis.vmax_m_s,
                  "Maximum plausible speed for the speed filter, m/s (overrides the preset)")
      ->check(CLI::PositiveNumber);
  command
      .add_option_function<std::string>(
          "--speed-filter",
          [&args](const std::string& name) {
            args.analysis.speed_filter = speedFilterFromName(name);
          },
          "Speed filter: mcconnell (default), vmask (argosfilter::vmask) or trip "
          "(trip::speedfilter), reproduced from the R packages")
      ->check(CLI::IsMember({"mcconnell", "vmask", "trip"}));
  command
      .add_option("--detection-range", args.analysis.detection_range_m,
                  "Acoustic receivers' detection range, m: speeds are measured over each "
                  "distance less twice this (acoustic-array preset: 500; others: 0)")
      ->check(CLI::NonNegativeNumber);
  command
      .add_option("--false-detection-window", args.analysis.false_detection_window_s,
                  "Acoustic arrays: flag a detection with no other on its receiver within this "
                  "many s (acoustic-array preset: 3600 = 30 x a 120 s nominal delay)")
      ->check(CLI::PositiveNumber);
  command
      .add_option("--gap", args.analysis.gap_threshold_s,
                  "Gap threshold, s (default: 10 x the median interval)")
      ->check(CLI::PositiveNumber);
  command
      .add_option("--body-length", args.analysis.body_length_m,
                  "Body length of the animal, m (leopard-shark vmax = 2 body lengths/s)")
      ->check(CLI::PositiveNumber);
}

void addModelArguments(CLI::App& command, ModelArguments& args) {
  command
      .add_option("--spline", args.spline,
                  "Space curve: thesis, catmull-rom or centripetal (default)")
      ->check(CLI::IsMember({"thesis", "catmull-rom", "centripetal"}));
  command
      .add_option(
          "--handle-scale", args.spline_options.handle_scale,
          "Thesis spline: tangent length = scale x s (default 3, the Bezier-handle reading)")
      ->check(CLI::PositiveNumber);
  command
      .add_option("--min-fraction", args.spline_options.min_fraction,
                  "Thesis spline: s_min as a fraction of the shorter chord (default 0.4)")
      ->check(CLI::Range(0.0, 0.5));
  command
      .add_option("--timing", args.timing,
                  "Clock to distance: distance (default; steady speed between irregular fixes) "
                  "or marker (the thesis's time curve, progress mapped to segment length)")
      ->check(CLI::IsMember({"distance", "marker"}));
  command
      .add_option("--harmonics", args.harmonics,
                  "Tail-beat harmonics (the thesis's user study): A = 4 on the whole body, "
                  "B = the thesis's method (default), C = A without amplitude reduction, "
                  "D = fundamental only")
      ->check(CLI::IsMember({"A", "B", "C", "D"}));
}

void addKinematicsSamplingArguments(CLI::App& command, KinematicsRequest& request) {
  command
      .add_option("--dt", request.dt_s,
                  "Time step, s (default: a tenth of the median fix interval, rounded down to "
                  "1, 2 or 5 x 10^k s, raised so the range has at most 1,000,000 rows; per "
                  "individual)")
      ->check(CLI::PositiveNumber);
  command.add_option("--from", request.from_s,
                     "First time, s since the individual's first fix (default: first used fix)");
  command.add_option("--to", request.to_s, "Last time, s (default: last used fix)");
  command.add_flag("--at-fixes", request.at_fixes,
                   "One row at each used fix's time instead of every --dt");
}

SimulationOptions simulationOptions(const ModelArguments& args, const TrackArguments& track) {
  SimulationOptions options;
  options.spline = args.spline_options;
  options.spline.kind = splineKindFromName(args.spline);
  options.timing = pathTimingFromName(args.timing);
  options.harmonics = harmonicModeFromName(args.harmonics);
  options.body_length_m = track.analysis.body_length_m;
  return options;
}

void finishTrackArguments(TrackArguments& args) {
  protectInputFile(args.file);  // no output of this run may replace it
  finishReadArguments(args);
}

void finishReadArguments(TrackArguments& args) {
  args.analysis.read.skip_bad_rows = args.skip_bad_rows;
  args.analysis.read.up_axis =
      args.up_axis == "y" ? UpAxis::Y : (args.up_axis == "z" ? UpAxis::Z : UpAxis::Auto);
  if (!args.origin.empty()) {
    const auto comma = args.origin.find(',');
    try {
      if (comma == std::string::npos) throw std::invalid_argument("no comma");
      std::size_t used_lat = 0, used_lon = 0;
      const std::string lat_text = args.origin.substr(0, comma);
      const std::string lon_text = args.origin.substr(comma + 1);
      const double lat = std::stod(lat_text, &used_lat);
      const double lon = std::stod(lon_text, &used_lon);
      if (used_lat != lat_text.size() || used_lon != lon_text.size())
        throw std::invalid_argument("");
      if (!(lat >= -90 && lat <= 90 && lon >= -180 && lon <= 360)) throw std::invalid_argument("");
      args.analysis.geo.origin = GeoOrigin{lat, lon};
    } catch (const std::exception&) {
      throw UsageError("--origin: expected LAT,LON in degrees (e.g. 66.7,-163.0), found '" +
                       args.origin + "'");
    }
  }
}

void reportSkippedRows(const TrackFile& file) {
  for (const auto& skipped : file.skipped_rows) {
    std::cerr << "sharksim-cli: warning: skipped " << skipped.message << "\n";
  }
}

double peakRssMb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is KiB on Linux
}

double residentMb() {
  std::ifstream statm("/proc/self/statm");
  double size_pages = 0.0, resident_pages = 0.0;
  if (!(statm >> size_pages >> resident_pages)) return 0.0;
  return resident_pages * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

}  // namespace sharksim::cli
