// The QC table as CSV for R and pandas: one row per fix, the same file from GUI and CLI.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "core/track/QcTable.h"

namespace sharksim {

// Header: individual,row,timestamp,t_s,x_m,y_m,z_m,lon,lat,speed_m_s,flags,used. Missing values
// are empty cells (read as NA by R and NaN by pandas).
void writeQcCsvHeader(std::ostream& out);
void writeQcCsvRows(std::ostream& out, const QcTable& table);

// A CSV cell: quoted when it holds a separator, quote or line break.
std::string csvField(const std::string& text);

// The time of a row in the data's own base: ISO 8601 UTC, or seconds as read.
std::string formatTrackTime(double time_s, TimeKind kind);

}  // namespace sharksim
