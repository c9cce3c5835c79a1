// sharksim-cli batch: many files, every individual, all cores; QC and kinematics CSVs per
// individual and one summary table (docs/batch.md).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include "Commands.h"
#include "CommonOptions.h"
#include "core/batch/BatchRunner.h"
#include "core/batch/BatchSummaryCsv.h"
#include "core/util/AtomicFile.h"

namespace sharksim::cli {
namespace {

struct BatchArguments {
  std::vector<std::string> inputs;
  std::string out;
  unsigned jobs = 0;
  bool no_kinematics = false;
  bool quiet = false;
  TrackArguments track;
  ModelArguments model;
  KinematicsRequest sampling;
};

// "[#########.........] 12/40 files, 57 individuals, 1 failed", redrawn in place on a terminal;
// elsewhere (a log) a line per tenth of the files, so a script's log stays short.
class ProgressBar {
 public:
  explicit ProgressBar(bool quiet) : quiet_(quiet), terminal_(isatty(STDERR_FILENO) != 0) {}

  void show(const BatchProgress& p) {
    if (quiet_ || p.files_total == 0) return;
    if (terminal_) {
      const auto now = std::chrono::steady_clock::now();
      const bool last = p.files_done == p.files_total;
      if (!last && now - drawn_ < std::chrono::milliseconds(100)) return;
      drawn_ = now;
      constexpr std::size_t kWidth = 30;
      const std::size_t filled = kWidth * p.files_done / p.files_total;
      std::fprintf(stderr, "\r[%s%s] %zu/%zu files, %zu individuals, %zu failed%s",
                   std::string(filled, '#').c_str(), std::string(kWidth - filled, '.').c_str(),
                   p.files_done, p.files_total, p.individuals_done, p.files_failed,
                   last ? "\n" : "");
      return;
    }
    const std::size_t tenth = 10 * p.files_done / p.files_total;
    if (p.files_done == p.files_total || tenth > last_tenth_) {
      last_tenth_ = tenth;
      std::fprintf(stderr, "batch: %zu/%zu files, %zu individuals, %zu failed\n", p.files_done,
                   p.files_total, p.individuals_done, p.files_failed);
    }
  }

 private:
  bool quiet_, terminal_;
  std::chrono::steady_clock::time_point drawn_{};
  std::size_t last_tenth_ = 0;
};

}  // namespace

Runner addBatchCommand(CLI::App& app) {
  auto args = std::make_shared<BatchArguments>();
  CLI::App* command = app.add_subcommand(
      "batch",
      "QC and kinematics of every individual of many track files, in parallel on all cores: a "
      "QC CSV and a kinematics CSV per individual and summary.csv in --out; a file that cannot "
      "be read is reported and skipped (exit 2 after the rest)");
  command
      ->add_option("FILES_OR_DIRS", args->inputs,
                   "Track files, and directories whose .csv, .tsv, .txt and .mat files to read")
      ->required();
  command->add_option("--out", args->out, "Output directory (created if missing)")->required();
  command->add_option("--jobs,-j", args->jobs, "Threads (default: one per core)");
  command->add_flag("--no-kinematics", args->no_kinematics,
                    "Write only the QC tables and the summary");
  command->add_flag("--quiet,-q", args->quiet, "No progress on stderr");
  addReadArguments(*command, args->track);
  addQcArguments(*command, args->track);
  addKinematicsSamplingArguments(*command, args->sampling);
  addModelArguments(*command, args->model);
  return [args]() {
    finishReadArguments(args->track);
    const std::vector<std::string> inputs = batchInputs(args->inputs);
    for (const std::string& input : inputs) protectInputFile(input);
    std::error_code error;
    std::filesystem::create_directories(args->out, error);
    if (!std::filesystem::is_directory(args->out)) {
      throw OutputError("--out " + args->out + ": cannot make this directory" +
                        (error ? " (" + error.message() + ")" : std::string()));
    }
    BatchOptions options;
    options.analysis = args->track.analysis;
    options.model = simulationOptions(args->model, args->track);
    options.sampling = args->sampling;
    options.kinematics = !args->no_kinematics;
    options.out_dir = args->out;
    ProgressBar bar(args->quiet);
    const auto rows =
        runBatch(inputs, options, args->jobs, [&bar](const BatchProgress& p) { bar.show(p); });
    AtomicFile summary((std::filesystem::path(args->out) / "summary.csv").string());
    writeBatchSummaryCsv(summary.stream(), rows);
    summary.commit();
    std::size_t failed = 0, individuals = 0;
    for (const auto& row : rows) {
      if (!row.ok) {
        ++failed;
        std::cerr << "sharksim-cli: error: " << row.file
                  << (row.individual.empty() ? "" : " (" + row.individual + ")")
                  << ": skipped: " << row.error << "\n";
      } else {
        ++individuals;
      }
    }
    if (!args->quiet) {
      std::cerr << "batch: " << individuals << " individuals from " << inputs.size() << " files, "
                << failed << " failed; summary: "
                << (std::filesystem::path(args->out) / "summary.csv").string() << "\n";
    }
    return failed == 0 ? kExitOk : kExitBadInput;
  };
}

}  // namespace sharksim::cli
