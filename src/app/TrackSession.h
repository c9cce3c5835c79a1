// The file the window shows: everything read from it and the QC table of the chosen individual.
// Built whole or not at all, so the window never holds a half-loaded track.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/sim/TrackLoader.h"

namespace sharksim::app {

struct TrackSession {
  std::string path;
  AnalysisOptions options;  // the CLI's defaults, so exports match `sharksim-cli qc`
  TrackFile file;
  std::size_t individual = 0;
  QcTable table;

  // Reads and analyses `path`; "" picks the first individual. Throws ReadError,
  // std::invalid_argument (unknown individual) or another std::exception.
  static std::unique_ptr<TrackSession> open(const std::string& path,
                                            const std::string& individual_id = "");

  // The QC table of another individual of the same file. Throws like open().
  QcTable analyse(std::size_t individual_index) const;

  std::vector<std::string> individualIds() const;
  // "file.csv" or "file.csv - ID": the scene's and the screenshot's title.
  std::string title() const;
};

}  // namespace sharksim::app
