#include "core/batch/BatchSummaryCsv.h"

#include <string>

#include "core/track/QcFlags.h"
#include "core/util/CsvNumber.h"

namespace sharksim {
namespace {

// RFC 4180: a field with a comma, quote or line break is quoted, its quotes doubled.
std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// Every flag's name, in the QC CSV's order.
std::vector<std::string> flagNames() {
  std::vector<std::string> names;
  for (QcFlag flag : allQcFlags()) names.emplace_back(qcFlagName(flag));
  return names;
}

}  // namespace

std::string batchSummaryCsvHeader() {
  std::string header = "file,individual,status,error,fixes,used";
  for (const auto& name : flagNames()) header += ",flag_" + name;
  return header +
         ",path_length_m,duration_s,speed_p05_m_s,speed_p50_m_s,speed_p95_m_s,speed_max_m_s,"
         "warnings,qc_csv,kinematics_csv\n";
}

void writeBatchSummaryCsv(std::ostream& out, const std::vector<IndividualSummary>& rows) {
  out << batchSummaryCsvHeader();
  writeBatchSummaryRows(out, rows);
}

void writeBatchSummaryRows(std::ostream& out, const std::vector<IndividualSummary>& rows) {
  const std::vector<std::string> flags = flagNames();
  std::string line;
  for (const IndividualSummary& row : rows) {
    line = csvField(row.file) + "," + csvField(row.individual) + "," + (row.ok ? "ok" : "failed") +
           "," + csvField(row.error);
    if (row.fixes == 0 && !row.ok && row.qc_csv.empty()) {
      // Nothing was read: the counts are unknown, not zero.
      line += ",,";
      for (std::size_t k = 0; k < flags.size(); ++k) line += ",";
      line += ",,,,,,";
    } else {
      line += "," + std::to_string(row.fixes) + "," + std::to_string(row.used);
      for (const auto& name : flags) {
        const auto found = row.flag_counts.find(name);
        line += "," + std::to_string(found == row.flag_counts.end() ? 0 : found->second);
      }
      for (double v : {row.path_length_m, row.duration_s}) {
        line += ',';
        appendCsvNumber(line, v, 3);
      }
      for (double v :
           {row.speed_p05_m_s, row.speed_p50_m_s, row.speed_p95_m_s, row.speed_max_m_s}) {
        line += ',';
        appendCsvNumber(line, v, 4);
      }
    }
    std::string warnings;
    for (const auto& code : row.warnings) warnings += (warnings.empty() ? "" : ";") + code;
    line += "," + csvField(warnings) + "," + csvField(row.qc_csv) + "," +
            csvField(row.kinematics_csv) + "\n";
    out << line;
  }
}

}  // namespace sharksim
