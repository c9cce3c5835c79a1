#include "core/util/NiceStep.h"

#include <algorithm>
#include <cmath>

namespace sharksim {

double niceStep(double span, double count) {
  const double raw = span / std::max(1.0, count);
  if (!(raw > 0.0) || !std::isfinite(raw)) return 1.0;
  double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (;;) {
    for (double mantissa : {1.0, 2.0, 5.0}) {
      // A relative tolerance keeps 100 / 10 from landing on the next step by rounding.
      if (mantissa * decade >= raw * (1.0 - 1e-9)) return mantissa * decade;
    }
    decade *= 10.0;
  }
}

}  // namespace sharksim
