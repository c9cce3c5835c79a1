#include "core/sim/KinematicsCsv.h"

#include <string>

#include "core/shark/LocomotionColumns.h"
#include "core/sim/KinematicsRow.h"
#include "core/track/GeoReference.h"
#include "core/track/QcCsv.h"
#include "core/track/TimeParse.h"
#include "core/util/CsvNumber.h"

namespace sharksim {
namespace {

// Rows between progress calls: about 30 ms of work, so Cancel answers at once and the calls cost
// nothing.
constexpr std::size_t kProgressRows = 4096;

bool hasTimestamps(const QcTable& table) {
  return table.time_kind == TimeKind::UtcDateTime;
}

bool hasLonLat(const QcTable& table) {
  return table.coordinates == CoordinateKind::Geographic;
}

// One format for the whole column: milliseconds on every row as soon as one row needs them.
bool timestampsNeedMilliseconds(const QcTable& table, const std::vector<double>& times) {
  for (double t : times) {
    if (hasMilliseconds(table.summary.start_time_s + t)) return true;
  }
  return false;
}

}  // namespace

std::string kinematicsCsvHeader(const QcTable& table) {
  std::string header =
      "t_s,marker,x_m,y_m,z_m,speed_m_s,speed_bl_s,heading_deg,turn_deg,vertical,illegal," +
      locomotionColumnsHeader();
  if (hasTimestamps(table)) header += ",timestamp";
  if (hasLonLat(table)) header += ",lon,lat";
  return header;
}

bool writeKinematicsCsv(std::ostream& out, const Simulation& sim, const QcTable& table,
                        const std::vector<double>& times, const KinematicsProgress& progress) {
  const PathAnalysisOptions& options = sim.analysisOptions();
  const bool timestamps = hasTimestamps(table), lon_lat = hasLonLat(table);
  const bool milliseconds = timestamps && timestampsNeedMilliseconds(table, times);
  // Times at the fixes keep the input's sub-millisecond digits (QcCsv does the same).
  const int t_decimals = secondsDecimals(table.time_decimals);
  out << kinematicsCsvHeader(table) << "\n";
  TimeCurve::Cursor cursor;
  std::string line;
  for (std::size_t row = 0; row < times.size(); ++row) {
    if (progress && row % kProgressRows == 0 && !progress(row, times.size())) return false;
    const double t = times[row];
    const KinematicsRow k = kinematicsRowAt(sim, t, cursor);
    const PathState& s = k.state;
    line.clear();
    appendCsvNumber(line, t, t_decimals);
    line += ',';
    appendCsvNumber(line, s.marker, 6);
    // The path's own position: the display's lift (Simulation::displayLiftAt_m) is for drawing
    // only and never reaches a file.
    for (double v : {s.root.x, s.root.y, s.root.z}) {
      line += ',';
      appendCsvNumber(line, v, 4);
    }
    line += ',';
    appendCsvNumber(line, s.speed_m_s, 4);
    line += ',';
    appendCsvNumber(line, s.speed_m_s / options.body_length_m, 4);
    line += ',';
    appendCsvNumber(line, s.heading_deg, 3);
    line += ',';
    appendCsvNumber(line, s.turn_deg, 4);
    line += ',';
    line += verticalStateName(s.vertical);
    line += s.illegal ? ",1" : ",0";
    appendLocomotionColumns(line, k.pose);
    if (timestamps) {
      line += ',';
      const double epoch_s = table.summary.start_time_s + t;
      line += table.time_decimals > 3 ? formatUtcDateTime(epoch_s, table.time_decimals)
                                      : formatUtcDateTime(epoch_s, milliseconds);
    }
    if (lon_lat) {
      // 7 decimals (1 cm), as the QC CSV writes the fixes' own lon/lat.
      const LonLat p = lonLatOf(table.geo_frame, s.root.x, s.root.y);
      line += ',';
      appendCsvNumber(line, p.lon_deg, 7);
      line += ',';
      appendCsvNumber(line, p.lat_deg, 7);
    }
    line += '\n';
    out << line;
  }
  if (progress && !progress(times.size(), times.size())) return false;
  return true;
}

}  // namespace sharksim
