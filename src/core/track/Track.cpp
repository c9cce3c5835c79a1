#include "core/track/Track.h"

namespace sharksim {

int TrackFile::findIndividual(const std::string& id) const {
  for (std::size_t i = 0; i < individuals.size(); ++i) {
    if (individuals[i].individual == id) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace sharksim
