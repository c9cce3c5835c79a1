#include "core/sim/BeatDisplay.h"

#include <cmath>

namespace sharksim {

double shownPhaseScale(double playback_rate, double f_max_hz, double cap_hz) {
  const double shown_hz = std::fabs(playback_rate) * f_max_hz;
  if (!(shown_hz > cap_hz) || !std::isfinite(shown_hz) || !(cap_hz > 0.0)) return 1.0;
  return cap_hz / shown_hz;
}

}  // namespace sharksim
