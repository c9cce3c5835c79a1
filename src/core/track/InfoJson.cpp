// info --json's objects (InfoJson.h).
#include "core/track/InfoJson.h"

#include "core/track/QcCsv.h"
#include "core/track/QcWarnings.h"

namespace sharksim {
nlohmann::json infoIndividualJson(const QcTable& table) {
  const QcSummary& s = table.summary;
  nlohmann::json j;
  j["id"] = table.individual;
  j["fixes"] = s.fixes;
  j["used"] = s.used;
  if (table.time_kind == TimeKind::UtcDateTime) {
    j["start"] = formatTrackTime(s.start_time_s, table.time_kind, table.time_decimals);
    j["end"] = formatTrackTime(s.end_time_s, table.time_kind, table.time_decimals);
  } else {
    j["start"] = s.start_time_s;
    j["end"] = s.end_time_s;
  }
  j["duration_s"] = s.duration_s;
  j["raw_length_m"] = s.raw_length_m;
  j["path_length_m"] = s.path_length_m;
  j["median_interval_s"] = s.median_interval_s;
  j["median_step_m"] = s.median_step_m;
  j["gap_threshold_s"] = s.gap_threshold_s;
  j["flags"] = s.flag_counts;
  const QcOptions& o = table.options;
  j["qc"] = {{"preset", o.preset},
             {"preset_reason", o.preset_reason},
             {"speed_filter", speedFilterName(o.speed_filter)},
             {"vmax_m_s", o.vmax_m_s},
             {"detection_range_m", o.detection_range_m},
             {"false_detection_window_s", o.false_detection_window_s
                                              ? nlohmann::json(*o.false_detection_window_s)
                                              : nlohmann::json()}};
  if (table.hasStations()) j["stations"] = table.station_names;
  j["warnings"] = nlohmann::json::array();
  for (const QcWarning& w : qcWarnings(table)) {
    j["warnings"].push_back({{"code", w.code}, {"message", w.message}});
  }
  return j;
}

nlohmann::json infoFileJson(const TrackFile& file) {
  nlohmann::json j;
  j["file"] = file.path;
  j["format"] = file.format;
  j["coordinates"] = file.coordinates == CoordinateKind::Geographic ? "lonlat" : "local";
  j["time"] = file.time_kind == TimeKind::UtcDateTime ? "utc" : "seconds";
  j["has_depth"] = file.has_depth;
  j["fixes"] = file.rows_read;
  j["skipped_rows"] = nlohmann::json::array();
  for (const auto& s : file.skipped_rows) {
    j["skipped_rows"].push_back({{"line", s.line}, {"message", s.message}});
  }
  // What concerns the whole file; each individual has its own list too.
  j["warnings"] = nlohmann::json::array();
  if (file.times_without_zone) {
    j["warnings"].push_back(
        {{"code", "times_without_zone"}, {"message", kTimesWithoutZoneWarning}});
  }
  return j;
}

}  // namespace sharksim
