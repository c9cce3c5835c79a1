#include "core/sim/TrackLoader.h"

#include <chrono>
#include <stdexcept>

#include "core/track/QualityControl.h"
#include "core/track/TrackReader.h"

namespace sharksim {

QcOptions resolveQcOptions(const AnalysisOptions& options, CoordinateKind coordinates,
                           const TrackHints& hints) {
  QcOptions qc = qcOptionsForPreset(options.preset, coordinates, options.body_length_m, hints);
  qc.speed_filter = options.speed_filter;
  if (options.detection_range_m) {
    if (!(*options.detection_range_m >= 0.0))
      throw std::invalid_argument("detection range must be 0 or more");
    qc.detection_range_m = *options.detection_range_m;
  }
  if (options.false_detection_window_s) {
    if (!(*options.false_detection_window_s > 0.0))
      throw std::invalid_argument("false-detection window must be positive");
    qc.false_detection_window_s = options.false_detection_window_s;
  }
  if (options.vmax_m_s) {
    if (!(*options.vmax_m_s > 0.0)) throw std::invalid_argument("vmax must be positive");
    qc.vmax_m_s = *options.vmax_m_s;
  }
  if (options.gap_threshold_s) {
    if (!(*options.gap_threshold_s > 0.0))
      throw std::invalid_argument("gap threshold must be positive");
    qc.gap_threshold_s = options.gap_threshold_s;
  }
  return qc;
}

TrackFile loadTrackFile(const std::string& path, const AnalysisOptions& options,
                        PipelineTimings* timings) {
  const auto start = std::chrono::steady_clock::now();
  TrackFile file = readTrackFile(path, options.read);
  if (timings) {
    timings->parse_ms +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  }
  return file;
}

namespace {

QcTable analyse(Track track, const TrackFile& file, const AnalysisOptions& options,
                PipelineTimings* timings) {
  StageTimings stage;
  QcOptions qc = resolveQcOptions(options, file.coordinates, trackHintsOf(track));
  QcTable table = runQualityControl(std::move(track), file.coordinates, file.time_kind, qc,
                                    options.geo, &stage);
  table.time_decimals = file.time_decimals;
  if (timings) {
    timings->georef_ms += stage.georef_ms;
    timings->qc_ms += stage.qc_ms;
  }
  return table;
}

}  // namespace

QcTable analyseIndividual(const TrackFile& file, std::size_t individual_index,
                          const AnalysisOptions& options, PipelineTimings* timings) {
  return analyse(file.individuals.at(individual_index), file, options, timings);
}

QcTable takeAndAnalyseIndividual(TrackFile& file, std::size_t individual_index,
                                 const AnalysisOptions& options, PipelineTimings* timings) {
  return analyse(std::move(file.individuals.at(individual_index)), file, options, timings);
}

std::size_t selectIndividual(const TrackFile& file, const std::string& id) {
  if (file.individuals.empty()) throw std::invalid_argument(file.path + ": no individuals");
  if (id.empty()) return 0;
  const int index = file.findIndividual(id);
  if (index >= 0) return static_cast<std::size_t>(index);
  std::string known;
  for (const auto& t : file.individuals) known += (known.empty() ? "" : ", ") + t.individual;
  throw std::invalid_argument(file.path + ": no individual '" + id + "'; the file has: " + known);
}

std::string trackTitle(const std::string& path, const std::string& individual) {
  const auto slash = path.find_last_of('/');
  std::string title = path.substr(slash == std::string::npos ? 0 : slash + 1);
  if (!individual.empty()) title += " - " + individual;
  return title;
}

}  // namespace sharksim
