// Where a time axis puts its ticks and what they say: round steps of the axis's unit for
// times since the first fix, round UTC calendar times (midnights, the first of a month, New
// Year) for dates, so a plot of a 290-day seal track reads "Oct 2011, Nov, Dec, Jan 2012"
// instead of "0, 1000, 2000 h".
#pragma once

#include <string>
#include <vector>

#include "core/util/TimeText.h"

namespace sharksim {

struct TimeTick {
  double t_s = 0.0;  // in the base of the call: seconds since the first fix, or since 1970
  std::string label;
};

// Ticks from t0_s to t1_s (both included when round), 1, 2 or 5 x 10^k of `unit` apart, the
// finest step with at most `max_ticks` ticks; labels are numbers in the unit with the decimals
// the step needs ("0", "2.5", "5").
std::vector<TimeTick> relativeTimeTicks(double t0_s, double t1_s, double max_ticks, SpanUnit unit);

// Ticks at round UTC times from epoch0_s to epoch1_s (seconds since 1970): every 1, 2, 5, 10,
// 15 or 30 s or min, 1, 2, 3, 6 or 12 h (midnight-aligned), 1, 2, 5, 10 or 15 days (from the
// first of the month), 1, 2, 3 or 6 months (from January), or 1, 2, 5, 10, 20, 50 ... years:
// the finest step with at most `max_ticks` ticks. Labels say what changed since the tick before:
//   within a day    "14:22:05" or "14:22"; the first tick, and the first of a new day, "5 Oct
//   14:22" days            "5 Oct"; the first tick, and the first of a new year, "5 Oct 2011"
//   months          "Nov"; the first tick, and each January, "Oct 2011"
//   years           "2011"
// so a label may repeat further along ("06:00" on two days); a chart that keys labels by text
// must tell them apart itself.
std::vector<TimeTick> dateTicks(double epoch0_s, double epoch1_s, double max_ticks);

}  // namespace sharksim
