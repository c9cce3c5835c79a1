// One unit of a batch run (`sharksim-cli batch`, `sharksim.dask`): an individual of a track file
// through QC and, if asked, the kinematics table, each written atomically, and its summary row.
// The same work for every front end, so a cluster gives the summary one machine gives.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "core/sim/KinematicsTimes.h"
#include "core/sim/Simulation.h"
#include "core/sim/TrackLoader.h"

namespace sharksim {

struct BatchOptions {
  AnalysisOptions analysis;
  SimulationOptions model;     // its body length is analysis.body_length_m
  KinematicsRequest sampling;  // per individual: the default step is chosen for each
  bool kinematics = true;      // also write <base>.kinematics.csv
  std::string out_dir;         // must exist
};

// One row of summary.csv (docs/batch.md). A file that cannot be read is one row with its
// individual empty, status "failed" and the reader's message.
struct IndividualSummary {
  std::string file;
  std::string individual;
  bool ok = false;
  std::string error;
  std::size_t fixes = 0, used = 0;
  std::map<std::string, std::size_t> flag_counts;  // every flag name, zero included
  double path_length_m = 0.0, duration_s = 0.0;
  // Of the used fixes' speeds from the previous used fix (the QC table's speed_m_s); NaN when
  // there are none.
  double speed_p05_m_s = 0.0, speed_p50_m_s = 0.0, speed_p95_m_s = 0.0, speed_max_m_s = 0.0;
  std::vector<std::string> warnings;   // QC warning codes
  std::string qc_csv, kinematics_csv;  // names inside out_dir; empty when not written
};

// The files to read: each FILE as given, each directory's track files (.csv, .tsv, .txt, .mat,
// any case; not recursive; not a batch run's *.qc.csv, *.kinematics.csv or summary.csv),
// sorted by name. A path that is neither stays in the list, so that
// it fails as a file, by name.
std::vector<std::string> batchInputs(const std::vector<std::string>& files_or_dirs);

// The output name of each input: its file name without the extension (characters other than
// letters, digits, '.' and '-' as one '_', none at the end), with "_2", "_3", ... for a name an
// earlier input already took. A base never holds "__", which joins it to an id.
std::vector<std::string> outputBases(const std::vector<std::string>& inputs);

// The output name of each individual of a file (before .qc.csv): the base, then "__" and the id
// (its characters as above) for a file that names its animals; "_2", ... for an id that comes
// out as an earlier one's (a/b and a_b). Unique across a run whose bases are outputBases'.
std::vector<std::string> individualOutputNames(const std::string& base, const TrackFile& file);

// QC (and kinematics) of file.individuals[index], moved out of `file`; writes
// <out_dir>/<name>.qc.csv (and .kinematics.csv) atomically. Never throws for bad data: a
// failure is a row with ok = false. Different indices may run on different threads at once.
IndividualSummary runBatchIndividual(TrackFile& file, std::size_t index,
                                     const BatchOptions& options, const std::string& name);

// The row of a file that could not be read.
IndividualSummary failedFileSummary(const std::string& path, const std::string& message);

}  // namespace sharksim
