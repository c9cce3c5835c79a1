#include "TrackSession.h"

#include <filesystem>

namespace sharksim::app {

std::unique_ptr<TrackSession> TrackSession::open(const std::string& path,
                                                 const std::string& individual_id) {
  auto session = std::make_unique<TrackSession>();
  session->path = path;
  session->file = loadTrackFile(path, session->options);
  session->individual = selectIndividual(session->file, individual_id);
  session->table = session->analyse(session->individual);
  return session;
}

QcTable TrackSession::analyse(std::size_t individual_index) const {
  return analyseIndividual(file, individual_index, options);
}

std::vector<std::string> TrackSession::individualIds() const {
  std::vector<std::string> ids;
  for (const Track& track : file.individuals) ids.push_back(track.individual);
  return ids;
}

std::string TrackSession::title() const {
  std::string title = std::filesystem::path(path).filename().string();
  if (!table.individual.empty()) title += " - " + table.individual;
  return title;
}

}  // namespace sharksim::app
