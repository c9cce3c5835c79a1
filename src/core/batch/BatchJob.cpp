#include "core/batch/BatchJob.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <exception>
#include <filesystem>
#include <set>

#include "core/shark/SharkMesh.h"
#include "core/sim/KinematicsCsv.h"
#include "core/track/QcCsv.h"
#include "core/track/QcWarnings.h"
#include "core/util/AtomicFile.h"

namespace sharksim {
namespace fs = std::filesystem;
namespace {

bool endsWith(const std::string& text, const std::string& end) {
  return text.size() >= end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}

// A track by its extension, and not a batch run's own output: a run into its input folder
// must not read its tables as tracks the next time.
bool isTrackFileName(const fs::path& path) {
  std::string name = path.filename().string();
  for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (endsWith(name, ".qc.csv") || endsWith(name, ".kinematics.csv") || name == "summary.csv")
    return false;
  return endsWith(name, ".csv") || endsWith(name, ".tsv") || endsWith(name, ".txt") ||
         endsWith(name, ".mat");
}

// Text as part of a file name: letters, digits, '.' and '-' kept, any run of other characters
// one '_', none at the end; "" becomes "track".
std::string fileNamePart(const std::string& text) {
  std::string out;
  for (unsigned char c : text) {
    const bool kept = std::isalnum(c) || c == '.' || c == '-';
    if (kept) {
      out += static_cast<char>(c);
    } else if (out.empty() || out.back() != '_') {
      out += '_';
    }
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  return out.empty() ? "track" : out;
}

// `name`, or name_2, name_3, ... : the first that `taken` does not hold, then taken.
std::string firstFree(const std::string& name, std::set<std::string>& taken) {
  std::string candidate = name;
  for (int k = 2; !taken.insert(candidate).second; ++k) candidate = name + "_" + std::to_string(k);
  return candidate;
}

// The q-quantile by linear interpolation between order statistics (R's type 7, numpy's
// default), so the numbers match quantile() and np.percentile on the QC CSV's column.
double quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return NAN;
  const double h = q * static_cast<double>(sorted.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(h));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  return sorted[below] + (h - static_cast<double>(below)) * (sorted[above] - sorted[below]);
}

void summariseSpeeds(const QcTable& table, IndividualSummary& row) {
  std::vector<double> speeds;
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (table.used[i] != 0 && std::isfinite(table.speed_m_s[i]))
      speeds.push_back(table.speed_m_s[i]);
  }
  std::sort(speeds.begin(), speeds.end());
  row.speed_p05_m_s = quantile(speeds, 0.05);
  row.speed_p50_m_s = quantile(speeds, 0.50);
  row.speed_p95_m_s = quantile(speeds, 0.95);
  row.speed_max_m_s = speeds.empty() ? NAN : speeds.back();
}

void writeKinematics(const QcTable& table, const BatchOptions& options, const std::string& path,
                     const std::string& input) {
  SimulationOptions model = options.model;
  model.body_length_m = options.analysis.body_length_m;
  model.mesh_vertices = kMinSharkVertices;  // the table needs the rig, not a fine mesh
  const Simulation sim(table, model);
  const KinematicsSampling sampling = kinematicsSampling(sim, table, options.sampling);
  AtomicFile output(path, input);
  writeKinematicsCsv(output.stream(), sim, table, sampling.times);
  output.commit();
}

}  // namespace

std::vector<std::string> batchInputs(const std::vector<std::string>& files_or_dirs) {
  std::vector<std::string> out;
  for (const std::string& given : files_or_dirs) {
    std::error_code error;
    if (!fs::is_directory(given, error)) {
      out.push_back(given);
      continue;
    }
    std::vector<std::string> found;
    for (const auto& entry : fs::directory_iterator(given, error)) {
      std::error_code ignored;
      if (entry.is_regular_file(ignored) && isTrackFileName(entry.path()))
        found.push_back(entry.path().string());
    }
    std::sort(found.begin(), found.end());
    out.insert(out.end(), found.begin(), found.end());
  }
  return out;
}

std::vector<std::string> outputBases(const std::vector<std::string>& inputs) {
  std::vector<std::string> bases;
  bases.reserve(inputs.size());
  std::set<std::string> taken;
  for (const std::string& input : inputs)
    bases.push_back(firstFree(fileNamePart(fs::path(input).stem().string()), taken));
  return bases;
}

std::vector<std::string> individualOutputNames(const std::string& base, const TrackFile& file) {
  std::vector<std::string> names;
  names.reserve(file.individuals.size());
  std::set<std::string> taken;
  for (const Track& track : file.individuals) {
    names.push_back(track.individual.empty()
                        ? firstFree(base, taken)
                        : firstFree(base + "__" + fileNamePart(track.individual), taken));
  }
  return names;
}

IndividualSummary runBatchIndividual(TrackFile& file, std::size_t index,
                                     const BatchOptions& options, const std::string& name) {
  IndividualSummary row;
  row.file = file.path;
  row.individual = file.individuals.at(index).individual;
  try {
    const QcTable table = takeAndAnalyseIndividual(file, index, options.analysis);
    const QcSummary& s = table.summary;
    row.fixes = s.fixes;
    row.used = s.used;
    row.flag_counts = s.flag_counts;
    row.path_length_m = s.path_length_m;
    row.duration_s = s.duration_s;
    summariseSpeeds(table, row);
    for (const QcWarning& w : qcWarnings(table)) row.warnings.push_back(w.code);
    const fs::path dir(options.out_dir);
    {
      AtomicFile output((dir / (name + ".qc.csv")).string(), file.path);
      writeQcCsvHeader(output.stream());
      writeQcCsvRows(output.stream(), table);
      output.commit();
    }
    row.qc_csv = name + ".qc.csv";
    if (options.kinematics) {
      writeKinematics(table, options, (dir / (name + ".kinematics.csv")).string(), file.path);
      row.kinematics_csv = name + ".kinematics.csv";
    }
    row.ok = true;
  } catch (const std::exception& e) {
    row.ok = false;
    row.error = e.what();
  }
  return row;
}

IndividualSummary failedFileSummary(const std::string& path, const std::string& message) {
  IndividualSummary row;
  row.file = path;
  row.error = message;
  return row;
}

}  // namespace sharksim
