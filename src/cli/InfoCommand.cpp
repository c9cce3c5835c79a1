// sharksim-cli info: what a file holds, per individual, as text or one JSON object.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "Commands.h"
#include "CommonOptions.h"
#include "core/path/Path.h"
#include "core/track/InfoJson.h"
#include "core/track/QcCsv.h"
#include "core/track/QcWarnings.h"
#include "core/util/TimeText.h"

namespace sharksim::cli {
namespace {

struct InfoArguments {
  TrackArguments track;
  bool json = false;
};

void printTextHead(const TrackFile& file) {
  std::cout << file.path << ": " << file.format << ", "
            << (file.coordinates == CoordinateKind::Geographic ? "lon/lat" : "local metres")
            << (file.has_depth ? " with depth" : "") << ", time in "
            << (file.time_kind == TimeKind::UtcDateTime ? "UTC date-times" : "seconds") << ", "
            << file.rows_read << " fixes, " << file.individuals.size() << " individual(s)\n";
  if (file.times_without_zone) std::cout << "warning: " << kTimesWithoutZoneWarning << "\n";
}

void printTextIndividual(const QcTable& t) {
  const QcSummary& s = t.summary;
  std::cout << "\n"
            << (t.individual.empty() ? "(no id)" : t.individual) << ": " << s.fixes << " fixes, "
            << s.used << " used\n"
            << "  from " << formatTrackTime(s.start_time_s, t.time_kind) << " to "
            << formatTrackTime(s.end_time_s, t.time_kind) << " (" << formatSpan(s.duration_s)
            << ")\n"
            << "  path length " << std::fixed << std::setprecision(1) << s.path_length_m
            << " m (used fixes; raw, every valid fix: " << s.raw_length_m << " m), median interval "
            << std::setprecision(2) << s.median_interval_s << " s, median step " << s.median_step_m
            << " m\n"
            << std::defaultfloat << std::setprecision(6) << "  QC preset " << t.options.preset
            << (t.options.preset_reason.empty() ? ""
                                                : " (auto, from " + t.options.preset_reason + ")")
            << ", " << speedFilterName(t.options.speed_filter) << " speed filter, vmax "
            << t.options.vmax_m_s << " m/s, gap threshold " << s.gap_threshold_s << " s\n";
  if (t.hasStations()) {
    std::cout << "  " << t.station_names.size() << " receivers, detection range "
              << t.options.detection_range_m << " m";
    if (t.options.false_detection_window_s) {
      std::cout << ", false-detection window " << *t.options.false_detection_window_s << " s";
    }
    std::cout << "\n";
  }
  for (const auto& [name, count] : s.flag_counts) {
    if (count > 0) std::cout << "  " << std::setw(20) << std::left << name << count << "\n";
  }
  std::cout << std::right;
  for (const QcWarning& w : qcWarnings(t)) std::cout << "  warning: " << w.message << "\n";
}

// Ids and file names are bytes from the file system and the file: bytes that are not UTF-8
// become U+FFFD rather than an exception (JSON must be UTF-8).
std::string dumpJson(const nlohmann::json& j) {
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
}

// An object's members as they appear inside it, indented by `indent` more spaces.
std::string jsonMembers(const nlohmann::json& object, const std::string& indent) {
  const std::string text = dumpJson(object);  // "{\n  ...\n}"
  const std::string inner = text.substr(2, text.size() - 4);
  std::string out = indent;
  for (char c : inner) {
    out += c;
    if (c == '\n') out += indent;
  }
  return out;
}

// One JSON document written an individual at a time: a 1 MB file of 100,000 one-fix
// individuals held as one document took 670 MB (docs/reliability.md, the memory rule).
class StreamedInfoJson {
 public:
  explicit StreamedInfoJson(const TrackFile& file) {
    std::cout << "{\n" << jsonMembers(infoFileJson(file), "") << ",\n  \"individuals\": [";
  }
  void add(const QcTable& table) {
    std::cout << (first_ ? "\n" : ",\n") << "    {\n"
              << jsonMembers(infoIndividualJson(table), "    ") << "\n    }";
    first_ = false;
  }
  void finish(const nlohmann::json& tail) {
    std::cout << "\n  ],\n" << jsonMembers(tail, "") << "\n}\n";
  }

 private:
  bool first_ = true;
};

}  // namespace

Runner addInfoCommand(CLI::App& app) {
  auto args = std::make_shared<InfoArguments>();
  CLI::App* command = app.add_subcommand("info",
                                         "Summarise a track file: individuals, time span, "
                                         "length, intervals and QC flag counts");
  addTrackArguments(*command, args->track);
  addQcArguments(*command, args->track);
  command->add_flag("--json", args->json, "Print one JSON object on stdout");
  return [args]() {
    finishTrackArguments(args->track);
    PipelineTimings timings;
    TrackFile file = loadTrackFile(args->track.file, args->track.analysis, &timings);
    reportSkippedRows(file);
    std::vector<std::size_t> chosen;
    if (!args->track.individual.empty()) {
      chosen.push_back(selectIndividual(file, args->track.individual));
    } else {
      for (std::size_t i = 0; i < file.individuals.size(); ++i) chosen.push_back(i);
    }
    std::optional<StreamedInfoJson> json;
    if (args->json) {
      json.emplace(file);
    } else {
      printTextHead(file);
    }
    // Each individual is analysed, reported and dropped before the next, so memory follows
    // the largest individual, not the number of them.
    PathTimings path_timings;  // the path stages too, so their cost shows beside parsing and QC
    // What the largest loaded individual holds (its QC table and path), and the process's
    // resident set while it is loaded: issue 16's bytes-per-fix measure.
    double loaded_bytes_per_fix = 0.0, loaded_resident_mb = 0.0;
    for (const std::size_t index : chosen) {
      const QcTable table = takeAndAnalyseIndividual(file, index, args->track.analysis, &timings);
      std::size_t loaded_bytes = table.memoryBytes();
      if (table.summary.used > 0) {
        PathTimings one;
        const Path path(table, SpaceCurveOptions{}, &one);
        path_timings.time_curve_ms += one.time_curve_ms;
        path_timings.space_curve_ms += one.space_curve_ms;
        path_timings.arc_length_ms += one.arc_length_ms;
        loaded_bytes += path.memoryBytes();
        loaded_resident_mb = std::max(loaded_resident_mb, residentMb());
      }
      if (table.size() > 0)
        loaded_bytes_per_fix =
            std::max(loaded_bytes_per_fix,
                     static_cast<double>(loaded_bytes) / static_cast<double>(table.size()));
      if (json) {
        json->add(table);
      } else {
        printTextIndividual(table);
      }
    }
    if (json) {
      json->finish({{"timings_ms",
                     {{"parse", timings.parse_ms},
                      {"georef", timings.georef_ms},
                      {"qc", timings.qc_ms},
                      {"time_curve", path_timings.time_curve_ms},
                      {"space_curve", path_timings.space_curve_ms},
                      {"arc_length", path_timings.arc_length_ms}}},
                    {"peak_rss_mb", peakRssMb()},
                    {"loaded_resident_mb", loaded_resident_mb},
                    {"loaded_bytes_per_fix", loaded_bytes_per_fix}});
    }
    return kExitOk;
  };
}

}  // namespace sharksim::cli
