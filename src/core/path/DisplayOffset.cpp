#include "core/path/DisplayOffset.h"

#include <cmath>

namespace sharksim {

double displayLift_m(double marker) {
  return kDisplayLiftAmplitude_m * std::sin(marker);
}

}  // namespace sharksim
