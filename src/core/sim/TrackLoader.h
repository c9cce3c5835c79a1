// From a file name to the QC table of one individual: the stages every front end runs, timed.
#pragma once

#include <optional>
#include <string>

#include "core/track/GeoReference.h"
#include "core/track/QcOptions.h"
#include "core/track/QcTable.h"
#include "core/track/ReadOptions.h"
#include "core/track/Track.h"

namespace sharksim {

struct AnalysisOptions {
  ReadOptions read;
  std::string preset = "auto";
  double body_length_m = 1.0;
  std::optional<double> vmax_m_s;         // overrides the preset
  std::optional<double> gap_threshold_s;  // overrides gap_factor x median interval
  SpeedFilterKind speed_filter = SpeedFilterKind::McConnell;
  std::optional<double> detection_range_m;         // overrides the preset's (acoustic arrays)
  std::optional<double> false_detection_window_s;  // overrides the preset's (acoustic arrays)
  GeoOptions geo;
};

struct PipelineTimings {
  double parse_ms = 0.0;
  double georef_ms = 0.0;
  double qc_ms = 0.0;
};

// The preset's options (auto: chosen from the hints) with the user's overrides applied.
// Throws std::invalid_argument.
QcOptions resolveQcOptions(const AnalysisOptions& options, CoordinateKind coordinates,
                           const TrackHints& hints = {});

// readTrackFile, timed into timings->parse_ms.
TrackFile loadTrackFile(const std::string& path, const AnalysisOptions& options,
                        PipelineTimings* timings = nullptr);

// Geo-reference and QC of (a copy of) one individual; adds to timings->georef_ms and qc_ms.
QcTable analyseIndividual(const TrackFile& file, std::size_t individual_index,
                          const AnalysisOptions& options, PipelineTimings* timings = nullptr);

// The same, moving the individual's fixes out of `file` (its fixes are left empty): for callers
// that analyse each individual once, so a million fixes are never copied.
QcTable takeAndAnalyseIndividual(TrackFile& file, std::size_t individual_index,
                                 const AnalysisOptions& options,
                                 PipelineTimings* timings = nullptr);

// Index of an individual by id; "" means the first. Throws std::invalid_argument listing the ids.
std::size_t selectIndividual(const TrackFile& file, const std::string& id);

// What the window's title bar, screenshots, videos and plots call a shown individual: the file's
// name, then " - ID" whenever the file names the animal (one rule: the CLI left the id out of
// single-animal files, the window did not; a picture should say which animal it shows).
std::string trackTitle(const std::string& path, const std::string& individual);

}  // namespace sharksim
