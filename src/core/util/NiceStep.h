// Round steps people read at a glance: ticks, scale bars, grid cells.
#pragma once

namespace sharksim {

// The smallest of 1, 2, 5 x 10^k at least `span` / `count` (count below 1 counts as 1); 1 for
// an empty or non-finite span.
double niceStep(double span, double count);

}  // namespace sharksim
