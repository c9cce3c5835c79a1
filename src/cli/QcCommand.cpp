// sharksim-cli qc: the per-fix QC table as CSV.
#include <iostream>
#include <memory>

#include "Commands.h"
#include "CommonOptions.h"
#include "core/track/QcCsv.h"
#include "core/track/QcWarnings.h"
#include "core/util/AtomicFile.h"

namespace sharksim::cli {
namespace {

struct QcArguments {
  TrackArguments track;
  std::string out;
  bool all_individuals = false;
};

}  // namespace

Runner addQcCommand(CLI::App& app) {
  auto args = std::make_shared<QcArguments>();
  CLI::App* command = app.add_subcommand(
      "qc",
      "Write the quality-control table: one row per fix with its flags and whether it is used");
  addTrackArguments(*command, args->track);
  addQcArguments(*command, args->track);
  command->add_option("--out", args->out, "Output CSV (default: stdout); written atomically");
  command->add_flag("--all-individuals", args->all_individuals,
                    "Write every individual of the file (default: the chosen one)");
  return [args]() {
    finishTrackArguments(args->track);
    TrackFile file = loadTrackFile(args->track.file, args->track.analysis);
    reportSkippedRows(file);
    std::vector<std::size_t> indices;
    if (args->all_individuals) {
      for (std::size_t i = 0; i < file.individuals.size(); ++i) indices.push_back(i);
    } else {
      indices.push_back(selectIndividual(file, args->track.individual));
    }
    // Compute everything before opening the output, so bad input leaves no file at all.
    std::vector<QcTable> tables;
    tables.reserve(indices.size());
    for (std::size_t i : indices)
      tables.push_back(takeAndAnalyseIndividual(file, i, args->track.analysis));
    // Said on stderr, so the CSV on stdout stays clean for pipes.
    for (const auto& t : tables) {
      for (const QcWarning& w : qcWarnings(t)) {
        std::cerr << "sharksim-cli: warning: " << (t.individual.empty() ? "" : t.individual + ": ")
                  << w.message << "\n";
      }
    }
    if (args->out.empty()) {
      writeQcCsvHeader(std::cout);
      for (const auto& t : tables) writeQcCsvRows(std::cout, t);
      return kExitOk;
    }
    AtomicFile output(args->out, args->track.file);
    writeQcCsvHeader(output.stream());
    for (const auto& t : tables) writeQcCsvRows(output.stream(), t);
    output.commit();
    return kExitOk;
  };
}

}  // namespace sharksim::cli
